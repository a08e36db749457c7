// Writing a frame's files from what the render thread hands over (no GL: the passes are made up
// here): every file in place under its name with its text chunks, depth quantised at the scale
// with the saturation counted, and the sidecar's every field against the poses and camera.
#include "pipeline/frame_writer.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/exr.hpp"
#include "io/png.hpp"
#include "pipeline/stage.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {
namespace {

namespace fs = std::filesystem;
using render::Pass;

// A revolute joint (radians) and a prismatic one (metres).
constexpr const char* kScene = R"(articula: 1
units: {angle: deg}
figure:
  links:
    - name: base
      meshes: [{shape: box, size: [0.2, 0.2, 0.2]}]
    - name: arm
      joint: {name: turn, type: revolute, axis: [0, 0, 1], outer_frame: {origin: [0, 0, 0.2]}}
      meshes: [{shape: sphere, radius: 0.05}]
    - name: slider
      joint: {name: slide, type: prismatic, axis: [1, 0, 0], outer_frame: {origin: [0.3, 0, 0]}}
animation:
  fps: 10
  duration: 1
  channels:
    - {joint: turn, interpolation: linear, keys: [[0, 0], [1, 90]]}
    - {joint: slide, interpolation: linear, keys: [[0, 0], [1, 0.5]]}
)";

class FrameWriterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("articula-frame-writer-" + std::to_string(::getpid()) + "-" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    scene_ = scene::parseScene(kScene, dir_ / "scene.yaml");
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Frame 4 (t = 0.4 s) at 8x6: a depth with one pixel beyond 6.5535 m, ids of links 0 and 1.
  RenderedFrame frame() const {
    RenderedFrame r;
    r.frame = 4;
    r.time = scene_.frameTime(4);
    poseAt(scene_, r.time, r.q, r.X_WL);
    r.camera.position = {2, -2, 1};
    r.camera.target = {0, 0, 0.2};
    r.images.color = image::Image(8, 6);
    for (std::size_t i = 0; i < r.images.color.rgba.size(); ++i) r.images.color.rgba[i] = static_cast<std::uint8_t>(i);
    r.images.depth = image::DepthImage(8, 6, 1);
    r.images.ids = image::Image16(8, 6, 1);
    r.images.normals = image::Image16(8, 6, 3);
    for (int y = 1; y < 4; ++y)
      for (int x = 2; x < 6; ++x) {
        r.images.depth.pixel(x, y)[0] = 2.5f + 0.01f * static_cast<float>(x);
        r.images.ids.pixel(x, y)[0] = x < 4 ? 1 : 2;
        r.images.normals.pixel(x, y)[2] = 1000;
      }
    r.images.depth.pixel(5, 3)[0] = 8.25f;
    return r;
  }

  FrameWriter writer(const OutputSettings& settings) const {
    return FrameWriter(scene_, FrameOutputs(OutputPattern((dir_ / "frame_####.png").string()), settings), {},
                       "articula test render 0123", 8, 6);
  }

  std::vector<std::string> files() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir_))
      if (e.path().filename() != "scene.yaml") names.push_back(e.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path dir_;
  scene::Scene scene_;
};

TEST_F(FrameWriterTest, WritesEveryFileOfTheFrameWithWhatItHoldsInItsText) {
  OutputSettings settings;
  settings.passes = {Pass::Color, Pass::Depth, Pass::Ids, Pass::Normals};
  settings.sidecar = true;
  FrameWriter w = writer(settings);
  const RenderedFrame r = frame();
  w.write(r);
  EXPECT_EQ(files(), (std::vector<std::string>{"frame_0004.depth.png", "frame_0004.ids.png", "frame_0004.json",
                                               "frame_0004.normals.png", "frame_0004.png"}));
  image::Image color = io::readPng(dir_ / "frame_0004.png");
  image::Image want = r.images.color;
  for (std::size_t i = 3; i < want.rgba.size(); i += 4) want.rgba[i] = 255;  // RGB: opaque
  EXPECT_EQ(color, want);
  EXPECT_EQ(io::readPng16(dir_ / "frame_0004.ids.png"), r.images.ids);
  EXPECT_EQ(io::readPng16(dir_ / "frame_0004.normals.png"), r.images.normals);
  const image::Image16 depth = io::readPng16(dir_ / "frame_0004.depth.png");
  EXPECT_EQ(depth.at(0, 0), 0);
  EXPECT_EQ(depth.at(2, 1), 25200);
  EXPECT_EQ(depth.at(5, 3), 65535);
  for (const char* name : {"frame_0004.png", "frame_0004.depth.png", "frame_0004.ids.png", "frame_0004.normals.png"})
    EXPECT_EQ(io::readPngText(dir_ / name, "articula"), "articula test render 0123") << name;
  EXPECT_EQ(io::readPngText(dir_ / "frame_0004.depth.png", kPassKeyword), "depth");
  EXPECT_EQ(io::readPngText(dir_ / "frame_0004.depth.png", kDepthKindKeyword), "planar");
  EXPECT_EQ(io::readPngText(dir_ / "frame_0004.depth.png", kDepthScaleKeyword), "0.0001");
  EXPECT_EQ(io::readPngText(dir_ / "frame_0004.ids.png", kPassKeyword), "ids");
  EXPECT_EQ(io::readPngText(dir_ / "frame_0004.normals.png", kPassKeyword), "normals");
  EXPECT_EQ(io::readPngText(dir_ / "frame_0004.png", kPassKeyword), std::nullopt) << "colour as it always was";

  const DepthSaturation s = w.saturation();
  EXPECT_EQ(s.frames, 1);
  EXPECT_NEAR(s.maxDepth, 8.25, 1e-6);
  EXPECT_EQ(depthSaturationWarning(s, 1e-4),
            "depth up to 8.25 m does not fit the 16-bit depth PNGs at --depth-scale 0.0001 (at most 6.5535 m): "
            "1 frame has pixels saturated at 65535; --depth-scale 0.00013 would hold it");
  EXPECT_GE(1.3e-4 * 65535, 8.25);
}

// Files named by --pass-output are given relative to the sidecar's own folder.
TEST_F(FrameWriterTest, TheSidecarNamesFilesInOtherFoldersRelativeToItsOwn) {
  OutputSettings settings;
  settings.passes = {Pass::Color, Pass::Ids};
  settings.sidecar = true;
  settings.patterns[FileKind::Ids] = (dir_ / "ids" / "f_####.png").string();
  settings.patterns[FileKind::Sidecar] = (dir_ / "meta" / "f_####.json").string();
  FrameWriter(scene_, FrameOutputs(OutputPattern((dir_ / "rgb" / "frame_####.png").string()), settings), {},
              "articula test render 0123", 8, 6)
      .write(frame());
  std::ifstream in(dir_ / "meta" / "f_0004.json");
  ASSERT_TRUE(in);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["files"], (nlohmann::json{{"ids", "../ids/f_0004.png"}, {"color", "../rgb/frame_0004.png"}}));
  EXPECT_EQ(io::readPng16(dir_ / "ids" / "f_0004.png"), frame().images.ids);
}

TEST_F(FrameWriterTest, TheSidecarGivesTheCameraPosesPixelsBoxesAndJoints) {
  OutputSettings settings;
  settings.passes = {Pass::Color, Pass::Ids};
  settings.sidecar = true;
  writer(settings).write(frame());
  const RenderedFrame r = frame();
  std::ifstream in(dir_ / "frame_0004.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["articula"], "articula test render 0123");
  EXPECT_EQ(j["frame"], 4);
  EXPECT_DOUBLE_EQ(j["time"].get<double>(), 0.4);
  EXPECT_EQ(j["image"], (nlohmann::json{{"width", 8}, {"height", 6}}));
  EXPECT_EQ(j["files"], (nlohmann::json{{"ids", "frame_0004.ids.png"}, {"color", "frame_0004.png"}}));
  EXPECT_TRUE(j["depth"].is_null());
  EXPECT_TRUE(j["normals"].is_null());
  EXPECT_EQ(j["ids"]["links"], (nlohmann::json{{"1", "base"}, {"2", "arm"}, {"3", "slider"}}));

  const geometry::Intrinsics k = geometry::intrinsics(r.camera, 8, 6);
  const auto& camera = j["camera"];
  EXPECT_EQ(camera["name"], "default");
  EXPECT_EQ(camera["projection"], "perspective");
  EXPECT_DOUBLE_EQ(camera["fx"].get<double>(), k.fx);
  EXPECT_DOUBLE_EQ(camera["cx"].get<double>(), 3.5);
  EXPECT_DOUBLE_EQ(camera["cy"].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(camera["K"][0][0].get<double>(), k.fx);
  EXPECT_DOUBLE_EQ(camera["K"][1][2].get<double>(), 2.5);
  EXPECT_DOUBLE_EQ(camera["K"][2][2].get<double>(), 1);
  const auto matrixOf = [](const nlohmann::json& rows) {
    Eigen::Matrix4d m;
    for (int row = 0; row < 4; ++row)
      for (int c = 0; c < 4; ++c)
        m(row, c) = rows[static_cast<std::size_t>(row)][static_cast<std::size_t>(c)].get<double>();
    return m;
  };
  const Eigen::Matrix4d X_WC = matrixOf(camera["world_from_camera"]);
  EXPECT_EQ(X_WC, geometry::cameraPose(r.camera).matrix()) << "numbers that read back exactly";

  ASSERT_EQ(j["links"].size(), 3u);
  for (std::size_t l = 0; l < 3; ++l) {
    const auto& link = j["links"][l];
    EXPECT_EQ(link["id"], l + 1);
    const Eigen::Matrix4d X_WL = matrixOf(link["world_from_link"]);
    EXPECT_EQ(X_WL, r.X_WL[l].matrix());
    const Eigen::Matrix4d X_CL = matrixOf(link["camera_from_link"]);
    EXPECT_TRUE(X_CL.isApprox(X_WC.inverse() * X_WL, 1e-12));
    // The origin's pixel is K times its position in the camera frame.
    const Eigen::Vector3d p = k.matrix() * X_CL.block<3, 1>(0, 3);
    EXPECT_NEAR(link["origin_px"][0].get<double>(), p.x() / p.z(), 1e-9);
    EXPECT_NEAR(link["origin_px"][1].get<double>(), p.y() / p.z(), 1e-9);
  }
  EXPECT_EQ(j["links"][0]["bbox"], (nlohmann::json{2, 1, 3, 3}));
  EXPECT_EQ(j["links"][1]["bbox"], (nlohmann::json{4, 1, 5, 3}));
  EXPECT_TRUE(j["links"][2]["bbox"].is_null()) << "no pixel of the slider";

  ASSERT_EQ(j["joints"].size(), 2u);
  EXPECT_EQ(j["joints"][0]["name"], "turn");
  EXPECT_EQ(j["joints"][0]["unit"], "rad");
  EXPECT_DOUBLE_EQ(j["joints"][0]["value"].get<double>(), r.q[0]);
  EXPECT_NEAR(r.q[0], 0.4 * std::numbers::pi / 2, 1e-9);
  EXPECT_EQ(j["joints"][1]["name"], "slide");
  EXPECT_EQ(j["joints"][1]["unit"], "m");
  EXPECT_NEAR(j["joints"][1]["value"].get<double>(), 0.2, 1e-12);
}

TEST_F(FrameWriterTest, WithoutTheIdsPassTheSidecarHasNoIdsOrBoxesAndDepthSaysItsFormat) {
  OutputSettings settings;
  settings.passes = {Pass::Depth};
  settings.depthFormat = DepthFormat::Exr;
  settings.sidecar = true;
  FrameWriter w = writer(settings);
  w.write(frame());
  EXPECT_EQ(files(), (std::vector<std::string>{"frame_0004.depth.exr", "frame_0004.json"}));
  EXPECT_EQ(io::readExrDepth(dir_ / "frame_0004.depth.exr"), frame().images.depth);
  EXPECT_EQ(w.saturation().frames, 0) << "EXR holds any depth";
  std::ifstream in(dir_ / "frame_0004.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["depth"], (nlohmann::json{{"kind", "planar"}, {"format", "exr32"}, {"metres_per_unit", 1}, {"nothing", 0}}));
  EXPECT_TRUE(j["ids"].is_null());
  EXPECT_FALSE(j["links"][0].contains("bbox"));
  EXPECT_FALSE(j["links"][0].contains("id"));
  EXPECT_EQ(j["files"], (nlohmann::json{{"depth", "frame_0004.depth.exr"}}));
}

}  // namespace
}  // namespace articula::pipeline
