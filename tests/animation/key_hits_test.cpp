// Sampling at a key's time returns the key's value exactly, for every kind of interpolation, with
// and without a segment hint, alone and mixed in one channel.
#include <gtest/gtest.h>

#include <cstddef>
#include <vector>

#include "animation/channel.hpp"

namespace articula::animation {
namespace {

std::vector<Key> unevenKeys() {
  return {{.t = -0.3, .v = 0.1}, {.t = 0.0, .v = 2.5}, {.t = 0.1, .v = -1.0 / 3.0},
          {.t = 0.75, .v = 0.7}, {.t = 2.0, .v = 0.7}, {.t = 2.05, .v = 1e-3},
          {.t = 3.3, .v = -4.25}};
}

void expectKeyHits(const Channel& channel) {
  std::size_t hint = 0;
  for (const Key& key : channel.spec().keys) {
    EXPECT_EQ(channel.sample(key.t), key.v) << "t = " << key.t;
    EXPECT_EQ(channel.sample(key.t, hint), key.v) << "t = " << key.t;
  }
}

TEST(KeyHits, EveryInterpolationKind) {
  for (Interpolation kind : allInterpolations) {
    SCOPED_TRACE(std::string(name(kind)));
    expectKeyHits(Channel({.keys = unevenKeys(), .interpolation = kind}));
  }
}

TEST(KeyHits, BezierWithExplicitHandlesAndTcbParameters) {
  std::vector<Key> keys = unevenKeys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const double x = static_cast<double>(k);
    keys[k].out = Handle{0.05 + 0.01 * x, 0.3 - 0.1 * x};
    keys[k].in = Handle{-0.02 - 0.03 * x, 0.2 * x};
    keys[k].tension = 0.1 * x - 0.3;
    keys[k].continuity = 0.5 - 0.1 * x;
    keys[k].bias = 0.05 * x;
  }
  expectKeyHits(Channel({.keys = keys, .interpolation = Interpolation::Bezier}));
  expectKeyHits(Channel({.keys = keys, .interpolation = Interpolation::Tcb}));
}

TEST(KeyHits, MixedKindsInOneChannel) {
  std::vector<Key> keys = unevenKeys();
  for (std::size_t k = 0; k < keys.size(); ++k) {
    keys[k].interpolation = allInterpolations[k % allInterpolations.size()];
  }
  for (Extrapolation mode : allExtrapolations) {
    expectKeyHits(Channel({.keys = keys, .extrapolation = mode}));
  }
}

TEST(KeyHits, SingleKeyIsConstant) {
  for (Extrapolation mode : allExtrapolations) {
    const Channel channel({.keys = {{.t = 1.5, .v = -2.0}}, .extrapolation = mode});
    for (double t : {-1e9, 0.0, 1.5, 1.5000001, 7.0, 1e9}) EXPECT_EQ(channel.sample(t), -2.0);
  }
}

}  // namespace
}  // namespace articula::animation
