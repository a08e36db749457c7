// The segment hint is only a speed-up: hinted sampling returns the same bits as plain sampling for
// random and sequential times, whatever hint it starts from.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "animation/channel.hpp"
#include "animation/rotation_track.hpp"

namespace articula::animation {
namespace {

std::vector<Key> randomKeys(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> gap(0.01, 0.5), value(-2.0, 2.0), handle(-0.3, 0.3);
  std::vector<Key> keys;
  double t = -1.0;
  for (int k = 0; k < count; ++k) {
    t += gap(rng);
    Key key{.t = t, .v = value(rng)};
    key.interpolation =
        allInterpolations[static_cast<std::size_t>(rng() % allInterpolations.size())];
    if (rng() % 2 == 0) key.out = Handle{handle(rng), handle(rng)};
    if (rng() % 2 == 0) key.in = Handle{handle(rng), handle(rng)};
    key.tension = handle(rng);
    key.continuity = handle(rng);
    key.bias = handle(rng);
    keys.push_back(key);
  }
  return keys;
}

TEST(SegmentHint, RandomTimesMatchPlainSampling) {
  std::mt19937_64 rng(20240601);
  for (Extrapolation mode : allExtrapolations) {
    const Channel channel({.keys = randomKeys(rng, 40), .extrapolation = mode});
    std::uniform_real_distribution<double> time(channel.firstTime() - 5.0,
                                                channel.lastTime() + 5.0);
    std::size_t hint = 0;
    for (int i = 0; i < 2000; ++i) {
      const double t = time(rng);
      EXPECT_EQ(channel.sample(t, hint), channel.sample(t)) << "t = " << t;
    }
  }
}

TEST(SegmentHint, SequentialTimesMatchPlainSampling) {
  std::mt19937_64 rng(7);
  for (Extrapolation mode : allExtrapolations) {
    const Channel channel({.keys = randomKeys(rng, 40), .extrapolation = mode});
    std::size_t hint = 0;
    for (int f = 0; f < 3000; ++f) {
      const double t = channel.firstTime() - 2.0 + f / 120.0;
      EXPECT_EQ(channel.sample(t, hint), channel.sample(t)) << "t = " << t;
    }
  }
}

TEST(SegmentHint, AnyStartingHintIsAccepted) {
  std::mt19937_64 rng(99);
  const Channel channel({.keys = randomKeys(rng, 10)});
  for (std::size_t start :
       {std::size_t{0}, std::size_t{3}, std::size_t{8}, std::size_t{9}, std::size_t{10},
        std::size_t{12345}, std::numeric_limits<std::size_t>::max()}) {
    for (double t : {channel.firstTime(), channel.firstTime() + 0.3, channel.lastTime() - 1e-9,
                     channel.lastTime()}) {
      std::size_t hint = start;
      EXPECT_EQ(channel.sample(t, hint), channel.sample(t)) << "hint " << start << " t " << t;
      // Inside the keys the hint becomes a valid segment; at the last key no search runs.
      if (t < channel.lastTime()) {
        EXPECT_LT(hint, std::size_t{9}) << "hint " << start << " t " << t;
      }
    }
  }
}

TEST(SegmentHint, RotationTrackMatchesPlainSampling) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> gap(0.05, 0.5), coordinate(-1.0, 1.0);
  std::vector<RotationKey> keys;
  double t = 0.0;
  for (int k = 0; k < 20; ++k) {
    t += gap(rng);
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng))
            .normalized();
    keys.push_back(
        {.t = t, .q = q, .interpolation = allInterpolations[static_cast<std::size_t>(k) % 7]});
  }
  const RotationTrack track(keys, Interpolation::CatmullRom, Extrapolation::Cycle);
  std::size_t hint = 0;
  for (int f = 0; f < 1000; ++f) {
    const double time = -1.0 + f / 60.0;
    const Eigen::Quaterniond hinted = track.sample(time, hint), plain = track.sample(time);
    EXPECT_EQ(hinted.coeffs(), plain.coeffs()) << "t = " << time;
  }
}

}  // namespace
}  // namespace articula::animation
