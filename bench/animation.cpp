// Sampling speed of the animation module: one channel with 100 keys at random and at sequential
// frame times, a 60-channel clip over 10 000 frames, and a rotation track.
// Run: bench_animation --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "animation/channel.hpp"
#include "animation/clip.hpp"
#include "animation/rotation_track.hpp"
#include "animation/timing.hpp"

namespace articula::animation {
namespace {

// `count` keys at random gaps of 0.05..0.2 s (about 12 s for 100 keys), values in [-2, 2].
std::vector<Key> makeKeys(std::mt19937_64& rng, int count, bool handles) {
  std::uniform_real_distribution<double> gap(0.05, 0.2), value(-2.0, 2.0), slope(-0.02, 0.02);
  std::vector<Key> keys;
  double t = 0.0;
  for (int k = 0; k < count; ++k) {
    Key key{.t = t, .v = value(rng)};
    if (handles) {  // explicit handles off the thirds: the Newton path
      key.out = Handle{0.02, slope(rng)};
      key.in = Handle{-0.03, slope(rng)};
    }
    keys.push_back(key);
    t += gap(rng);
  }
  return keys;
}

Interpolation kindArg(const benchmark::State& state) {
  return allInterpolations[static_cast<std::size_t>(state.range(0))];
}

void setKindLabel(benchmark::State& state, bool handles) {
  state.SetLabel(std::string(name(kindArg(state))) + (handles ? " (explicit handles)" : ""));
}

void channelRandom(benchmark::State& state, bool handles) {
  std::mt19937_64 rng(1);
  const Channel channel({.keys = makeKeys(rng, 100, handles), .interpolation = kindArg(state)});
  std::uniform_real_distribution<double> time(channel.firstTime(), channel.lastTime());
  std::vector<double> times(4096);
  for (double& t : times) t = time(rng);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(channel.sample(times[i]));
    i = (i + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
  setKindLabel(state, handles);
}

void channelSequential(benchmark::State& state, bool handles) {
  std::mt19937_64 rng(1);
  const Channel channel({.keys = makeKeys(rng, 100, handles), .interpolation = kindArg(state)});
  const Timing timing{.fps = 30.0, .duration = channel.lastTime()};
  const int frames = frameCount(timing);
  std::size_t hint = 0;
  int f = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(channel.sample(frameTime(timing, f), hint));
    if (++f == frames) f = 0;
  }
  state.SetItemsProcessed(state.iterations());
  setKindLabel(state, handles);
}

void BM_ChannelRandom(benchmark::State& state) {
  channelRandom(state, false);
}
void BM_ChannelSequential(benchmark::State& state) {
  channelSequential(state, false);
}
void BM_BezierHandlesRandom(benchmark::State& state) {
  channelRandom(state, true);
}
void BM_BezierHandlesSequential(benchmark::State& state) {
  channelSequential(state, true);
}
BENCHMARK(BM_ChannelRandom)->DenseRange(0, 6);
BENCHMARK(BM_ChannelSequential)->DenseRange(0, 6);
BENCHMARK(BM_BezierHandlesRandom)->Arg(5);
BENCHMARK(BM_BezierHandlesSequential)->Arg(5);

// Sequential frames without the hint: what the hint saves.
void BM_ChannelSequentialNoHint(benchmark::State& state) {
  std::mt19937_64 rng(1);
  const Channel channel({.keys = makeKeys(rng, 100, false)});
  const Timing timing{.fps = 30.0, .duration = channel.lastTime()};
  const int frames = frameCount(timing);
  int f = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(channel.sample(frameTime(timing, f)));
    if (++f == frames) f = 0;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ChannelSequentialNoHint);

// One iteration = a whole 60-channel clip (100 keys per channel, kinds mixed over the channels,
// cycling after about 12 s) sampled at 10 000 frames of 30 fps, with per-channel hints.
void BM_Clip60Channels10000Frames(benchmark::State& state) {
  std::mt19937_64 rng(2);
  std::vector<Clip::Track> tracks;
  for (int c = 0; c < 60; ++c) {
    tracks.push_back(
        {.target = c,
         .channel = Channel({.keys = makeKeys(rng, 100, false),
                             .interpolation = allInterpolations[static_cast<std::size_t>(c) % 7],
                             .extrapolation = Extrapolation::Cycle})});
  }
  const Clip clip(std::move(tracks));
  const Timing timing{.fps = 30.0, .duration = 10000.0 / 30.0, .loop = true};
  const int frames = frameCount(timing);
  std::vector<double> q(static_cast<std::size_t>(clip.targetCount()));
  std::vector<std::size_t> hints(clip.tracks().size(), 0);
  for (auto _ : state) {
    for (int f = 0; f < frames; ++f) {
      clip.sample(frameTime(timing, f), q, hints);
      benchmark::DoNotOptimize(q.data());
      benchmark::ClobberMemory();
    }
  }
  state.SetItemsProcessed(state.iterations() * frames * 60);
}
BENCHMARK(BM_Clip60Channels10000Frames)->Unit(benchmark::kMillisecond);

void BM_RotationTrackSequential(benchmark::State& state) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::vector<RotationKey> keys;
  for (int k = 0; k < 100; ++k) {
    keys.push_back(
        {.t = 0.1 * k,
         .q = Eigen::Quaterniond(coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng))
                  .normalized()});
  }
  const RotationTrack track(keys, allInterpolations[static_cast<std::size_t>(state.range(0))],
                            Extrapolation::Hold);
  const Timing timing{.fps = 30.0, .duration = track.lastTime()};
  const int frames = frameCount(timing);
  std::size_t hint = 0;
  int f = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(track.sample(frameTime(timing, f), hint));
    if (++f == frames) f = 0;
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(name(allInterpolations[static_cast<std::size_t>(state.range(0))])));
}
BENCHMARK(BM_RotationTrackSequential)->Arg(0)->Arg(1)->Arg(2);

}  // namespace
}  // namespace articula::animation

BENCHMARK_MAIN();
