// `articula render`'s cameras end to end (tests/data/scenes/cameras.yaml): --camera all writes
// what separate runs write, byte for byte; the command-line overrides, a still at --time and
// --joints, and --orbit draw what the scene's own cameras and frames draw.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "image/raster.hpp"
#include "io/png.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace fs = std::filesystem;
using namespace articula;

namespace {

fs::path camerasScene() { return test::sourcePath("tests/data/scenes/cameras.yaml"); }

std::string render(const std::string& args, std::string* output = nullptr, const fs::path& scene = camerasScene()) {
  return std::to_string(
      test::runShell(test::articulaExe() + " render " + scene.string() + " --size 96x54 " + args + " 2>&1", output));
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Decoded pixels only: files of different runs carry different stamps.
bool samePixels(const fs::path& a, const fs::path& b) { return io::readPng(a) == io::readPng(b); }

TEST(RenderCameras, CameraAllWritesWhatSeparateRunsWriteByteForByte) {
  const fs::path dir = test::freshDir("cameras_test", "all");
  ASSERT_EQ(render("-q --frames 0,7 --camera all -o " + (dir / "all/{camera}/f_##.png").string()), "0");
  const std::vector<std::string> cameras{"still", "dolly", "turntable", "wrist", "automatic"};
  for (const std::string& camera : cameras) {
    SCOPED_TRACE(camera);
    ASSERT_EQ(render("-q --frames 0,7 --camera " + camera + " -o " + (dir / camera / "f_##.png").string()), "0");
    for (const char* frame : {"f_00.png", "f_07.png"}) {
      const fs::path together = dir / "all" / camera / frame, alone = dir / camera / frame;
      ASSERT_TRUE(fs::exists(together)) << together;
      EXPECT_EQ(bytes(together), bytes(alone)) << together << " and " << alone;
    }
  }
  EXPECT_EQ(test::listing(dir / "all"), (std::vector<std::string>{"automatic", "dolly", "still", "turntable", "wrist"}));
  // Each camera's own picture: no two cameras draw the same frame.
  EXPECT_FALSE(samePixels(dir / "still/f_07.png", dir / "dolly/f_07.png"));
}

TEST(RenderCameras, EachCamerasSidecarNamesItAndGivesItsPose) {
  const fs::path dir = test::freshDir("cameras_test", "sidecar");
  ASSERT_EQ(render("-q --frames 4 --camera all --sidecar -o " + (dir / "{camera}/f_##.png").string()), "0");
  for (const char* camera : {"still", "wrist"}) {
    std::ifstream in(dir / camera / "f_04.json");
    ASSERT_TRUE(in) << camera;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["camera"]["name"], camera);
  }
  // The still camera stands where the scene puts it: [1.6, -1.2, 1.0], the last column of its pose.
  std::ifstream in(dir / "still/f_04.json");
  const auto pose = nlohmann::json::parse(in)["camera"]["world_from_camera"];
  EXPECT_NEAR(pose[0][3].get<double>(), 1.6, 1e-9);
  EXPECT_NEAR(pose[1][3].get<double>(), -1.2, 1e-9);
  EXPECT_NEAR(pose[2][3].get<double>(), 1.0, 1e-9);
}

TEST(RenderCameras, OverridesDrawWhatTheSceneCameraTheyCopyDraws) {
  const fs::path dir = test::freshDir("cameras_test", "overrides");
  ASSERT_EQ(render("-q --frames 5 --camera still -o " + (dir / "still/f_##.png").string()), "0");
  // The automatic camera moved to the 'still' camera's place and lens.
  ASSERT_EQ(render("-q --frames 5 --camera automatic --camera-position 1.6,-1.2,1.0 --camera-target 0.1,0,0.4 --fov 40 -o " +
                   (dir / "moved/f_##.png").string()),
            "0");
  EXPECT_TRUE(samePixels(dir / "still/f_05.png", dir / "moved/f_05.png"));
  ASSERT_EQ(render("-q --frames 5 --camera automatic -o " + (dir / "automatic/f_##.png").string()), "0");
  EXPECT_FALSE(samePixels(dir / "still/f_05.png", dir / "automatic/f_05.png"));
}

TEST(RenderCameras, AStillAtATimeOrWithJointsIsTheFrameThatShowsThem) {
  const fs::path dir = test::freshDir("cameras_test", "still");
  ASSERT_EQ(render("-q --frames 10 --camera still -o " + (dir / "clip/f_##.png").string()), "0");  // t = 1 s at 10 fps
  ASSERT_EQ(render("-q --time 1 --camera still -o " + (dir / "time.png").string()), "0");
  EXPECT_TRUE(samePixels(dir / "clip/f_10.png", dir / "time.png"));
  // At t = 1 the keyframes say turn 60, arm -30; given at t = 0 they draw the same arm.
  ASSERT_EQ(render("-q --joints turn=60,arm=-30 --camera still -o " + (dir / "joints.png").string()), "0");
  EXPECT_TRUE(samePixels(dir / "clip/f_10.png", dir / "joints.png"));
  ASSERT_EQ(render("-q --time 0 --camera still -o " + (dir / "start.png").string()), "0");
  EXPECT_FALSE(samePixels(dir / "clip/f_10.png", dir / "start.png"));
}

// A still frames its own pose, not the clip's: the UR5's joint sweep covers a disc two arms wide,
// a pose of it fills the image to the automatic camera's margin (its ids pass: the silhouette).
TEST(RenderCameras, AStillFramesItsOwnPose) {
  const fs::path dir = test::freshDir("cameras_test", "still_framing");
  const fs::path robots = test::sourcePath("tests/data/robots");
  const std::string robot = (robots / "ur_description/urdf/ur5.urdf").string() + " --package-path " + robots.string() +
                            " --collision --size 160x90 --pass color,ids -q ";
  auto fill = [&](const std::string& args, const std::string& name) {
    EXPECT_EQ(test::runShell(test::articulaExe() + " render " + robot + args + " -o " + (dir / (name + "_#.png")).string()), 0);
    const image::Image16 ids = io::readPng16(dir / (name + "_0.ids.png"));
    int left = ids.width, right = -1, top = ids.height, bottom = -1;
    for (int y = 0; y < ids.height; ++y)
      for (int x = 0; x < ids.width; ++x)
        if (ids.at(x, y) != 0) {
          left = std::min(left, x);
          right = std::max(right, x);
          top = std::min(top, y);
          bottom = std::max(bottom, y);
        }
    EXPECT_TRUE(left > 0 && top > 0 && right < ids.width - 1 && bottom < ids.height - 1) << name << " touches the border";
    return std::max(static_cast<double>(right - left + 1) / ids.width, static_cast<double>(bottom - top + 1) / ids.height);
  };
  const double still = fill("--joints shoulder_lift_joint=-1.2,elbow_joint=1.5", "still");
  EXPECT_GE(still, 0.8) << "a still fills the image to the 8% margin";
  const double inTheSweep = fill("--frames 0", "sweep");
  EXPECT_LT(inTheSweep, 0.7) << "frame 0 of the sweep is framed with the whole sweep";
}

TEST(RenderCameras, OrbitTurnsTheCameraOnceOverTheClipAndAStillSceneIntoATurn) {
  const fs::path dir = test::freshDir("cameras_test", "orbit");
  // The arm of cameras.yaml without its animation and cameras: one frame, the automatic camera.
  std::ifstream in(camerasScene());
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const fs::path still = dir / "still.yaml";
  std::ofstream(still) << text.substr(0, text.find("animation:"));
  std::string output;
  ASSERT_EQ(render("-o " + (dir / "plain/f_###.png").string(), &output, still), "0") << output;
  EXPECT_NE(output.find("1 of 1 frames"), std::string::npos) << output;
  // With --orbit: a 4 s turn at 30 fps, from the automatic camera's azimuth round again (at the
  // distance that frames the figure from every side).
  ASSERT_EQ(render("--orbit --frames 0,60 -o " + (dir / "orbit/f_###.png").string(), &output, still), "0") << output;
  EXPECT_NE(output.find("2 of 120 frames"), std::string::npos) << output;
  EXPECT_FALSE(samePixels(dir / "orbit/f_000.png", dir / "orbit/f_060.png")) << "half way round";
}

}  // namespace
