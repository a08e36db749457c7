// articula import's writer: a URDF robot written as YAML (sceneYaml) and read back poses exactly
// as the URDF does (every link's FK ==, at random joint vectors within the limits), with the same
// joint names, mimics, limits, meshes and clip.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <random>
#include <vector>

#include "kinematics/figure.hpp"
#include "scene/scene.hpp"
#include "scene/write_scene.hpp"
#include "support/bad_corpus.hpp"

namespace articula::scene {
namespace {

namespace fs = std::filesystem;

fs::path robots() { return test::source() / "tests/data/robots"; }

std::vector<Eigen::Isometry3d> poses(const Scene& s, const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> X_WL(static_cast<std::size_t>(s.figure.linkCount()), Eigen::Isometry3d::Identity());
  kinematics::forwardKinematics(s.figure, Eigen::Isometry3d::Identity(), q, X_WL);
  return X_WL;
}

// Writes the URDF as if to a YAML file beside it (so relative mesh paths stay inside the scene's
// folder) and reads that text back with the same options.
void checkImport(const fs::path& urdf, const LoadOptions& options) {
  SCOPED_TRACE(urdf.string());
  const Scene original = loadScene(urdf, options);
  fs::path yamlFile = urdf;
  yamlFile.replace_extension(".import.yaml");
  const std::string text = sceneYaml(original, yamlFile);
  SCOPED_TRACE(text);
  const Scene imported = parseScene(text, yamlFile, options);
  const kinematics::Figure& a = original.figure;
  const kinematics::Figure& b = imported.figure;

  ASSERT_EQ(b.linkCount(), a.linkCount());
  ASSERT_EQ(b.dof(), a.dof());
  EXPECT_EQ(imported.endEffectorLink, original.endEffectorLink);
  EXPECT_EQ(imported.continuousJoint, original.continuousJoint);
  EXPECT_EQ(imported.lengthUnit, "m");
  EXPECT_EQ(imported.angleUnit, "rad");
  for (int l = 0; l < a.linkCount(); ++l) {
    EXPECT_EQ(b.name(l), a.name(l));
    EXPECT_EQ(b.parent(l), a.parent(l));
    EXPECT_EQ(b.jointIndex(l), a.jointIndex(l));
    EXPECT_EQ(b.limits(l).has_value(), a.limits(l).has_value()) << a.name(l);
    if (a.limits(l) && b.limits(l)) {
      EXPECT_EQ(b.limits(l)->lower, a.limits(l)->lower) << a.name(l);
      EXPECT_EQ(b.limits(l)->upper, a.limits(l)->upper) << a.name(l);
    }
    EXPECT_EQ(b.joint(l).axis, a.joint(l).axis) << a.name(l);  // bit for bit: normalising is idempotent
  }
  for (int j = 0; j < a.dof(); ++j) {
    EXPECT_EQ(b.jointName(j), a.jointName(j));
    ASSERT_EQ(b.mimic(j).has_value(), a.mimic(j).has_value()) << a.jointName(j);
    if (a.mimic(j)) {
      EXPECT_EQ(b.mimic(j)->link, a.mimic(j)->link);
      EXPECT_EQ(b.mimic(j)->multiplier, a.mimic(j)->multiplier);
      EXPECT_EQ(b.mimic(j)->offset, a.mimic(j)->offset);
    }
  }

  // The URDF's meshes come in the document's order of links, the YAML's in the figure's: compare
  // link by link, in order within a link.
  auto byLink = [](std::vector<MeshSpec> meshes) {
    std::stable_sort(meshes.begin(), meshes.end(),
                     [](const MeshSpec& p, const MeshSpec& q) { return p.attachment.link < q.attachment.link; });
    return meshes;
  };
  const std::vector<MeshSpec> originalMeshes = byLink(original.meshes), importedMeshes = byLink(imported.meshes);
  ASSERT_EQ(importedMeshes.size(), originalMeshes.size());
  for (std::size_t m = 0; m < originalMeshes.size(); ++m) {
    const MeshSpec& x = originalMeshes[m];
    const MeshSpec& y = importedMeshes[m];
    EXPECT_EQ(y.kind, x.kind);
    EXPECT_EQ(y.file, x.file);
    EXPECT_EQ(y.attachment.link, x.attachment.link);
    EXPECT_LE((y.attachment.X_LM.matrix() - x.attachment.X_LM.matrix()).cwiseAbs().maxCoeff(), 1e-12) << m;
    EXPECT_EQ(y.size, x.size);
    EXPECT_EQ(y.radius, x.radius);
    EXPECT_EQ(y.length, x.length);
    EXPECT_EQ(y.attachment.color, x.attachment.color) << m;
    EXPECT_EQ(y.attachment.defaultColor, x.attachment.defaultColor) << m;
  }

  std::mt19937 random(13);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> q(static_cast<std::size_t>(a.dof()), 0.0);
    for (const int j : a.independentJoints()) {
      const auto& limits = a.limits(a.linkOfJoint(j));
      std::uniform_real_distribution<double> within(limits ? limits->lower : -std::numbers::pi,
                                                    limits ? limits->upper : std::numbers::pi);
      q[static_cast<std::size_t>(j)] = within(random);
    }
    kinematics::applyMimics(a, q);
    const auto X_a = poses(original, q);
    const auto X_b = poses(imported, q);
    for (int l = 0; l < a.linkCount(); ++l)
      ASSERT_TRUE(X_b[static_cast<std::size_t>(l)].matrix() == X_a[static_cast<std::size_t>(l)].matrix())
          << "link " << a.name(l) << " at trial " << trial << "\nURDF:\n" << X_a[static_cast<std::size_t>(l)].matrix()
          << "\nimported:\n" << X_b[static_cast<std::size_t>(l)].matrix();
  }

  // The joint sweep comes along as channels: the same clip, the same timing.
  EXPECT_EQ(imported.frameCount(), original.frameCount());
  EXPECT_EQ(imported.timing.loop, original.timing.loop);
  std::vector<double> qa(static_cast<std::size_t>(a.dof())), qb(qa.size());
  Eigen::Isometry3d X_WRa = Eigen::Isometry3d::Identity(), X_WRb = Eigen::Isometry3d::Identity();
  for (int f = 0; f < original.frameCount(); f += 7) {
    original.sample(original.frameTime(f), qa, X_WRa);
    imported.sample(imported.frameTime(f), qb, X_WRb);
    ASSERT_EQ(qb, qa) << "frame " << f;
    ASSERT_TRUE(X_WRb.matrix() == X_WRa.matrix());
  }
}

TEST(Import, Ur5PosesExactlyAsItsUrdf) {
  checkImport(robots() / "ur_description/urdf/ur5.urdf",
              {.packagePaths = {robots()}, .geometry = UrdfGeometry::Collision});
}

TEST(Import, PandaPosesExactlyAsItsUrdf) {
  checkImport(robots() / "panda_description/urdf/panda.urdf",
              {.packagePaths = {robots()}, .geometry = UrdfGeometry::Collision});
}

TEST(Import, LeggedFigureWithMimicContinuousAndFixedJoints) {
  checkImport(test::source() / "tests/data/urdf/legged.urdf", {});
}

TEST(Import, KeepsPackageReferencesAndTheJointForm) {
  const fs::path urdf = robots() / "ur_description/urdf/ur5.urdf";
  const Scene s = loadScene(urdf, {.packagePaths = {robots()}, .geometry = UrdfGeometry::Collision});
  const std::string text = sceneYaml(s, test::source() / "out/ur5.yaml");
  EXPECT_NE(text.find("articula: 1\n"), std::string::npos);
  EXPECT_NE(text.find("units: {length: m, angle: rad}\n"), std::string::npos);
  EXPECT_NE(text.find("file: \"package://ur_description/"), std::string::npos) << text;
  EXPECT_NE(text.find("name: shoulder_pan_joint\n"), std::string::npos) << text;
  // The shoulder's origin: 0.089159 as the URDF writes it, not 0.089158999999999997.
  EXPECT_NE(text.find("outer_frame: {origin: [0, 0, 0.089159]}"), std::string::npos) << text;
}

TEST(Import, EqualLimitsReadBackAsURDFAllowsThem) {
  const Scene s = parseScene("articula: 1\nunits: {angle: rad}\nfigure:\n  links:\n    - name: base\n"
                             "    - {name: arm, joint: {type: revolute, axis: [0, 0, 1], limits: [0.5, 0.5]}}\n",
                             "equal_limits.yaml");
  ASSERT_TRUE(s.figure.limits(1).has_value());
  EXPECT_EQ(s.figure.limits(1)->lower, 0.5);
  EXPECT_EQ(s.figure.limits(1)->upper, 0.5);
}

}  // namespace
}  // namespace articula::scene
