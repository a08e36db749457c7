#pragma once
// The metrics `articula compare` and `render --reference` judge two images by, one verdict type
// for all: per-pixel thresholds (image/compare.hpp) or the mean SSIM (image/ssim.hpp).
#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "image/compare.hpp"
#include "image/image.hpp"

namespace articula::image {

enum class Metric {
  Pixel,  // compare(): alike when at most maxFraction of the pixels differ by more than threshold
  Ssim,   // ssim(): alike when the mean SSIM is at least minSsim
};
inline constexpr std::array kAllMetrics{Metric::Pixel, Metric::Ssim};
std::string_view name(Metric metric);  // "pixel", "ssim", as --metric spells them
std::optional<Metric> metricNamed(std::string_view name);

// The default SSIM limit, measured on the example scenes (docs/golden-testing.md, "Which
// metric"): a 1 degree joint change (0.992 on the UR5 at 160x120) and a one-pixel camera shift
// (0.926) score below it; another rasteriser (softpipe against llvmpipe's goldens) 0.985-0.997.
inline constexpr double kDefaultMinSsim = 0.995;

struct MetricOptions {
  Metric metric = Metric::Pixel;
  CompareOptions pixel;  // Pixel: the thresholds; every metric: the diff image's threshold
  double minSsim = kDefaultMinSsim;  // Ssim: alike when mean SSIM >= minSsim
};

struct Verdict {
  bool sameSize = true;
  bool alike = false;
  // Pixel: the fraction of pixels over the threshold (lower is better); Ssim: the mean SSIM
  // (higher is better). 0 for images of different sizes.
  double score = 0;
  // One line, starting with "alike: " or "differ: ", e.g. "differ: SSIM 0.951234 (limit 0.995)"
  // or compare()'s summary() for the pixel metric.
  std::string line;
};

// Judges actual against reference by options.metric. Images of different sizes differ. Throws
// std::invalid_argument for the SSIM of images smaller than kSsimWindow (check first).
Verdict judge(const Image& reference, const Image& actual, const MetricOptions& options);

// Whether a's score is better than b's under the metric (for choosing the closest alternative).
bool better(Metric metric, double a, double b);

}  // namespace articula::image
