// Monotone (Fritsch-Carlson): no overshoot beyond the neighbouring key values, on data where
// Catmull-Rom does overshoot; tangents checked by hand where the limiter acts.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "animation/channel.hpp"
#include "support/hermite.hpp"

namespace articula::animation {
namespace {

using test::hermiteBasis;

// Plateaus, and steep rises around a gentle one with uneven spacing (where the mean of the
// secants alone would still overshoot, so the limiter must act): Catmull-Rom rings around both.
ChannelSpec plateaus(Interpolation kind) {
  return {.keys = {{.t = 0.0, .v = 0.0},
                   {.t = 1.0, .v = 0.0},
                   {.t = 1.2, .v = 1.0},
                   {.t = 3.0, .v = 1.0},
                   {.t = 3.5, .v = 0.9},
                   {.t = 3.6, .v = 5.0},
                   {.t = 4.6, .v = 5.5},
                   {.t = 4.7, .v = 9.0}},
          .interpolation = kind};
}

// The largest distance the curve leaves the range of each segment's two key values.
double worstOvershoot(const Channel& channel) {
  const std::vector<Key>& keys = channel.spec().keys;
  double worst = 0.0;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const double lo = std::min(keys[k].v, keys[k + 1].v), hi = std::max(keys[k].v, keys[k + 1].v);
    for (int i = 0; i <= 1000; ++i) {
      const double v = channel.sample(keys[k].t + (keys[k + 1].t - keys[k].t) * i / 1000.0);
      worst = std::max({worst, lo - v, v - hi});
    }
  }
  return worst;
}

TEST(Monotone, CatmullRomOvershootsThisData) {
  EXPECT_GT(worstOvershoot(Channel(plateaus(Interpolation::CatmullRom))), 0.05);
}

TEST(Monotone, StaysWithinNeighbouringKeyValues) {
  EXPECT_LE(worstOvershoot(Channel(plateaus(Interpolation::Monotone))), 1e-12);
}

TEST(Monotone, IsMonotoneWithinEachSegment) {
  const Channel channel(plateaus(Interpolation::Monotone));
  const std::vector<Key>& keys = channel.spec().keys;
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const double sign = keys[k + 1].v >= keys[k].v ? 1.0 : -1.0;
    double previous = keys[k].v;
    for (int i = 1; i <= 1000; ++i) {
      const double v = channel.sample(keys[k].t + (keys[k + 1].t - keys[k].t) * i / 1000.0);
      EXPECT_GE(sign * (v - previous), -1e-12) << "segment " << k << " step " << i;
      previous = v;
    }
  }
}

TEST(Monotone, TangentsByHand) {
  // Secants 1 and 90. Initial tangents 1, 45.5, 90. Segment 0 has (a, b) = (1, 45.5) outside the
  // circle of radius 3, so both scale by tau = 3 / sqrt(1 + 45.5^2); segment 1 is then fine.
  const Channel channel(
      {.keys = {{.t = 0.0, .v = 0.0}, {.t = 1.0, .v = 1.0}, {.t = 1.1, .v = 10.0}},
       .interpolation = Interpolation::Monotone});
  const double tau = 3.0 / std::sqrt(1.0 + 45.5 * 45.5);
  const double m0 = tau, m1 = tau * 45.5, m2 = 90.0;
  for (double t : {0.1, 0.5, 0.9}) {
    EXPECT_NEAR(channel.sample(t), hermiteBasis(0.0, 1.0, 0.0, 1.0, m0, m1, t), 1e-12);
  }
  for (double t : {1.01, 1.05, 1.09}) {
    EXPECT_NEAR(channel.sample(t), hermiteBasis(1.0, 1.1, 1.0, 10.0, m1, m2, t), 1e-12);
  }
}

TEST(Monotone, ExtremumKeyGetsAFlatTangent) {
  // v rises then falls: the tangent at the peak is 0, so the peak is not exceeded.
  const Channel channel({.keys = {{.t = 0, .v = 0}, {.t = 1, .v = 2}, {.t = 3, .v = 1}},
                         .interpolation = Interpolation::Monotone});
  EXPECT_NEAR(channel.sample(1.5), hermiteBasis(1, 3, 2, 1, 0.0, -0.5, 1.5), 1e-12);
  EXPECT_NEAR(channel.sample(0.5), hermiteBasis(0, 1, 0, 2, 2.0, 0.0, 0.5), 1e-12);
}

}  // namespace
}  // namespace articula::animation
