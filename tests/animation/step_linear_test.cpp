// Step holds a key's value until the next key; linear is the straight line between keys.
#include <gtest/gtest.h>

#include <cmath>

#include "animation/channel.hpp"

namespace articula::animation {
namespace {

ChannelSpec keys(Interpolation kind) {
  return {.keys = {{.t = 0.0, .v = 1.0}, {.t = 1.0, .v = 3.0}, {.t = 4.0, .v = -3.0}},
          .interpolation = kind};
}

TEST(Step, HoldsTheStartKeyOfEachSegment) {
  const Channel channel(keys(Interpolation::Step));
  EXPECT_EQ(channel.sample(0.5), 1.0);
  EXPECT_EQ(channel.sample(std::nextafter(1.0, 0.0)), 1.0);
  EXPECT_EQ(channel.sample(1.0), 3.0);
  EXPECT_EQ(channel.sample(3.999), 3.0);
  EXPECT_EQ(channel.sample(4.0), -3.0);
}

TEST(Linear, IsTheStraightLine) {
  const Channel channel(keys(Interpolation::Linear));
  EXPECT_DOUBLE_EQ(channel.sample(0.25), 1.5);
  EXPECT_DOUBLE_EQ(channel.sample(0.5), 2.0);
  EXPECT_DOUBLE_EQ(channel.sample(2.5), 0.0);
  EXPECT_DOUBLE_EQ(channel.sample(3.0), -1.0);
  EXPECT_NEAR(channel.sample(std::nextafter(4.0, 0.0)), -3.0, 1e-14);
}

TEST(Step, PerKeyOverrideAffectsOnlyItsSegment) {
  ChannelSpec spec = keys(Interpolation::Linear);
  spec.keys[1].interpolation = Interpolation::Step;
  const Channel channel(spec);
  EXPECT_DOUBLE_EQ(channel.sample(0.5), 2.0);  // linear segment
  EXPECT_EQ(channel.sample(2.5), 3.0);         // step segment
}

}  // namespace
}  // namespace articula::animation
