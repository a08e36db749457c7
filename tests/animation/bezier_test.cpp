// Bezier: the cubic in the (t, v) plane through the handles, checked against the parametric curve
// sampled densely; handle clamping; automatic handles reproduce Catmull-Rom.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <vector>

#include "animation/channel.hpp"

namespace articula::animation {
namespace {

struct Point {
  double t, v;
};

// Densely sampled Bernstein form of one segment; v(t) by linear interpolation between samples.
class DenseBezier {
 public:
  DenseBezier(Point p0, Point p1, Point p2, Point p3, int samples = 200000) {
    for (int i = 0; i <= samples; ++i) {
      const double s = static_cast<double>(i) / samples, r = 1.0 - s;
      const double b0 = r * r * r, b1 = 3 * r * r * s, b2 = 3 * r * s * s, b3 = s * s * s;
      t_.push_back(b0 * p0.t + b1 * p1.t + b2 * p2.t + b3 * p3.t);
      v_.push_back(b0 * p0.v + b1 * p1.v + b2 * p2.v + b3 * p3.v);
    }
  }
  double operator()(double t) const {
    const std::size_t i =
        static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin());
    if (i == 0) return v_.front();
    if (i == t_.size()) return v_.back();
    const double w = (t - t_[i - 1]) / (t_[i] - t_[i - 1]);
    return v_[i - 1] + w * (v_[i] - v_[i - 1]);
  }

 private:
  std::vector<double> t_, v_;
};

Channel bezier(Key a, Key b) {
  return Channel({.keys = {a, b}, .interpolation = Interpolation::Bezier});
}

void expectMatches(const Channel& channel, const DenseBezier& reference, double tolerance) {
  const double t0 = channel.firstTime(), t1 = channel.lastTime();
  for (int i = 0; i <= 400; ++i) {
    const double t = t0 + (t1 - t0) * i / 400.0;
    EXPECT_NEAR(channel.sample(t), reference(t), tolerance) << "t = " << t;
  }
}

TEST(Bezier, MatchesTheParametricCurve) {
  const Channel channel = bezier({.t = 1.0, .v = 0.0, .out = Handle{0.8, 2.0}},
                                 {.t = 3.0, .v = 1.0, .in = Handle{-0.1, -1.5}});
  expectMatches(channel, DenseBezier({1.0, 0.0}, {1.8, 2.0}, {2.9, -0.5}, {3.0, 1.0}), 1e-7);
}

TEST(Bezier, FlatSpotInTimeIsSolvedByBisection) {
  // Both control points at the far end in time: dt/ds = 0 at s = 1/2, v(t) is vertical there.
  const Channel channel = bezier({.t = 0.0, .v = 0.0, .out = Handle{1.0, 1.0}},
                                 {.t = 1.0, .v = 1.0, .in = Handle{-1.0, -2.0}});
  expectMatches(channel, DenseBezier({0.0, 0.0}, {1.0, 1.0}, {0.0, -1.0}, {1.0, 1.0}), 1e-4);
}

TEST(Bezier, HandlesLeavingTheSegmentAreScaledAlongTheirDirection) {
  // out (3, 6) on a segment of length 1 becomes (1, 2); in (-4, 2) becomes (-1, 0.5).
  const Channel clamped = bezier({.t = 0.0, .v = 0.0, .out = Handle{3.0, 6.0}},
                                 {.t = 1.0, .v = 1.0, .in = Handle{-4.0, 2.0}});
  const Channel inside = bezier({.t = 0.0, .v = 0.0, .out = Handle{1.0, 2.0}},
                                {.t = 1.0, .v = 1.0, .in = Handle{-1.0, 0.5}});
  const DenseBezier reference({0.0, 0.0}, {1.0, 2.0}, {0.0, 1.5}, {1.0, 1.0});
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    EXPECT_NEAR(clamped.sample(t), inside.sample(t), 1e-12) << "t = " << t;
    EXPECT_NEAR(clamped.sample(t), reference(t), 1e-4) << "t = " << t;
  }
}

TEST(Bezier, HandlesPointingBackwardsInTimeCollapse) {
  const Channel backwards = bezier({.t = 0.0, .v = 0.0, .out = Handle{-0.5, 3.0}},
                                   {.t = 2.0, .v = 1.0, .in = Handle{0.25, 1.0}});
  const Channel collapsed = bezier({.t = 0.0, .v = 0.0, .out = Handle{0.0, 0.0}},
                                   {.t = 2.0, .v = 1.0, .in = Handle{0.0, 0.0}});
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 50.0;
    EXPECT_EQ(backwards.sample(t), collapsed.sample(t)) << "t = " << t;
  }
  // With both handles collapsed the curve is the straight line in (t, v), reparametrized.
  EXPECT_NEAR(collapsed.sample(0.5), 0.25, 1e-12);
}

TEST(Bezier, TimeStaysMonotoneSoTheCurveIsAFunction) {
  // Extreme clamped handles: sampling forward in time never jumps back along the curve, which
  // shows as a smooth, bounded sequence with all values on the reference curve.
  const Channel channel = bezier({.t = 0.0, .v = 0.0, .out = Handle{10.0, -10.0}},
                                 {.t = 1.0, .v = 1.0, .in = Handle{-10.0, 10.0}});
  expectMatches(channel, DenseBezier({0.0, 0.0}, {1.0, -1.0}, {0.0, 2.0}, {1.0, 1.0}), 1e-4);
}

TEST(Bezier, AutomaticHandlesAreCatmullRom) {
  std::vector<Key> keys = {{.t = 0.0, .v = 1.0},
                           {.t = 0.4, .v = -2.0},
                           {.t = 0.5, .v = 0.5},
                           {.t = 1.7, .v = 0.5},
                           {.t = 2.0, .v = 3.0}};
  const Channel automatic({.keys = keys, .interpolation = Interpolation::Bezier});
  const Channel catmullRom({.keys = keys, .interpolation = Interpolation::CatmullRom});
  // One explicit handle at exactly a third with the Catmull-Rom slope takes the iterative path.
  keys[1].out = Handle{0.1 / 3.0, (0.5 - 1.0) / 0.5 * (0.1 / 3.0) * 1.0000001};
  const Channel explicitHandle({.keys = keys, .interpolation = Interpolation::Bezier});
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 100.0;
    EXPECT_NEAR(automatic.sample(t), catmullRom.sample(t), 1e-12) << "t = " << t;
    EXPECT_NEAR(explicitHandle.sample(t), catmullRom.sample(t), 1e-6) << "t = " << t;
  }
}

TEST(Bezier, LinearExtrapolationFollowsTheEndHandles) {
  ChannelSpec spec{.keys = {{.t = 0.0, .v = 0.0, .out = Handle{0.5, 1.0}},
                            {.t = 1.0, .v = 1.0, .in = Handle{-0.25, 1.0}}},
                   .interpolation = Interpolation::Bezier,
                   .extrapolation = Extrapolation::Linear};
  const Channel channel(spec);
  EXPECT_DOUBLE_EQ(channel.sample(-1.0), -2.0);      // slope 1 / 0.5
  EXPECT_DOUBLE_EQ(channel.sample(2.0), 1.0 - 4.0);  // slope -1 / 0.25
  spec.keys[0].out = Handle{0.0, 1.0};               // vertical: documented slope 0
  spec.keys[1].in = Handle{0.0, 0.0};                // collapsed: towards P1 = (0, 1): slope 0
  const Channel degenerate(spec);
  EXPECT_DOUBLE_EQ(degenerate.sample(-1.0), 0.0);
  EXPECT_DOUBLE_EQ(degenerate.sample(3.0), 1.0);
}

}  // namespace
}  // namespace articula::animation
