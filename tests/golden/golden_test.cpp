// Golden images: every example scene rendered by the real `articula render --size 320x240
// --reference tests/golden` (pixel metric, its default thresholds) at three frames, which compares
// them with tests/golden/<scene>_<frame>.png and writes only what differs (and its diff) into the
// build tree. ARTICULA_UPDATE_GOLDENS=1 runs it with --update-reference instead (see README.md in
// this folder). ARTICULA_GL=egl-device|egl-surfaceless|osmesa is read by articula itself, so
// that CI runs the goldens once per back end; GoldenBackends compares the back ends with each
// other in-process, and GoldenMetric checks that each metric catches real changes.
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
#include "image/metric.hpp"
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
#include "support/run_support.hpp"

namespace fs = std::filesystem;
using namespace articula;

namespace {

constexpr int kWidth = 320, kHeight = 240;

bool updating() {
  const char* v = std::getenv("ARTICULA_UPDATE_GOLDENS");
  return v != nullptr && std::string(v) == "1";
}

struct Rig {
  scene::Scene scene;
  pipeline::Stage stage;
  render::Renderer renderer;
  pipeline::CameraRig cameras;
  geometry::Camera camera;  // the scene's first camera at frame 0

  explicit Rig(const std::string& name, const render::GlRequest& gl = render::test::requestedGl(), int width = kWidth,
               int height = kHeight)
      : Rig(scene::loadScene(test::sourcePath("scenes") / (name + ".yaml"), {{test::sourcePath("assets")}}), gl, width,
            height) {}

  Rig(scene::Scene loaded, const render::GlRequest& gl, int width, int h)
      : scene(std::move(loaded)),
        stage(pipeline::buildStage(scene)),
        renderer(pipeline::makeRenderer(scene, stage, settings(gl, width, h))),
        cameras(scene, stage, width, h),
        camera(cameraAt(0)) {}

  geometry::Camera cameraAt(int f) const {
    std::vector<double> q;
    std::vector<Eigen::Isometry3d> X_WL;
    pipeline::poseAt(scene, scene.frameTime(f), q, X_WL);
    return cameras.at(0, scene.frameTime(f), X_WL);
  }

  static render::Settings settings(const render::GlRequest& gl, int width, int height) {
    render::Settings s;  // what `articula render --size WxH` uses
    s.width = width;
    s.height = height;
    s.gl = gl;
    return s;
  }

  image::Image frame(int f) {
    std::vector<double> q;
    std::vector<Eigen::Isometry3d> X_WL;
    pipeline::poseAt(scene, scene.frameTime(f), q, X_WL);
    return renderer.draw(X_WL, cameras.at(0, scene.frameTime(f), X_WL));
  }
};

// The frames each scene is checked at: the first and two in between, spread over the clip.
std::vector<int> goldenFrames(const scene::Scene& s) {
  const int n = s.frameCount();
  return {0, n / 3, (2 * n) / 3};
}

// `articula render SCENE_ARGS --size 320x240 --frames F -o <build>/golden/NAME/NAME_#.png
// --reference tests/golden` (or --update-reference): the goldens are tests/golden/NAME_<frame>.png.
void checkGoldens(const std::string& name, const std::string& sceneArgs, const std::vector<int>& frames) {
  const fs::path out = test::freshDir("golden", name);
  std::string list;
  for (const int f : frames) list += (list.empty() ? "" : ",") + std::to_string(f);
  const std::string command = "LSAN_OPTIONS=\"${LSAN_OPTIONS:+$LSAN_OPTIONS:}print_suppressions=0\" " + test::articulaExe() + " render " + sceneArgs + " --size " + std::to_string(kWidth) + "x" +
                              std::to_string(kHeight) + " --frames " + list + " -q -o " + (out / (name + "_#.png")).string() +
                              " --reference " + test::sourcePath("tests/golden").string() +
                              (updating() ? " --update-reference" : "") + " 2>&1";
  const test::ShellResult r = test::capture(command);
  if (updating()) {
    EXPECT_EQ(r.exitCode, 0) << command << "\n" << r.output;
    std::printf("wrote tests/golden/%s_{%s}.png\n", name.c_str(), list.c_str());
    return;
  }
  // Exit 1: frames differ (each is named with its diff); 2: a golden is missing.
  EXPECT_EQ(r.exitCode, 0) << command << "\n"
                           << r.output << "(if the change is intended: ARTICULA_UPDATE_GOLDENS=1 ctest -L golden)";
  EXPECT_TRUE(test::listing(out).empty()) << "frames alike, yet files written into " << out.string();
}

// A parameter's name as GoogleTest allows it: no underscores.
std::string testName(std::string name) {
  name.erase(std::remove(name.begin(), name.end(), '_'), name.end());
  return name;
}

class Golden : public testing::TestWithParam<const char*> {};

TEST_P(Golden, FramesMatchTheGoldens) {
  const fs::path file = test::sourcePath("scenes") / (std::string(GetParam()) + ".yaml");
  checkGoldens(GetParam(), file.string(), goldenFrames(scene::loadScene(file, {{test::sourcePath("assets")}})));
}

INSTANTIATE_TEST_SUITE_P(Scenes, Golden,
                         testing::Values("ur5", "puma560", "stanford_arm", "walker", "interpolation"),
                         [](const testing::TestParamInfo<const char*>& p) { return testName(p.param); });

// Each kind of camera (scenes/ur5.yaml names one of each; its first, the automatic one, is the
// ur5 golden above): the goldens are ur5_camera_<camera>_<frame>.png.
class GoldenCamera : public testing::TestWithParam<const char*> {};

TEST_P(GoldenCamera, FramesMatchTheGoldens) {
  const fs::path file = test::sourcePath("scenes/ur5.yaml");
  checkGoldens(std::string("ur5_camera_") + GetParam(), file.string() + " --camera " + GetParam(),
               goldenFrames(scene::loadScene(file, {{test::sourcePath("assets")}})));
}

INSTANTIATE_TEST_SUITE_P(Ur5, GoldenCamera, testing::Values("turntable", "dolly", "wrist"),
                         [](const testing::TestParamInfo<const char*>& p) { return testName(p.param); });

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
  const int n = scene::loadScene(data / GetParam().urdf, options).frameCount();
  const bool collision = GetParam().geometry == scene::UrdfGeometry::Collision;
  checkGoldens(GetParam().name,
               (data / GetParam().urdf).string() + " --package-path " + (data / "robots").string() +
                   (collision ? " --collision" : ""),
               {15, n / 3, (2 * n) / 3});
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
    [](const testing::TestParamInfo<RobotGolden>& p) { return testName(p.param.name); });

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

// Each metric, at its defaults, must catch real changes on an example scene and pass what is no
// change: a 1 degree joint change and a one-pixel camera shift differ; the same frame rendered
// again, and re-encoded at another PNG level, is alike. At 160x120, to keep the suite fast.
constexpr int kSmallWidth = 160, kSmallHeight = 120;

class GoldenMetric : public testing::TestWithParam<image::Metric> {
 protected:
  static Rig& rig() {
    static Rig r("ur5", render::test::requestedGl(), kSmallWidth, kSmallHeight);
    return r;
  }
  static image::Verdict judge(const image::Image& reference, const image::Image& actual) {
    image::MetricOptions options;  // the defaults
    options.metric = GetParam();
    const image::Verdict v = image::judge(reference, actual, options);
    std::printf("%s: %s\n", std::string(image::name(GetParam())).c_str(), v.line.c_str());
    return v;
  }
};

TEST_P(GoldenMetric, OneDegreeOnTheUr5ShoulderLiftDiffers) {
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  pipeline::poseAt(rig().scene, rig().scene.frameTime(0), q, X_WL);  // sizes q and X_WL
  Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
  rig().scene.sample(rig().scene.frameTime(0), q, X_WR);
  const image::Image base = rig().renderer.draw(X_WL, rig().camera);

  const int link = rig().scene.figure.findLink("shoulder_lift");
  ASSERT_GE(link, 0);
  const int joint = rig().scene.figure.jointIndex(link);
  ASSERT_GE(joint, 0);
  q[static_cast<std::size_t>(joint)] += std::numbers::pi / 180;
  kinematics::forwardKinematics(rig().scene.figure, X_WR, q, X_WL);
  const image::Image moved = rig().renderer.draw(X_WL, rig().camera);

  const image::Verdict v = judge(base, moved);
  EXPECT_TRUE(v.sameSize);
  EXPECT_FALSE(v.alike) << v.line;
}

TEST_P(GoldenMetric, AOnePixelCameraShiftDiffers) {
  const image::Image base = rig().frame(0);

  // One pixel's worth in world units at the target's distance, along the image's x axis.
  const geometry::Camera& camera = rig().camera;
  geometry::Camera shifted = camera;
  const Eigen::Vector3d forward = (camera.target - camera.position).normalized();
  const Eigen::Vector3d right = forward.cross(camera.up).normalized();
  const double distance = (camera.target - camera.position).norm();
  const double pixel = 2 * distance * std::tan(camera.fovYDegrees * std::numbers::pi / 360) / kSmallHeight;
  shifted.position += pixel * right;
  shifted.target += pixel * right;
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  pipeline::poseAt(rig().scene, rig().scene.frameTime(0), q, X_WL);
  const image::Image moved = rig().renderer.draw(X_WL, shifted);

  const image::Verdict v = judge(base, moved);
  EXPECT_FALSE(v.alike) << v.line;
}

TEST_P(GoldenMetric, TheSameFrameRenderedAgainIsAlike) {
  const image::Image a = rig().frame(10), b = rig().frame(10);
  EXPECT_EQ(a, b);  // llvmpipe is deterministic
  const image::Verdict v = judge(a, b);
  EXPECT_TRUE(v.alike) << v.line;
  EXPECT_EQ(v.score, GetParam() == image::Metric::Ssim ? 1.0 : 0.0);
}

TEST_P(GoldenMetric, AReEncodeAtAnotherPngLevelIsAlike) {
  const image::Image frame = rig().frame(40);
  io::PngOptions other;  // the render's default is level 1, no row filter
  other.level = 9;
  other.filter = io::PngFilter::Adaptive;
  const std::vector<std::uint8_t> bytes = io::encodePng(frame, other);
  ASSERT_NE(bytes, io::encodePng(frame));
  const image::Verdict v = judge(frame, io::decodePng(bytes, "level9.png"));
  EXPECT_TRUE(v.alike) << v.line;
}

INSTANTIATE_TEST_SUITE_P(Metrics, GoldenMetric, testing::ValuesIn(image::kAllMetrics),
                         [](const testing::TestParamInfo<image::Metric>& p) { return std::string(image::name(p.param)); });

}  // namespace
