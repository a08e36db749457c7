// The URDF reader: what a URDF becomes in the scene (names, joint kinds, limits, mimics, meshes,
// colours, units), geometry Visual vs Collision, package:// found by package.xml, and the xacro
// refusal. Forward kinematics against the reference parser is urdf_fk_test.cpp; the bad files
// are the corpus tests/data/urdf/bad/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "image/color.hpp"
#include "scene/scene.hpp"
#include "support/bad_corpus.hpp"
#include "support/paths.hpp"

namespace articula::scene {
namespace {

namespace fs = std::filesystem;

fs::path robots() { return test::source() / "tests/data/robots"; }
fs::path legged() { return test::source() / "tests/data/urdf/legged.urdf"; }

// A fresh folder in the build tree.
fs::path freshDir(const std::string& name) {
  const fs::path dir = test::binaryPath("urdf_test") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string messageOf(const fs::path& file, const LoadOptions& options = {}) {
  try {
    loadScene(file, options);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(loaded)";
}

TEST(Urdf, EveryVendoredRobotLoadsWithItsCollisionMeshes) {
  for (const char* file : {"ur_description/urdf/ur5.urdf", "panda_description/urdf/panda.urdf"}) {
    SCOPED_TRACE(file);
    const Scene scene = loadScene(robots() / file, {.packagePaths = {robots()}, .geometry = UrdfGeometry::Collision});
    EXPECT_FALSE(scene.meshes.empty());
    for (const MeshSpec& mesh : scene.meshes) {
      EXPECT_EQ(mesh.kind, MeshSpec::Kind::File);
      EXPECT_EQ(mesh.file.extension(), ".stl");
      EXPECT_TRUE(fs::exists(mesh.file)) << mesh.file;
    }
    EXPECT_EQ(scene.angleUnit, "rad");
    EXPECT_EQ(scene.lengthUnit, "m");
    // A robot alone gets the joint sweep: 2 s at 30 fps per joint, looping.
    EXPECT_EQ(scene.frameCount(), 60 * static_cast<int>(scene.figure.independentJoints().size()));
    EXPECT_EQ(scene.cameras.size(), 1u);
    EXPECT_EQ(scene.cameras.front().kind, CameraSpec::Kind::Automatic);
  }
}

TEST(Urdf, TheUr5IsNamedAsItsUrdfAndEndsAtItsTool) {
  const Scene scene = loadScene(robots() / "ur_description/urdf/ur5.urdf",
                                {.packagePaths = {robots()}, .geometry = UrdfGeometry::Collision});
  const kinematics::Figure& f = scene.figure;
  EXPECT_EQ(scene.name, "ur5");
  EXPECT_EQ(f.name(0), "base_link");
  ASSERT_EQ(f.dof(), 6);
  EXPECT_EQ(f.jointName(0), "shoulder_pan_joint");
  EXPECT_EQ(f.jointName(5), "wrist_3_joint");
  EXPECT_EQ(f.findJoint("elbow_joint"), 2);
  EXPECT_EQ(f.name(scene.endEffectorLink), "tool0");
  ASSERT_TRUE(f.limits(f.linkOfJoint(2)));
  EXPECT_DOUBLE_EQ(f.limits(f.linkOfJoint(2))->upper, 3.141592653589793);
  EXPECT_EQ(scene.jointUnitScale, std::vector<double>(6, 1.0));
  // The collision mesh of the shoulder, turned by its origin's rpy="0 0 pi".
  const int shoulder = f.findLink("shoulder_link");
  const auto mesh = std::find_if(scene.meshes.begin(), scene.meshes.end(),
                                 [&](const MeshSpec& m) { return m.attachment.link == shoulder; });
  ASSERT_NE(mesh, scene.meshes.end());
  EXPECT_EQ(mesh->file, fs::canonical(robots() / "ur_description/meshes/ur5/collision/shoulder.stl"));
  EXPECT_NEAR(mesh->attachment.X_LM.linear()(0, 0), -1.0, 1e-15);
  EXPECT_FALSE(mesh->attachment.color);  // collision geometry has no material: the palette
}

TEST(Urdf, TheLeggedFigureKeepsItsJointKindsMimicsShapesAndMaterials) {
  const Scene scene = loadScene(legged());
  const kinematics::Figure& f = scene.figure;
  EXPECT_EQ(f.name(0), "body");  // declared after its children: the root comes first
  EXPECT_EQ(f.linkCount(), 12);
  for (int l = 1; l < f.linkCount(); ++l) EXPECT_LT(f.parent(l), l);
  const int neck = f.findJoint("neck"), tail = f.findJoint("tail_slide");
  ASSERT_GE(neck, 0);
  ASSERT_GE(tail, 0);
  EXPECT_FALSE(f.limits(f.linkOfJoint(neck)));  // continuous
  EXPECT_TRUE(scene.continuousJoint[static_cast<std::size_t>(neck)]);
  EXPECT_FALSE(scene.continuousJoint[static_cast<std::size_t>(tail)]);
  EXPECT_EQ(f.joint(f.linkOfJoint(tail)).type, kinematics::JointType::Prismatic);
  EXPECT_EQ(f.joint(f.findLink("mast")).type, kinematics::JointType::Fixed);
  EXPECT_EQ(f.independentJoints().size(), 8u);
  // knee_lr follows knee_rr, which follows knee_lf: composed into one mimic of knee_lf.
  const auto& lr = f.mimic(f.findJoint("knee_lr"));
  ASSERT_TRUE(lr);
  EXPECT_EQ(lr->link, f.findJoint("knee_lf"));
  EXPECT_DOUBLE_EQ(lr->multiplier, -1.0);
  EXPECT_DOUBLE_EQ(lr->offset, 0.2);
  // Sampling the scene sets the mimics from what they follow (the zero pose: their offsets).
  std::vector<double> q(static_cast<std::size_t>(f.dof()), 1.0);
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  scene.sample(0.0, q, X_WR);
  EXPECT_DOUBLE_EQ(q[static_cast<std::size_t>(f.findJoint("knee_rr"))], 0.1);
  EXPECT_DOUBLE_EQ(q[static_cast<std::size_t>(f.findJoint("knee_lr"))], 0.2);
  // The 4-digit axis is renormalised.
  EXPECT_NEAR(f.joint(f.findLink("thigh_lf")).axis.norm(), 1.0, 1e-15);

  int boxes = 0, cylinders = 0, spheres = 0, files = 0;
  for (const MeshSpec& m : scene.meshes) {
    switch (m.kind) {
      case MeshSpec::Kind::Box: ++boxes; break;
      case MeshSpec::Kind::Cylinder: ++cylinders; break;
      case MeshSpec::Kind::Sphere: ++spheres; break;
      case MeshSpec::Kind::File: ++files; break;
      case MeshSpec::Kind::Capsule: ADD_FAILURE() << "URDF has no capsule"; break;
    }
  }
  EXPECT_EQ(boxes, 5);
  EXPECT_EQ(cylinders, 4 + 1 + 1 + 1);
  EXPECT_EQ(spheres, 1);
  EXPECT_EQ(files, 4);
  const auto onLink = [&](const std::string& link, MeshSpec::Kind kind) {
    return *std::find_if(scene.meshes.begin(), scene.meshes.end(), [&](const MeshSpec& m) {
      return m.attachment.link == f.findLink(link) && m.kind == kind;
    });
  };
  // Robot-level named materials, an inline one named and reused by a later link, sRGB -> linear.
  const MeshSpec body = onLink("body", MeshSpec::Kind::Box);
  // A material is the colour of what has none of its own (a shape; a file's parts without one).
  EXPECT_FALSE(body.attachment.color);
  ASSERT_TRUE(body.attachment.defaultColor);
  EXPECT_FLOAT_EQ(body.attachment.defaultColor->z(), static_cast<float>(image::srgbToLinear(0.8)));
  EXPECT_EQ(body.size, Eigen::Vector3d(0.6, 0.3, 0.1));
  const MeshSpec head = onLink("head", MeshSpec::Kind::Sphere);
  ASSERT_TRUE(head.attachment.defaultColor);
  EXPECT_FLOAT_EQ(head.attachment.defaultColor->x(), static_cast<float>(image::srgbToLinear(0.9)));
  EXPECT_DOUBLE_EQ(head.radius, 0.07);
  // A mesh file without a material keeps its own colours; its scale is in X_LM.
  const MeshSpec foot = onLink("shin_lf", MeshSpec::Kind::File);
  EXPECT_FALSE(foot.attachment.color);
  EXPECT_FALSE(foot.attachment.defaultColor);
  EXPECT_NEAR(foot.attachment.X_LM.linear().col(0).norm(), 0.04, 1e-15);
  EXPECT_NEAR(foot.attachment.X_LM.translation().z(), -0.2, 1e-15);
}

TEST(Urdf, CollisionGeometryReplacesTheVisuals) {
  const Scene visual = loadScene(legged());
  const Scene collision = loadScene(legged(), {.geometry = UrdfGeometry::Collision});
  EXPECT_EQ(visual.meshes.size(), 17u);
  EXPECT_EQ(collision.meshes.size(), 10u);
  for (const MeshSpec& m : collision.meshes) EXPECT_FALSE(m.attachment.color || m.attachment.defaultColor);
}

TEST(Urdf, APackageIsFoundByTheNameInItsPackageXmlNotByItsFolder) {
  const fs::path root = freshDir("packages");
  // Folders named unlike their packages; a hidden folder and a package nested in a package are
  // not searched, as ROS does not.
  fs::create_directories(root / "src/some_folder/meshes");
  fs::create_directories(root / ".hidden/fake");
  fs::create_directories(root / "src/some_folder/inner/meshes");
  std::ofstream(root / "src/some_folder/package.xml") << "<package format=\"3\">\n  <name> my_robot </name>\n</package>\n";
  std::ofstream(root / ".hidden/fake/package.xml") << "<package><name>hidden_robot</name></package>\n";
  std::ofstream(root / "src/some_folder/inner/package.xml") << "<package><name>inner_robot</name></package>\n";
  fs::copy_file(test::source() / "tests/data/urdf/meshes/foot.stl", root / "src/some_folder/meshes/part.stl");
  fs::copy_file(test::source() / "tests/data/urdf/meshes/foot.stl", root / "src/some_folder/inner/meshes/part.stl");
  const fs::path elsewhere = freshDir("robot");
  auto robot = [&](const std::string& uri) {
    std::ofstream(elsewhere / "robot.urdf") << "<robot name=\"r\">\n  <link name=\"base\">\n    <visual><geometry><mesh filename=\""
                                            << uri << "\"/></geometry></visual>\n  </link>\n</robot>\n";
    return elsewhere / "robot.urdf";
  };
  const Scene scene = loadScene(robot("package://my_robot/meshes/part.stl"), {.packagePaths = {root}});
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].file, fs::canonical(root / "src/some_folder/meshes/part.stl"));

  const std::string byFolder = messageOf(robot("package://some_folder/meshes/part.stl"), {.packagePaths = {root}});
  EXPECT_NE(byFolder.find("unknown package 'some_folder' in mesh file 'package://some_folder/meshes/part.stl'"),
            std::string::npos)
      << byFolder;
  EXPECT_NE(byFolder.find("note: looked for a package.xml whose <name> is 'some_folder' under " + root.string()),
            std::string::npos)
      << byFolder;
  EXPECT_NE(messageOf(robot("package://hidden_robot/x.stl"), {.packagePaths = {root}}).find("unknown package"),
            std::string::npos);
  EXPECT_NE(messageOf(robot("package://inner_robot/meshes/part.stl"), {.packagePaths = {root}}).find("unknown package"),
            std::string::npos);
  // file:// URIs, absolute, inside an allowed folder.
  const Scene byUri = loadScene(robot("file://" + (root / "src/some_folder/meshes/part.stl").string()),
                                {.allowedPaths = {root}});
  EXPECT_EQ(byUri.meshes[0].file, fs::canonical(root / "src/some_folder/meshes/part.stl"));
}

TEST(Urdf, AYamlMeshMayNameAPackageToo) {
  const fs::path dir = freshDir("yaml_package");
  std::ofstream(dir / "scene.yaml") << "articula: 1\nfigure:\n  links:\n    - name: base\n      meshes:\n"
                                       "        - file: package://ur_description/meshes/ur5/collision/base.stl\n";
  const Scene scene = loadScene(dir / "scene.yaml", {.packagePaths = {robots()}});
  ASSERT_EQ(scene.meshes.size(), 1u);
  EXPECT_EQ(scene.meshes[0].file, fs::canonical(robots() / "ur_description/meshes/ur5/collision/base.stl"));
}

TEST(Urdf, AXacroFileIsRefusedWithTheCommandThatExpandsIt) {
  const fs::path dir = freshDir("xacro");
  std::ofstream(dir / "robot.urdf.xacro") << "<robot xmlns:xacro=\"http://www.ros.org/wiki/xacro\"/>\n";
  EXPECT_EQ(messageOf(dir / "robot.urdf.xacro"),
            (dir / "robot.urdf.xacro").string() +
                ": error: a xacro file is a macro program that makes a URDF; articula reads the URDF: expand it first: "
                "xacro robot.urdf.xacro > robot.urdf\n");
}

TEST(Urdf, DeclaringTheXacroNamespaceAloneIsFine) {
  // The Panda's expanded panda.urdf declares xmlns:xacro and uses none of it.
  EXPECT_EQ(messageOf(robots() / "panda_description/urdf/panda.urdf",
                      {.packagePaths = {robots()}, .geometry = UrdfGeometry::Collision}),
            "(loaded)");
}

TEST(Urdf, VisualMeshesThatAreNotVendoredAreALocatedError) {
  // The vendored robots keep only their collision meshes (tests/data/robots/README.md).
  const std::string message = messageOf(robots() / "ur_description/urdf/ur5.urdf", {.packagePaths = {robots()}});
  EXPECT_NE(message.find("ur5.urdf:7:15: error: visual 1 of link 'base_link_inertia': mesh file "
                         "'package://ur_description/meshes/ur5/visual/base.dae' does not exist"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace articula::scene

namespace articula::scene {
namespace {

TEST(UrdfInYaml, AYamlSceneTakesItsFigureFromAUrdfAndKeepsItsAnimationAndColours) {
  const fs::path dir = freshDir("yaml_figure");
  fs::create_directories(dir / "robots");
  fs::copy_file(legged(), dir / "robots/legged.urdf");
  fs::create_directories(dir / "robots/meshes");
  fs::copy_file(test::source() / "tests/data/urdf/meshes/foot.stl", dir / "robots/meshes/foot.stl");
  std::ofstream(dir / "walk.yaml") << "articula: 1\n"
                                      "units: {angle: deg}\n"
                                      "figure:\n"
                                      "  urdf: robots/legged.urdf\n"
                                      "  root: {origin: [0, 0, 0.45], rpy: [0, 0, 90]}\n"
                                      "  links: {head: {color: '#00ff00'}}\n"
                                      "animation:\n"
                                      "  channels:\n"
                                      "    - {joint: hip_rf, keys: [[0, 0], [2, 30]]}\n"
                                      "camera: {position: [2, 2, 1], target: [0, 0, 0.3]}\n";
  const Scene scene = loadScene(dir / "walk.yaml");
  EXPECT_EQ(scene.figure.linkCount(), 12);
  EXPECT_NEAR(scene.rootPosition.z(), 0.45, 1e-15);
  EXPECT_NEAR(scene.rootRpy.z(), std::numbers::pi / 2, 1e-15);
  EXPECT_EQ(scene.cameras.front().kind, CameraSpec::Kind::Fixed);
  EXPECT_EQ(scene.frameCount(), 61);
  const int hip = scene.figure.findJoint("hip_rf");
  EXPECT_NEAR(scene.jointUnitScale[static_cast<std::size_t>(hip)], std::numbers::pi / 180, 1e-18);
  std::vector<double> q(static_cast<std::size_t>(scene.figure.dof()));
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  scene.sample(2.0, q, X_WR);
  EXPECT_NEAR(q[static_cast<std::size_t>(hip)], std::numbers::pi / 6, 1e-12);
  for (const MeshSpec& m : scene.meshes)
    if (m.attachment.link == scene.figure.findLink("head")) {
      ASSERT_TRUE(m.attachment.color);
      EXPECT_EQ(*m.attachment.color, Eigen::Vector3f(0, 1, 0));
    }
}

TEST(UrdfInYaml, ErrorsInTheUrdfAndInTheOverridesAreLocatedInTheirFiles) {
  const fs::path dir = freshDir("yaml_figure_errors");
  std::ofstream(dir / "robot.urdf") << "<robot name=\"r\">\n  <link name=\"base\"/>\n  <link name=\"arm\"/>\n</robot>\n";
  std::ofstream(dir / "scene.yaml") << "articula: 1\nfigure:\n  urdf: robot.urdf\n";
  const std::string message = messageOf(dir / "scene.yaml");
  EXPECT_NE(message.find((dir / "robot.urdf").string() + ":3:9: error: link 'arm' is a second root"), std::string::npos)
      << message;

  std::ofstream(dir / "robot.urdf", std::ios::trunc) << "<robot name=\"r\">\n  <link name=\"base\"/>\n</robot>\n";
  std::ofstream(dir / "scene.yaml", std::ios::trunc) << "articula: 1\nfigure:\n  urdf: robot.urdf\n  links: {bsae: {color: red}}\n";
  EXPECT_EQ(messageOf(dir / "scene.yaml"), (dir / "scene.yaml").string() +
                                               ":4:11: error: the URDF has no link 'bsae' (did you mean 'base'?)\n"
                                               " 4 |   links: {bsae: {color: red}}\n"
                                               "   |           ^\n");
  std::ofstream(dir / "scene.yaml", std::ios::trunc) << "articula: 1\nfigure:\n  urdf: missing.urdf\n";
  EXPECT_NE(messageOf(dir / "scene.yaml").find("scene.yaml:3:9: error: URDF file 'missing.urdf' does not exist"),
            std::string::npos)
      << messageOf(dir / "scene.yaml");
}

}  // namespace
}  // namespace articula::scene
