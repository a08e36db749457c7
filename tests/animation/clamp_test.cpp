// A clamp (joint limits) applies after interpolation and extrapolation, to every sample.
#include <gtest/gtest.h>

#include <limits>

#include "animation/channel.hpp"

namespace articula::animation {
namespace {

TEST(Clamp, CutsCatmullRomOvershoot) {
  ChannelSpec spec{
      .keys = {{.t = 0, .v = 0}, {.t = 1, .v = 0}, {.t = 2, .v = 1}, {.t = 3, .v = 1}}};
  const Channel free(spec);
  EXPECT_LT(free.sample(0.5), 0.0);  // the overshoot being clamped
  EXPECT_GT(free.sample(2.5), 1.0);
  spec.clamp = {{0.0, 1.0}};
  const Channel clamped(spec);
  EXPECT_EQ(clamped.sample(0.5), 0.0);
  EXPECT_EQ(clamped.sample(2.5), 1.0);
  EXPECT_EQ(clamped.sample(1.5), free.sample(1.5));  // untouched inside the limits
}

TEST(Clamp, AppliesToKeysAndExtrapolation) {
  const Channel channel({.keys = {{.t = 0, .v = -2}, {.t = 1, .v = 2}},
                         .interpolation = Interpolation::Linear,
                         .extrapolation = Extrapolation::Linear,
                         .clamp = {{-1.0, 1.5}}});
  EXPECT_EQ(channel.sample(0.0), -1.0);
  EXPECT_EQ(channel.sample(1.0), 1.5);
  EXPECT_EQ(channel.sample(10.0), 1.5);
  EXPECT_EQ(channel.sample(-10.0), -1.0);
  EXPECT_DOUBLE_EQ(channel.sample(0.5), 0.0);
}

TEST(Clamp, OneSidedLimit) {
  const Channel channel({.keys = {{.t = 0, .v = 0}, {.t = 1, .v = 2}},
                         .interpolation = Interpolation::Linear,
                         .extrapolation = Extrapolation::Linear,
                         .clamp = {{0.0, std::numeric_limits<double>::infinity()}}});
  EXPECT_EQ(channel.sample(-3.0), 0.0);
  EXPECT_DOUBLE_EQ(channel.sample(3.0), 6.0);
}

}  // namespace
}  // namespace articula::animation
