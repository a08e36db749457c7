// `articula render --show-frames` end to end on a URDF robot: every link's triad by default, the
// named links' alone with --show-frames LINK,..., the scene taken back when it follows the flag.
// (Triad lengths are checked in tests/pipeline, the pixel floor in tests/render, bad link names in
// the bad corpus.)
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "io/png.hpp"
#include "support/bad_corpus.hpp"
#include "support/run_support.hpp"

namespace {

namespace fs = std::filesystem;
using articula::test::runExecutable;
using articula::test::source;

std::string legged() { return (source() / "tests/data/urdf/legged.urdf").string(); }

// How many pixels of b differ from a's: what the triads cover.
int pixelsChanged(const fs::path& a, const fs::path& b) {
  const articula::image::Image imageA = articula::io::readPng(a), imageB = articula::io::readPng(b);
  int count = 0;
  for (std::size_t i = 0; i < imageA.rgba.size(); i += 4)
    count += !std::equal(imageA.rgba.begin() + static_cast<std::ptrdiff_t>(i),
                         imageA.rgba.begin() + static_cast<std::ptrdiff_t>(i + 3),
                         imageB.rgba.begin() + static_cast<std::ptrdiff_t>(i));
  return count;
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ShowFrames, EveryLinkOrTheNamedOnes) {
  const fs::path out = articula::test::freshDir("show_frames_test", "legged");
  const std::string common = " --size 320x240 -q --frames 0 -o ";
  ASSERT_EQ(runExecutable("render " + legged() + common + (out / "plain_####.png").string()).exitCode, 0);
  const auto all = runExecutable("render " + legged() + " --show-frames" + common + (out / "all_####.png").string());
  ASSERT_EQ(all.exitCode, 0) << all.err;
  const auto two =
      runExecutable("render " + legged() + " --show-frames body,thigh_lf" + common + (out / "two_####.png").string());
  ASSERT_EQ(two.exitCode, 0) << two.err;
  const int every = pixelsChanged(out / "plain_0000.png", out / "all_0000.png"),
            some = pixelsChanged(out / "plain_0000.png", out / "two_0000.png");
  EXPECT_GT(some, 100) << "the body's and a thigh's triads and the thigh's joint axis";
  EXPECT_GT(every, 2 * some) << "twelve links' triads";
}

// The flag takes an optional value, so `--show-frames SCENE` would give it the scene: the scene is
// handed back, and the render is the one with the flag after the scene.
TEST(ShowFrames, BeforeTheSceneStillShowsEveryLink) {
  const fs::path out = articula::test::freshDir("show_frames_test", "order");
  const std::string common = " --size 160x120 -q --frames 0 -o ";
  ASSERT_EQ(runExecutable("render " + legged() + " --show-frames" + common + (out / "after_####.png").string()).exitCode, 0);
  const auto before = runExecutable("render --show-frames " + legged() + common + (out / "before_####.png").string());
  ASSERT_EQ(before.exitCode, 0) << before.err;
  EXPECT_EQ(bytes(out / "before_0000.png"), bytes(out / "after_0000.png"));
  const auto none = runExecutable("render --show-frames");
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_NE(none.err.find("articula: error: scene is required"), std::string::npos) << none.err;
}

}  // namespace
