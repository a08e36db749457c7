// Catmull-Rom: cubic Hermite with centred tangents at inner keys and one-sided ones at the ends,
// checked against the explicit Hermite basis functions.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "animation/channel.hpp"
#include "support/hermite.hpp"

namespace articula::animation {
namespace {

using test::hermiteBasis;

TEST(CatmullRom, HandComputedMidpoint) {
  // Tangents 1, 0, -1; at t = 0.5: h10 = 1/8, h01 = 1/2 => 1/8 + 1/2.
  const Channel channel({.keys = {{.t = 0, .v = 0}, {.t = 1, .v = 1}, {.t = 2, .v = 0}}});
  EXPECT_DOUBLE_EQ(channel.sample(0.5), 0.625);
  EXPECT_DOUBLE_EQ(channel.sample(1.5), 0.625);
}

TEST(CatmullRom, MatchesHermiteBasisOnUnevenKeys) {
  const std::vector<double> t = {0.0, 0.4, 0.5, 1.7, 2.0, 4.5};
  const std::vector<double> v = {1.0, -2.0, 0.5, 0.5, 3.0, -1.0};
  ChannelSpec spec;
  for (std::size_t k = 0; k < t.size(); ++k) spec.keys.push_back({.t = t[k], .v = v[k]});
  const Channel channel(spec);
  const std::size_t n = t.size();
  std::vector<double> m(n);
  m[0] = (v[1] - v[0]) / (t[1] - t[0]);
  m[n - 1] = (v[n - 1] - v[n - 2]) / (t[n - 1] - t[n - 2]);
  for (std::size_t k = 1; k + 1 < n; ++k) m[k] = (v[k + 1] - v[k - 1]) / (t[k + 1] - t[k - 1]);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    for (int i = 1; i < 20; ++i) {
      const double x = t[k] + (t[k + 1] - t[k]) * i / 20.0;
      EXPECT_NEAR(channel.sample(x),
                  hermiteBasis(t[k], t[k + 1], v[k], v[k + 1], m[k], m[k + 1], x), 1e-12)
          << "t = " << x;
    }
  }
}

TEST(CatmullRom, IsC1AtInnerKeys) {
  const Channel channel(
      {.keys = {{.t = 0, .v = 0}, {.t = 0.3, .v = 2}, {.t = 1.0, .v = -1}, {.t = 1.2, .v = 0}}});
  const double d = 1e-6;
  for (double key : {0.3, 1.0}) {
    const double left = (channel.sample(key) - channel.sample(key - d)) / d;
    const double right = (channel.sample(key + d) - channel.sample(key)) / d;
    EXPECT_NEAR(left, right, 1e-3) << "t = " << key;
  }
}

}  // namespace
}  // namespace articula::animation
