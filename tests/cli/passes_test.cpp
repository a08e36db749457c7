// `articula render --pass ... --sidecar` end to end: the real executable on the real GL context,
// the files beside each frame, depth read back against the scene's analytic depth, the sidecar's
// projection checked against the ids pass, EXR depth read with OpenEXR, the saturation warning,
// --skip-existing over every file of a frame, and `articula visualize`.
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/png.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula {
namespace {

namespace fs = std::filesystem;
using test::listing;
using test::Outcome;
using test::runExecutable;

fs::path freshDir(const std::string& name) { return test::freshDir("passes_test", name); }

// tests/data/scenes/passes.yaml: the board's front face at planar depth 2.9 m (link 0, id 1),
// the ball centred on link 1's origin (id 2), the paddle (id 3).
std::string passesScene() { return test::sourcePath("tests/data/scenes/passes.yaml").string(); }

Outcome render(const fs::path& dir, const std::string& args) {
  return runExecutable("render " + passesScene() + " --size 160x120 -q -o " + (dir / "f_####.png").string() + " " +
                       args);
}

nlohmann::json readJson(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

TEST(PassesEndToEnd, EveryPassAndTheSidecarSitBesideEachFrameAndDepthIsTheBoardsDistance) {
  const fs::path dir = freshDir("all");
  const Outcome o = render(dir, "--frames 0-1 --pass color,depth,ids,normals --sidecar");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"f_0000.depth.png", "f_0000.ids.png", "f_0000.json",
                                                    "f_0000.normals.png", "f_0000.png", "f_0001.depth.png",
                                                    "f_0001.ids.png", "f_0001.json", "f_0001.normals.png",
                                                    "f_0001.png"}));
  const image::Image16 depth = io::readPng16(dir / "f_0000.depth.png");
  const image::Image16 ids = io::readPng16(dir / "f_0000.ids.png");
  ASSERT_EQ(depth.width, 160);
  ASSERT_EQ(depth.channels, 1);
  ASSERT_EQ(ids.channels, 1);
  EXPECT_EQ(io::readPng16(dir / "f_0000.normals.png").channels, 3);
  EXPECT_EQ(io::readPngText(dir / "f_0000.depth.png", "depth_kind"), "planar");
  EXPECT_EQ(io::readPngText(dir / "f_0000.depth.png", "depth_metres_per_unit"), "0.0001");
  int board = 0, off = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) {
      const int id = ids.at(x, y);
      EXPECT_LE(id, 3);
      EXPECT_EQ(id == 0, depth.at(x, y) == 0) << x << ", " << y << ": depth exactly where something is drawn";
      if (id != 1) continue;
      ++board;
      off += std::abs(depth.at(x, y) - 29000) > 1 ? 1 : 0;
    }
  EXPECT_GT(board, 2000);
  EXPECT_EQ(off, 0) << "board pixels more than one unit (0.1 mm) from 2.9 m";
}

TEST(PassesEndToEnd, TheSidecarsCameraPutsEachLinksOriginWhereTheIdsPassShowsIt) {
  const fs::path dir = freshDir("sidecar");
  const Outcome o = render(dir, "--frames 3 --pass color,ids --sidecar");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const nlohmann::json j = readJson(dir / "f_0003.json");
  const image::Image16 ids = io::readPng16(dir / "f_0003.ids.png");
  EXPECT_EQ(j["frame"], 3);
  EXPECT_DOUBLE_EQ(j["time"].get<double>(), 0.3);
  EXPECT_EQ(j["ids"]["links"], (nlohmann::json{{"1", "board"}, {"2", "ball"}, {"3", "paddle"}}));
  const auto matrix = [](const nlohmann::json& rows) {
    Eigen::Matrix4d m;
    for (std::size_t r = 0; r < 4; ++r)
      for (std::size_t c = 0; c < 4; ++c) m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
    return m;
  };
  Eigen::Matrix3d K;
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 3; ++c) K(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = j["camera"]["K"][r][c];
  const Eigen::Matrix4d X_CW = matrix(j["camera"]["world_from_camera"]).inverse();
  // The camera looks along world +x from (0, 0, 1): OpenCV's z forward, y down.
  EXPECT_TRUE((X_CW.block<1, 3>(2, 0).isApprox(Eigen::RowVector3d(1, 0, 0), 1e-12)));
  EXPECT_TRUE((X_CW.block<1, 3>(1, 0).isApprox(Eigen::RowVector3d(0, 0, -1), 1e-12)));
  for (const nlohmann::json& link : j["links"]) {
    SCOPED_TRACE(link["name"].get<std::string>());
    const Eigen::Vector4d p_C = X_CW * matrix(link["world_from_link"]).col(3);
    if (p_C.z() <= 0) {
      EXPECT_TRUE(link["origin_px"].is_null()) << "an origin on or behind the camera's plane has no pixel";
      continue;
    }
    const Eigen::Vector3d uv = K * p_C.head<3>();
    EXPECT_NEAR(link["origin_px"][0].get<double>(), uv.x() / uv.z(), 1e-9);
    EXPECT_NEAR(link["origin_px"][1].get<double>(), uv.y() / uv.z(), 1e-9);
  }
  // The ball is centred on its link's origin: the ids pass shows the ball there, and its box
  // holds that pixel.
  const nlohmann::json& ball = j["links"][1];
  const int u = static_cast<int>(std::lround(ball["origin_px"][0].get<double>()));
  const int v = static_cast<int>(std::lround(ball["origin_px"][1].get<double>()));
  EXPECT_EQ(ids.at(u, v), 2) << "at pixel " << u << ", " << v;
  EXPECT_LE(ball["bbox"][0].get<int>(), u);
  EXPECT_GE(ball["bbox"][2].get<int>(), u);
  EXPECT_LE(ball["bbox"][1].get<int>(), v);
  EXPECT_GE(ball["bbox"][3].get<int>(), v);
  // Its box is the ball's pixels' box: 0.2 m across at 2.5 m is about 9 pixels at this size.
  const int width = ball["bbox"][2].get<int>() - ball["bbox"][0].get<int>() + 1;
  EXPECT_NEAR(width, 0.2 / 2.5 * K(0, 0), 1.5);
  EXPECT_TRUE(j["links"][0]["origin_px"].is_null()) << "the board's origin is the world's, on the camera's plane";
}

TEST(PassesEndToEnd, ExrDepthIsMetresReadBackWithOpenExrAndColourMayBeLeftOut) {
  const fs::path dir = freshDir("exr");
  const Outcome o = render(dir, "--frames 2 --pass depth --depth-format exr");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(listing(dir), std::vector<std::string>{"f_0002.depth.exr"}) << "named from the pattern, no colour";
  Imf::InputFile file((dir / "f_0002.depth.exr").c_str());
  const Imath::Box2i window = file.header().dataWindow();
  ASSERT_EQ(window.max.x - window.min.x + 1, 160);
  ASSERT_EQ(window.max.y - window.min.y + 1, 120);
  std::vector<float> depth(160 * 120, -1.0f);
  Imf::FrameBuffer frame;
  frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(depth.data()), sizeof(float), sizeof(float) * 160));
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  EXPECT_NEAR(depth[60 * 160 + 80], 2.9, 1e-5) << "the centre of the view is on the board";
  EXPECT_EQ(depth[0], 0.0f) << "nothing drawn in the corner";
  std::string out;
  ASSERT_EQ(test::runShell(test::articulaExe() + " visualize " + (dir / "f_0002.depth.exr").string(), &out), 0) << out;
  const image::Image picture = io::readPng(dir / "f_0002.depth.vis.png");
  EXPECT_EQ(picture.pixel(0, 0)[0], 0);
  EXPECT_GE(picture.pixel(80, 60)[0], 40);
}

TEST(PassesEndToEnd, DepthBeyondTheScaleSaturatesWithOneWarningForTheRender) {
  const fs::path dir = freshDir("saturated");
  // Without -q, which hides warnings.
  const Outcome o = runExecutable("render " + passesScene() + " --size 160x120 -o " + (dir / "f_####.png").string() +
                                  " --frames 0-2 --pass depth --depth-scale 0.00002");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  std::size_t warnings = 0;
  for (std::size_t at = o.err.find("warning:"); at != std::string::npos; at = o.err.find("warning:", at + 1)) ++warnings;
  EXPECT_EQ(warnings, 1u) << o.err;
  // The board, 2.9 m away, is the deepest: 0.000045 m per unit holds up to 2.949 m.
  EXPECT_NE(o.err.find("articula: warning: depth up to 2.9 m does not fit the 16-bit depth PNGs at --depth-scale "
                       "0.00002 (at most 1.3107 m): 3 frames have pixels saturated at 65535; --depth-scale 0.000045 "
                       "would hold it\n"),
            std::string::npos)
      << o.err;
  EXPECT_EQ(io::readPng16(dir / "f_0000.depth.png").at(80, 60), 65535);
}

TEST(PassesEndToEnd, SkipExistingKeepsAFrameOnlyWhenAllItsFilesAreThere) {
  const fs::path dir = freshDir("skip");
  const std::string args = "--frames 0-1 --pass color,ids --sidecar";
  ASSERT_EQ(render(dir, args).exitCode, 0);
  Outcome o = runExecutable("render " + passesScene() + " --size 160x120 -o " + (dir / "f_####.png").string() + " " +
                            args + " --skip-existing");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_NE(o.err.find("skipping 2 frames already rendered"), std::string::npos) << o.err;
  fs::remove(dir / "f_0001.ids.png");
  o = runExecutable("render " + passesScene() + " --size 160x120 -o " + (dir / "f_####.png").string() + " " + args +
                    " --skip-existing");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_NE(o.err.find("skipping 1 frame already rendered"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("rendering 1 frame again"), std::string::npos) << o.err;
  EXPECT_TRUE(fs::exists(dir / "f_0001.ids.png"));
  // Other passes are other settings: nothing is kept.
  o = runExecutable("render " + passesScene() + " --size 160x120 -o " + (dir / "f_####.png").string() +
                    " --frames 0-1 --pass color,ids --skip-existing");
  EXPECT_NE(o.err.find("rendering 2 frames again"), std::string::npos) << o.err;
}

TEST(PassesEndToEnd, VisualizeWritesAnEightBitPictureOfEachPass) {
  const fs::path dir = freshDir("visualize");
  ASSERT_EQ(render(dir, "--frames 4 --pass depth,ids,normals").exitCode, 0);
  std::string out;
  ASSERT_EQ(test::runShell(test::articulaExe() + " visualize " + (dir / "f_0004.depth.png").string() + " " +
                               (dir / "f_0004.ids.png").string() + " " + (dir / "f_0004.normals.png").string(),
                           &out),
            0)
      << out;
  EXPECT_NE(out.find("f_0004.ids.png -> " + (dir / "f_0004.ids.vis.png").string()), std::string::npos) << out;
  const image::Image depth = io::readPng(dir / "f_0004.depth.vis.png");
  const image::Image ids = io::readPng(dir / "f_0004.ids.vis.png");
  ASSERT_EQ(depth.width, 160);
  EXPECT_EQ(depth.pixel(0, 0)[0], 0) << "nothing drawn: black";
  EXPECT_EQ(depth.pixel(80, 60)[0], 40) << "the board, the deepest surface: dark grey";
  const std::uint8_t* board = ids.pixel(80, 60);
  EXPECT_GT(board[0] + board[1] + board[2], 200);
  EXPECT_TRUE(fs::exists(dir / "f_0004.normals.vis.png"));
  ASSERT_EQ(test::runShell(test::articulaExe() + " visualize " + (dir / "f_0004.depth.png").string() + " -o " +
                               (dir / "depth_picture.png").string(),
                           &out),
            0)
      << out;
  EXPECT_EQ(io::readPng(dir / "depth_picture.png"), depth);
}

}  // namespace
}  // namespace articula
