// Kochanek-Bartels (TCB): all-zero parameters give Catmull-Rom for even and uneven spacing,
// tension 1 gives zero tangents, and the tangents follow the textbook formula with Kochanek and
// Bartels' timing adjustment.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "animation/channel.hpp"
#include "support/hermite.hpp"

namespace articula::animation {
namespace {

using test::hermiteBasis;

std::vector<Key> keysAt(const std::vector<double>& t, const std::vector<double>& v) {
  std::vector<Key> keys;
  for (std::size_t k = 0; k < t.size(); ++k) keys.push_back({.t = t[k], .v = v[k]});
  return keys;
}

void expectSameCurve(const Channel& a, const Channel& b, double tolerance) {
  for (int i = 0; i <= 500; ++i) {
    const double t = a.firstTime() + (a.lastTime() - a.firstTime()) * i / 500.0;
    EXPECT_NEAR(a.sample(t), b.sample(t), tolerance) << "t = " << t;
  }
}

const std::vector<double> kValues = {1.0, -2.0, 0.5, 0.5, 3.0, -1.0};

TEST(Tcb, AllZeroIsCatmullRomForEvenSpacing) {
  const std::vector<Key> keys = keysAt({0.0, 0.5, 1.0, 1.5, 2.0, 2.5}, kValues);
  expectSameCurve(Channel({.keys = keys, .interpolation = Interpolation::Tcb}),
                  Channel({.keys = keys, .interpolation = Interpolation::CatmullRom}), 1e-12);
}

TEST(Tcb, AllZeroIsCatmullRomForUnevenSpacing) {
  const std::vector<Key> keys = keysAt({0.0, 0.4, 0.5, 1.7, 2.0, 4.5}, kValues);
  expectSameCurve(Channel({.keys = keys, .interpolation = Interpolation::Tcb}),
                  Channel({.keys = keys, .interpolation = Interpolation::CatmullRom}), 1e-12);
}

TEST(Tcb, TensionOneGivesZeroTangents) {
  std::vector<Key> keys = keysAt({0.0, 0.4, 0.5, 1.7, 2.0, 4.5}, kValues);
  for (Key& key : keys) key.tension = 1.0;
  const Channel channel({.keys = keys, .interpolation = Interpolation::Tcb});
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    for (double s : {0.1, 0.5, 0.8}) {
      const double t = keys[k].t + s * (keys[k + 1].t - keys[k].t);
      EXPECT_NEAR(channel.sample(t),
                  hermiteBasis(keys[k].t, keys[k + 1].t, keys[k].v, keys[k + 1].v, 0, 0, t), 1e-12);
    }
  }
}

// The textbook form: tangents per unit segment parameter, halves, then the timing adjustment
// 2 h_out / (h_in + h_out) and division by the segment length to get a slope per second.
struct TextbookTangents {
  double incoming, outgoing;
};

TextbookTangents textbook(double tension, double continuity, double bias, double vPrev, double v,
                          double vNext, double hIn, double hOut) {
  const double t = tension, c = continuity, b = bias;
  const double d0 = v - vPrev, d1 = vNext - v;
  const double outgoing =
      (1 - t) * (1 + b) * (1 + c) / 2 * d0 + (1 - t) * (1 - b) * (1 - c) / 2 * d1;
  const double incoming =
      (1 - t) * (1 + b) * (1 - c) / 2 * d0 + (1 - t) * (1 - b) * (1 + c) / 2 * d1;
  return {incoming * (2 * hIn / (hIn + hOut)) / hIn, outgoing * (2 * hOut / (hIn + hOut)) / hOut};
}

TEST(Tcb, InnerKeyTangentsFollowTheTextbookFormula) {
  // Keys 0 and 2 are plain (tension 1 there makes their tangents 0, so only key 1 matters).
  std::vector<Key> keys = keysAt({0.0, 0.3, 1.0}, {0.0, 1.0, 0.2});
  keys[0].tension = keys[2].tension = 1.0;
  keys[1].tension = 0.25;
  keys[1].continuity = -0.5;
  keys[1].bias = 0.4;
  const Channel channel({.keys = keys, .interpolation = Interpolation::Tcb});
  const TextbookTangents m = textbook(0.25, -0.5, 0.4, 0.0, 1.0, 0.2, 0.3, 0.7);
  for (double t : {0.05, 0.15, 0.29}) {
    EXPECT_NEAR(channel.sample(t), hermiteBasis(0.0, 0.3, 0.0, 1.0, 0.0, m.incoming, t), 1e-12);
  }
  for (double t : {0.31, 0.6, 0.95}) {
    EXPECT_NEAR(channel.sample(t), hermiteBasis(0.3, 1.0, 1.0, 0.2, m.outgoing, 0.0, t), 1e-12);
  }
}

TEST(Tcb, ContinuityMakesACorner) {
  // d0 = 2, d1 = 4 over a span of 2. Continuity 1: incoming (0 d0 + 2 d1) / 2 = 4, outgoing
  // (2 d0 + 0 d1) / 2 = 2, so the slope drops by 2 at the key; continuity 0: both 3.
  std::vector<Key> keys = keysAt({0.0, 1.0, 2.0}, {-1.0, 1.0, 5.0});
  const double d = 1e-6;
  auto kink = [&](const Channel& c) {
    return (c.sample(1.0 + d) - c.sample(1.0)) / d - (c.sample(1.0) - c.sample(1.0 - d)) / d;
  };
  EXPECT_NEAR(kink(Channel({.keys = keys, .interpolation = Interpolation::Tcb})), 0.0, 1e-4);
  keys[1].continuity = 1.0;
  EXPECT_NEAR(kink(Channel({.keys = keys, .interpolation = Interpolation::Tcb})), -2.0, 1e-4);
}

TEST(Tcb, EndKeysUseAPhantomNeighbourOnTheEndSecant) {
  // First key with tension 0.5: outgoing slope (1 - 0.5)(1 + b c) * secant.
  std::vector<Key> keys = keysAt({0.0, 2.0}, {0.0, 4.0});
  keys[0].tension = 0.5;
  keys[0].continuity = 0.5;
  keys[0].bias = 0.5;
  const Channel channel({.keys = keys, .interpolation = Interpolation::Tcb});
  const double m0 = 0.5 * (1 + 0.25) * 2.0, m1 = 2.0;
  for (double t : {0.2, 1.0, 1.9})
    EXPECT_NEAR(channel.sample(t), hermiteBasis(0, 2, 0, 4, m0, m1, t), 1e-12);
}

}  // namespace
}  // namespace articula::animation
