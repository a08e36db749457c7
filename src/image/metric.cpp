#include "image/metric.hpp"

#include <iomanip>
#include <sstream>

#include "image/ssim.hpp"

namespace articula::image {

std::string_view name(Metric metric) {
  switch (metric) {
    case Metric::Pixel: return "pixel";
    case Metric::Ssim: return "ssim";
  }
  return "";  // unreachable: every metric is listed above
}

std::optional<Metric> metricNamed(std::string_view text) {
  for (const Metric m : kAllMetrics)
    if (name(m) == text) return m;
  return std::nullopt;
}

Verdict judge(const Image& reference, const Image& actual, const MetricOptions& options) {
  const CompareResult pixels = compare(reference, actual, options.pixel);
  Verdict v;
  v.sameSize = pixels.sameSize;
  if (!pixels.sameSize) {
    v.line = summary(pixels, options.pixel);
    return v;
  }
  switch (options.metric) {
    case Metric::Pixel:
      v.alike = pixels.alike;
      v.score = pixels.fraction;
      v.line = summary(pixels, options.pixel);
      break;
    case Metric::Ssim: {
      v.score = pixels.maxDifference == 0 ? 1.0 : ssim(reference, actual);
      v.alike = v.score >= options.minSsim;
      std::ostringstream line;
      line << (v.alike ? "alike: " : "differ: ");
      if (pixels.maxDifference == 0) {
        line << "identical (SSIM 1)";
      } else {
        line << "SSIM " << std::fixed << std::setprecision(6) << v.score << std::defaultfloat << " (limit "
             << options.minSsim << "); max difference " << pixels.maxDifference << "/255";
      }
      v.line = line.str();
      break;
    }
  }
  return v;
}

bool better(Metric metric, double a, double b) {
  switch (metric) {
    case Metric::Pixel: return a < b;
    case Metric::Ssim: return a > b;
  }
  return false;  // unreachable: every metric is listed above
}

}  // namespace articula::image
