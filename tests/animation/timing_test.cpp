// Frame count and frame time rules (timing.hpp).
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "animation/timing.hpp"

namespace articula::animation {
namespace {

TEST(Timing, NonLoopingClipsIncludeBothEnds) {
  EXPECT_EQ(frameCount({.fps = 30, .duration = 2}), 61);
  EXPECT_EQ(frameCount({.fps = 30, .duration = 0}), 1);
  EXPECT_EQ(frameCount({.fps = 24, .duration = 1.0 / 24.0}), 2);
}

TEST(Timing, LoopingClipsDropTheCopyOfTheFirstFrame) {
  EXPECT_EQ(frameCount({.fps = 30, .duration = 2, .loop = true}), 60);
  EXPECT_EQ(frameCount({.fps = 30, .duration = 0, .loop = true}), 1);
}

TEST(Timing, RoundingOfDurationTimesFpsIsTolerated) {
  // 4.1 * 30 = 122.99999999999999 in binary floating point: still 123 frames of duration.
  ASSERT_LT(4.1 * 30.0, 123.0);
  EXPECT_EQ(frameCount({.fps = 30, .duration = 4.1}), 124);
  EXPECT_EQ(frameCount({.fps = 30, .duration = 4.1, .loop = true}), 123);
  // 8.3 * 30 = 249.00000000000003: not a 250th looping frame.
  ASSERT_GT(8.3 * 30.0, 249.0);
  EXPECT_EQ(frameCount({.fps = 30, .duration = 8.3, .loop = true}), 249);
  EXPECT_EQ(frameCount({.fps = 30, .duration = 8.3}), 250);
}

TEST(Timing, FractionalDurationKeepsEveryFrameInsideTheClip) {
  // 10.4 frames long: frames 0..10 lie inside [0, 10.4/fps] and inside [0, 10.4/fps) alike.
  EXPECT_EQ(frameCount({.fps = 10, .duration = 1.04}), 11);
  EXPECT_EQ(frameCount({.fps = 10, .duration = 1.04, .loop = true}), 11);
  EXPECT_EQ(frameCount({.fps = 10, .duration = 1.06, .loop = true}), 11);
}

TEST(Timing, FrameTimeComesFromTheIntegerFrame) {
  const Timing timing{.fps = 30, .duration = 400, .start = 0.25};
  EXPECT_EQ(frameTime(timing, 0), 0.25);
  EXPECT_EQ(frameTime(timing, 12000), 0.25 + 400.0);
  EXPECT_EQ(frameTime(timing, 7), 0.25 + 7.0 / 30.0);
  double accumulated = timing.start;  // what the rule avoids: drift from adding 1/30 each frame
  for (int f = 0; f < 12000; ++f) accumulated += 1.0 / 30.0;
  EXPECT_NE(accumulated, frameTime(timing, 12000));
}

TEST(Timing, BadTimingThrows) {
  EXPECT_THROW(frameCount({.fps = 0}), std::invalid_argument);
  EXPECT_THROW(frameCount({.fps = -30}), std::invalid_argument);
  EXPECT_THROW(frameCount({.fps = 30, .duration = -1}), std::invalid_argument);
  EXPECT_THROW(frameCount({.fps = 30, .duration = 1e300}), std::invalid_argument);
  EXPECT_THROW(frameCount({.fps = 30, .start = std::numeric_limits<double>::infinity()}),
               std::invalid_argument);
}

}  // namespace
}  // namespace articula::animation
