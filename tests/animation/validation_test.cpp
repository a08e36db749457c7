// Broken preconditions throw std::invalid_argument with a message naming the key.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "animation/channel.hpp"
#include "animation/clip.hpp"
#include "animation/rotation_track.hpp"

namespace articula::animation {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::string channelError(ChannelSpec spec) {
  try {
    Channel channel(std::move(spec));
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

ChannelSpec twoKeys() {
  return {.keys = {{.t = 0.0, .v = 0.0}, {.t = 1.0, .v = 1.0}}};
}

TEST(Validation, ChannelNeedsAKey) {
  EXPECT_EQ(channelError({}), "animation::Channel: a channel needs at least one key");
}

TEST(Validation, KeyTimesMustIncreaseStrictly) {
  ChannelSpec spec = twoKeys();
  spec.keys.push_back({.t = 1.0, .v = 2.0});
  EXPECT_EQ(channelError(spec),
            "animation::Channel: key 2: time 1 is not after the previous key's time 1");
  spec.keys[2].t = 0.5;
  EXPECT_EQ(channelError(spec),
            "animation::Channel: key 2: time 0.5 is not after the previous key's time 1");
}

TEST(Validation, NonFiniteNumbersAreRejected) {
  ChannelSpec spec = twoKeys();
  spec.keys[1].t = kNan;
  EXPECT_EQ(channelError(spec), "animation::Channel: key 1: time is not finite");
  spec = twoKeys();
  spec.keys[0].v = kInf;
  EXPECT_EQ(channelError(spec), "animation::Channel: key 0: value is not finite");
  spec = twoKeys();
  spec.keys[1].bias = kNan;
  EXPECT_EQ(channelError(spec),
            "animation::Channel: key 1: tension, continuity and bias must be finite");
  spec = twoKeys();
  spec.keys[0].out = Handle{kInf, 0.0};
  EXPECT_EQ(channelError(spec), "animation::Channel: key 0: a handle is not finite");
}

TEST(Validation, ClampRangeMustBeOrdered) {
  ChannelSpec spec = twoKeys();
  spec.clamp = {{1.0, -1.0}};
  EXPECT_EQ(channelError(spec), "animation::Channel: clamp range [1, -1] is empty or not a number");
  spec.clamp = {{kNan, 1.0}};
  EXPECT_EQ(channelError(spec),
            "animation::Channel: clamp range [nan, 1] is empty or not a number");
  spec.clamp = {{-kInf, 1.0}};  // one-sided limits are fine
  EXPECT_NO_THROW(Channel{spec});
}

TEST(Validation, KeysTooCloseForAFiniteCurveAreRejected) {
  ChannelSpec spec = {
      .keys = {{.t = 0.0, .v = 0.0}, {.t = 1e-310, .v = 1e300}, {.t = 1.0, .v = 0.0}}};
  EXPECT_EQ(
      channelError(spec),
      "animation::Channel: the curve between key 0 and key 1 is not finite (keys too close in "
      "time or values too large)");
}

TEST(Validation, RotationTrackPreconditions) {
  using Q = Eigen::Quaterniond;
  EXPECT_THROW(RotationTrack({}, Interpolation::Linear, Extrapolation::Hold),
               std::invalid_argument);
  EXPECT_THROW(RotationTrack({{.t = 0.0}, {.t = 0.0}}, Interpolation::Linear, Extrapolation::Hold),
               std::invalid_argument);
  EXPECT_THROW(RotationTrack({{.t = 0.0, .q = Q(2.0, 0.0, 0.0, 0.0)}}, Interpolation::Linear,
                             Extrapolation::Hold),
               std::invalid_argument);
  EXPECT_THROW(RotationTrack({{.t = 0.0, .q = Q(kNan, 0.0, 0.0, 0.0)}}, Interpolation::Linear,
                             Extrapolation::Hold),
               std::invalid_argument);
  // Four printed decimals are close enough to unit norm, and get normalized.
  const RotationTrack track({{.t = 0.0, .q = Q(0.7071, 0.0, 0.0, 0.7071)}}, Interpolation::Linear,
                            Extrapolation::Hold);
  EXPECT_NEAR(track.sample(0.0).norm(), 1.0, 1e-15);
}

TEST(Validation, ClipTargets) {
  const Channel channel(twoKeys());
  EXPECT_THROW(Clip({{.target = -1, .channel = channel}}), std::invalid_argument);
  try {
    Clip({{.target = 3, .channel = channel},
          {.target = 0, .channel = channel},
          {.target = 3, .channel = channel}});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "animation::Clip: target 3 is driven by more than one channel");
  }
}

}  // namespace
}  // namespace articula::animation
