// Comparing a 1280x720 frame pair (a benchmark, not a test; docs/PERFORMANCE.md, "Golden
// comparisons (issue 18)"): the pixel metric and the mean SSIM, one thread, as one of
// `render --reference`'s encoder workers runs them.
#include <benchmark/benchmark.h>

#include <cstdint>

#include "image/compare.hpp"
#include "image/ssim.hpp"

using namespace articula;

namespace {

// A frame-like pair: smooth shading with edges, the second with a shifted block (a moved limb).
std::pair<image::Image, image::Image> pair() {
  image::Image a(1280, 720);
  for (int y = 0; y < 720; ++y)
    for (int x = 0; x < 1280; ++x) {
      std::uint8_t* p = a.pixel(x, y);
      const bool inside = (x / 97 + y / 61) % 3 == 0;
      p[0] = static_cast<std::uint8_t>(inside ? 200 - y / 8 : 90 + x / 16);
      p[1] = static_cast<std::uint8_t>(inside ? 120 : 90 + y / 10);
      p[2] = static_cast<std::uint8_t>(inside ? 60 + x / 32 : 110);
      p[3] = 255;
    }
  image::Image b = a;
  for (int y = 300; y < 420; ++y)
    for (int x = 600; x < 760; ++x)
      for (int c = 0; c < 4; ++c) b.pixel(x, y)[c] = a.pixel(x - 3, y)[c];
  return {a, b};
}

void BM_Pixel(benchmark::State& state) {
  const auto [a, b] = pair();
  for (auto _ : state) benchmark::DoNotOptimize(image::compare(a, b));
}
BENCHMARK(BM_Pixel)->Unit(benchmark::kMillisecond);

void BM_Ssim(benchmark::State& state) {
  const auto [a, b] = pair();
  for (auto _ : state) benchmark::DoNotOptimize(image::ssim(a, b));
}
BENCHMARK(BM_Ssim)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
