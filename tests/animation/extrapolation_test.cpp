// Before the first and after the last key: hold, linear (the curve's end slope), cycle,
// cycle-offset and ping-pong.
#include <gtest/gtest.h>

#include <cmath>

#include "animation/channel.hpp"

namespace articula::animation {
namespace {

// Keys at 1, 1.5, 3 (period 2) with values 0, 2, 1: first and last values differ.
ChannelSpec spec(Extrapolation mode, Interpolation kind = Interpolation::CatmullRom) {
  return {.keys = {{.t = 1.0, .v = 0.0}, {.t = 1.5, .v = 2.0}, {.t = 3.0, .v = 1.0}},
          .interpolation = kind,
          .extrapolation = mode};
}

TEST(Extrapolation, HoldKeepsTheEndValues) {
  const Channel channel(spec(Extrapolation::Hold));
  EXPECT_EQ(channel.sample(0.999), 0.0);
  EXPECT_EQ(channel.sample(-100.0), 0.0);
  EXPECT_EQ(channel.sample(3.001), 1.0);
  EXPECT_EQ(channel.sample(1e12), 1.0);
}

TEST(Extrapolation, LinearContinuesTheEndSlope) {
  // Catmull-Rom end tangents are the one-sided secants: 4 at the start, -2/3 at the end.
  const Channel channel(spec(Extrapolation::Linear));
  EXPECT_DOUBLE_EQ(channel.sample(0.0), -4.0);
  EXPECT_DOUBLE_EQ(channel.sample(6.0), 1.0 - 2.0);
  const Channel step(spec(Extrapolation::Linear, Interpolation::Step));
  EXPECT_EQ(step.sample(-5.0), 0.0);
  EXPECT_EQ(step.sample(5.0), 1.0);
}

TEST(Extrapolation, LinearIsTangentToEveryKindOfCurve) {
  // The extrapolated line leaves the curve with the curve's own slope: compare one-sided
  // difference quotients just inside and just outside each end.
  const double d = 1e-6;
  for (Interpolation kind : allInterpolations) {
    if (kind == Interpolation::Step) continue;
    const Channel c(spec(Extrapolation::Linear, kind));
    const double inStart = (c.sample(1.0 + d) - c.sample(1.0)) / d;
    const double outStart = (c.sample(1.0) - c.sample(1.0 - d)) / d;
    const double inEnd = (c.sample(3.0) - c.sample(3.0 - d)) / d;
    const double outEnd = (c.sample(3.0 + d) - c.sample(3.0)) / d;
    EXPECT_NEAR(inStart, outStart, 1e-4) << name(kind);
    EXPECT_NEAR(inEnd, outEnd, 1e-4) << name(kind);
  }
}

TEST(Extrapolation, CycleRepeatsThePeriod) {
  const Channel channel(spec(Extrapolation::Cycle));
  // Not t = 1: 1 + 2 is the last key itself, inside the keys, where no extrapolation applies.
  for (double t : {1.2, 1.5, 2.2, 2.9}) {
    for (double n : {-3.0, -1.0, 1.0, 2.0, 1000.0}) {
      EXPECT_NEAR(channel.sample(t + 2.0 * n), channel.sample(t), 1e-9) << t << " + 2 * " << n;
    }
  }
  EXPECT_EQ(channel.sample(5.0), 0.0);                  // t = first + 2 periods
  EXPECT_NEAR(channel.sample(3.0 + 1e-12), 0.0, 1e-9);  // just past the end: the start again
  EXPECT_NEAR(channel.sample(1.0 - 1e-12), 1.0, 1e-9);  // just before the start: the end
}

TEST(Extrapolation, CycleOffsetContinuesFromTheLastValue) {
  const Channel channel(spec(Extrapolation::CycleOffset));
  for (double t : {1.0, 1.2, 1.5, 2.2, 2.9}) {
    for (double n : {-3.0, -1.0, 1.0, 2.0, 1000.0}) {
      EXPECT_NEAR(channel.sample(t + 2.0 * n), channel.sample(t) + n * 1.0, 1e-9)
          << t << " + 2 * " << n;
    }
  }
  EXPECT_NEAR(channel.sample(3.0 + 1e-9), 1.0, 1e-6);  // no jump at the period boundary
  EXPECT_NEAR(channel.sample(1.0 - 1e-9), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(channel.sample(5.0), 2.0);
}

TEST(Extrapolation, PingPongMirrorsAtBothEnds) {
  const Channel channel(spec(Extrapolation::PingPong));
  for (double d : {0.1, 0.5, 1.3, 1.99}) {
    EXPECT_NEAR(channel.sample(3.0 + d), channel.sample(3.0 - d), 1e-12) << d;
    EXPECT_NEAR(channel.sample(1.0 - d), channel.sample(1.0 + d), 1e-12) << d;
    EXPECT_NEAR(channel.sample(1.0 + d + 4.0 * 7), channel.sample(1.0 + d), 1e-9) << d;
  }
  EXPECT_EQ(channel.sample(5.0), 0.0);  // back at the start after one round trip
  EXPECT_EQ(channel.sample(7.0), 1.0);
}

}  // namespace
}  // namespace articula::animation
