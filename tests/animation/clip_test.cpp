// Clip: every channel writes its target, other entries stay, hinted sampling agrees.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "animation/clip.hpp"

namespace articula::animation {
namespace {

Clip twoTracks() {
  const Channel rising(
      {.keys = {{.t = 0, .v = 0}, {.t = 1, .v = 1}}, .interpolation = Interpolation::Linear});
  const Channel falling(
      {.keys = {{.t = 0.5, .v = 4}, {.t = 2, .v = 1}}, .interpolation = Interpolation::Linear});
  return Clip({{.target = 3, .channel = rising}, {.target = 1, .channel = falling}});
}

TEST(Clip, WritesEachTargetAndLeavesTheRest) {
  const Clip clip = twoTracks();
  EXPECT_EQ(clip.targetCount(), 4);
  EXPECT_EQ(clip.firstTime(), 0.0);
  EXPECT_EQ(clip.lastTime(), 2.0);
  std::vector<double> out(4, -7.0);
  clip.sample(0.5, out);
  EXPECT_EQ(out, (std::vector<double>{-7.0, 4.0, -7.0, 0.5}));
}

TEST(Clip, SamplesAWindowOfTargetsIntoItsOwnBuffer) {
  const Clip clip = twoTracks();
  std::vector<double> window(2, -7.0);  // targets 2 and 3
  clip.sampleRange(0.5, 2, window);
  EXPECT_EQ(window, (std::vector<double>{-7.0, 0.5}));
  std::vector<double> first(2, -7.0);  // targets 0 and 1
  clip.sampleRange(0.5, 0, first);
  EXPECT_EQ(first, (std::vector<double>{-7.0, 4.0}));
}

TEST(Clip, HintedSamplingAgrees) {
  const Clip clip = twoTracks();
  std::vector<std::size_t> hints(clip.tracks().size(), 0);
  std::vector<double> hinted(4), plain(4);
  for (int f = 0; f < 100; ++f) {
    const double t = -0.5 + f / 30.0;
    clip.sample(t, hinted, hints);
    clip.sample(t, plain);
    EXPECT_EQ(hinted, plain) << "t = " << t;
  }
}

TEST(Clip, EmptyClip) {
  const Clip clip;
  EXPECT_EQ(clip.targetCount(), 0);
  clip.sample(1.0, std::span<double>{});
}

}  // namespace
}  // namespace articula::animation
