// Golden images: every example scene rendered in-process through the same path as
// `articula render` (loadScene, buildStage, makeRenderer, CameraRig, poseAt) at 320x240 and compared
// with tests/golden/<scene>_<frame>.png by image::compare with its default thresholds.
// ARTICULA_UPDATE_GOLDENS=1 writes the goldens instead (see README.md in this folder).
// ARTICULA_GL=egl-device|egl-surfaceless|osmesa renders through that back end (default: auto), so
// that CI runs the goldens once per back end; GoldenBackends compares the back ends with each other.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <numbers>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "image/compare.hpp"
#include "io/png.hpp"
#include "kinematics/figure.hpp"
#include "pipeline/cameras.hpp"
#include "pipeline/renderer_setup.hpp"
#include "pipeline/stage.hpp"
#include "render/gl_context.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace fs = std::filesystem;
using namespace articula;

namespace {

constexpr int kWidth = 320, kHeight = 240;

bool updating() {
  const char* v = std::getenv("ARTICULA_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

fs::path goldenDir() { return test::sourcePath("tests/golden"); }
fs::path outputDir() { return test::binaryPath("golden"); }

struct Rig {
  scene::Scene scene;
  pipeline::Stage stage;
  render::Renderer renderer;
  geometry::Camera camera;

  explicit Rig(const std::string& name, const render::GlRequest& gl = render::test::requestedGl())
      : Rig(scene::loadScene(test::sourcePath("scenes") / (name + ".yaml"),
                             {{test::sourcePath("assets")}}),
            gl) {}

  Rig(scene::Scene loaded, const render::GlRequest& gl)
      : scene(std::move(loaded)),
        stage(pipeline::buildStage(scene)),
        renderer(pipeline::makeRenderer(scene, stage, settings(gl))),
        camera(pipeline::CameraRig(scene, stage, kWidth, kHeight).at(0, 0.0, {})) {}

  static render::Settings settings(const render::GlRequest& gl) {
    render::Settings s;  // what `articula render --size 320x240` uses
    s.width = kWidth;
    s.height = kHeight;
    s.gl = gl;
    return s;
  }

  image::Image frame(int f) {
    std::vector<double> q;
    std::vector<Eigen::Isometry3d> X_WL;
    pipeline::poseAt(scene, scene.frameTime(f), q, X_WL);
    return renderer.draw(X_WL, camera);
  }
};

// The frames each scene is checked at: the first and two in between, spread over the clip.
std::vector<int> goldenFrames(const scene::Scene& s) {
  const int n = s.frameCount();
  return {0, n / 3, (2 * n) / 3};
}

// Compares (or, when updating, writes) one golden; reports a mismatch with the paths of the
// actual image and the diff written into the build tree.
void checkGolden(const std::string& name, const image::Image& actual) {
  const fs::path golden = goldenDir() / (name + ".png");
  if (updating()) {
    io::PngOptions small;  // goldens live in git: the smallest encoding
    small.level = 9;
    small.filter = io::PngFilter::Adaptive;
    io::writePng(actual, golden, small);
    std::printf("wrote %s\n", golden.string().c_str());
    return;
  }
  if (!fs::exists(golden)) {
    ADD_FAILURE() << "missing golden tests/golden/" << name << ".png: run ARTICULA_UPDATE_GOLDENS=1 ctest -L golden";
    return;
  }
  const image::Image reference = io::readPng(golden);
  const image::CompareOptions options;  // the documented defaults: threshold 3, maxFraction 0.001
  const image::CompareResult r = image::compare(reference, actual, options);
  if (r.alike) return;
  fs::create_directories(outputDir());
  const fs::path actualPath = outputDir() / (name + ".actual.png");
  io::writePng(actual, actualPath);
  std::string diffNote;
  if (r.sameSize) {
    const fs::path diffPath = outputDir() / (name + ".diff.png");
    io::writePng(image::diffImage(reference, actual, options.threshold), diffPath);
    diffNote = "\n  diff:     " + diffPath.string();
  }
  ADD_FAILURE() << name << ": " << image::summary(r, options) << "\n  golden:   " << golden.string()
                << "\n  actual:   " << actualPath.string() << diffNote
                << "\n  (if the change is intended: ARTICULA_UPDATE_GOLDENS=1 ctest -L golden)";
}

class Golden : public testing::TestWithParam<const char*> {};

TEST_P(Golden, FramesMatchTheGoldens) {
  Rig rig(GetParam());
  for (const int f : goldenFrames(rig.scene)) checkGolden(std::string(GetParam()) + "_" + std::to_string(f), rig.frame(f));
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden,
                         testing::Values("ur5", "puma560", "stanford_arm", "walker", "interpolation"),
                         [](const testing::TestParamInfo<const char*>& p) {
                           std::string name = p.param;
                           name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
                           return name;
                         });

// Robots from their URDF files, with no animation of their own: the joint sweep, at the first
// joint's upper limit (frame 15) and a third and two thirds into the sweep. The vendored robots
// carry only their collision meshes (tests/data/robots/README.md).
struct RobotGolden {
  const char* name;
  const char* urdf;  // under tests/data
  scene::UrdfGeometry geometry;
};

// For test listings: the name, not the struct's bytes.
void PrintTo(const RobotGolden& robot, std::ostream* out) { *out << robot.urdf; }

class GoldenRobot : public testing::TestWithParam<RobotGolden> {};

TEST_P(GoldenRobot, SweepFramesMatchTheGoldens) {
  const fs::path data = test::sourcePath("tests/data");
  scene::LoadOptions options;
  options.packagePaths = {data / "robots"};
  options.geometry = GetParam().geometry;
  Rig rig(scene::loadScene(data / GetParam().urdf, options), render::test::requestedGl());
  const int n = rig.scene.frameCount();
  for (const int f : {15, n / 3, (2 * n) / 3})
    checkGolden(std::string(GetParam().name) + "_" + std::to_string(f), rig.frame(f));
}

INSTANTIATE_TEST_SUITE_P(
    Urdf, GoldenRobot,
    testing::Values(RobotGolden{"legged", "urdf/legged.urdf", scene::UrdfGeometry::Visual},
                    RobotGolden{"ur5_urdf_collision", "robots/ur_description/urdf/ur5.urdf",
                                scene::UrdfGeometry::Collision},
                    RobotGolden{"panda_collision", "robots/panda_description/urdf/panda.urdf",
                                scene::UrdfGeometry::Collision},
                    // Real CAD meshes, visual: sub-millimetre triangles and the files' own materials.
                    RobotGolden{"ur5_wrist", "robots/ur_description/urdf/ur5_wrist.urdf",
                                scene::UrdfGeometry::Visual}),
    [](const testing::TestParamInfo<RobotGolden>& p) {
      std::string name = p.param.name;
      name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
      return name;
    });

// On llvmpipe every back end runs the same rasteriser: the goldens' frames are byte-identical
// through each back end this build has (egl-device where its device is Mesa's software one).
TEST(GoldenBackends, EveryBuiltBackEndGivesTheSameBytesOnLlvmpipe) {
  std::vector<render::GlRequest> requests;
  for (const render::GlBackend backend : render::builtGlBackends())
    if (backend != render::GlBackend::EglDevice) requests.push_back({.backend = backend, .device = std::nullopt});
  requests.push_back({.backend = render::GlBackend::EglDevice, .device = 0});
  for (const char* scene : {"ur5", "puma560", "stanford_arm", "walker", "interpolation"}) {
    std::vector<image::Image> reference;
    std::string referenceName;
    for (const render::GlRequest& request : requests) {
      Rig rig(scene, request);
      const render::GlContext& context = rig.renderer.context();
      const std::string backend = std::string(render::name(context.backend())) + " " + context.device();
      if (context.glRenderer().find("llvmpipe") == std::string::npos) continue;  // a GPU: differs
      std::vector<image::Image> frames;
      for (const int f : goldenFrames(rig.scene)) frames.push_back(rig.frame(f));
      if (reference.empty()) {
        reference = std::move(frames);
        referenceName = backend;
        continue;
      }
      for (std::size_t i = 0; i < frames.size(); ++i) {
        const image::CompareOptions exact{.threshold = 0, .maxFraction = 0};
        EXPECT_EQ(reference[i], frames[i])
            << scene << " frame " << i << ": " << backend << " against " << referenceName << ": "
            << image::summary(image::compare(reference[i], frames[i], exact), exact);
      }
    }
  }
}

// The tolerances must catch real changes, not only pass equal images.

TEST(GoldenTolerance, OneDegreeOnTheUr5ShoulderLiftDiffers) {
  Rig rig("ur5");
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  pipeline::poseAt(rig.scene, rig.scene.frameTime(0), q, X_WL);  // sizes q and X_WL
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  rig.scene.sample(rig.scene.frameTime(0), q, X_WR);
  const image::Image base = rig.renderer.draw(X_WL, rig.camera);

  const int link = rig.scene.figure.findLink("shoulder_lift");
  ASSERT_GE(link, 0);
  const int joint = rig.scene.figure.jointIndex(link);
  ASSERT_GE(joint, 0);
  q[static_cast<std::size_t>(joint)] += std::numbers::pi / 180;
  kinematics::forwardKinematics(rig.scene.figure, X_WR, q, X_WL);
  const image::Image moved = rig.renderer.draw(X_WL, rig.camera);

  const image::CompareResult r = image::compare(base, moved);
  EXPECT_FALSE(r.alike) << image::summary(r, {});
}

TEST(GoldenTolerance, AOnePixelCameraShiftDiffers) {
  Rig rig("ur5");
  const image::Image base = rig.frame(0);

  // One pixel's worth in world units at the target's distance, along the image's x axis.
  geometry::Camera shifted = rig.camera;
  const Eigen::Vector3d forward = (rig.camera.target - rig.camera.position).normalized();
  const Eigen::Vector3d right = forward.cross(rig.camera.up).normalized();
  const double distance = (rig.camera.target - rig.camera.position).norm();
  const double pixel = 2 * distance * std::tan(rig.camera.fovYDegrees * std::numbers::pi / 360) / kHeight;
  shifted.position += pixel * right;
  shifted.target += pixel * right;
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  pipeline::poseAt(rig.scene, rig.scene.frameTime(0), q, X_WL);
  const image::Image moved = rig.renderer.draw(X_WL, shifted);

  const image::CompareResult r = image::compare(base, moved);
  EXPECT_FALSE(r.alike) << image::summary(r, {});
}

TEST(GoldenTolerance, TheSameFrameTwiceIsIdentical) {
  Rig rig("ur5");
  const image::Image a = rig.frame(10), b = rig.frame(10);
  EXPECT_EQ(a, b);
}

}  // namespace
