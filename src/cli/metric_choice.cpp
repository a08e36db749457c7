#include "cli/metric_choice.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <system_error>

#include "cli/option_checks.hpp"
#include "common/error.hpp"
#include "pipeline/reference.hpp"

namespace articula::cli {
namespace {

double number(const std::string& option, const std::string& text) {
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw InputError(option + " '" + text + "': not a number");
  return value;
}

}  // namespace

void addMetricOptions(CLI::App& command, MetricChoice& choice) {
  command.add_option("--metric", choice.metric, "pixel (per-pixel thresholds) or ssim (mean SSIM) [pixel]")
      ->check(CLI::IsMember({"pixel", "ssim", "flip"}));
  command.add_option("--threshold", choice.threshold,
                     "pixel: per-channel difference that counts, 0-255 [3]; ssim: the least mean SSIM, 0-1 [0.995]");
  command.add_option("--max-fraction", choice.maxFraction, "pixel: largest fraction of differing pixels [0.001]")
      ->check(finiteRange(0, 1, "must be a fraction from 0 to 1"));
  command.add_option("--report", choice.report, "write a report: FILE.xml (JUnit XML) or FILE.json");
}

image::MetricOptions metricOptions(const MetricChoice& choice) {
  if (choice.metric == "flip")
    throw InputError("--metric flip: not available: no LDR-FLIP implementation could be checked against the published "
                     "reference values (NVIDIA's test image pair was not to be had), and articula ships no unchecked "
                     "metric; use --metric ssim (docs/cli.md, \"compare\")");
  image::MetricOptions options;
  options.metric = image::metricNamed(choice.metric).value();  // CLI11 checked the name
  if (choice.report) (void)pipeline::reportFormat(*choice.report);
  switch (options.metric) {
    case image::Metric::Pixel:
      if (choice.threshold) {
        const double t = number("--threshold", *choice.threshold);
        if (t != std::floor(t) || t < 0 || t > 255)
          throw InputError("--threshold " + *choice.threshold + ": --metric pixel takes a whole number of levels, 0-255");
        options.pixel.threshold = static_cast<int>(t);
      }
      if (choice.maxFraction) options.pixel.maxFraction = *choice.maxFraction;
      break;
    case image::Metric::Ssim:
      if (choice.maxFraction) throw InputError("--max-fraction applies to --metric pixel; --metric ssim takes --threshold");
      if (choice.threshold) {
        const double t = number("--threshold", *choice.threshold);
        if (t < 0 || t > 1) throw InputError("--threshold " + *choice.threshold + ": --metric ssim takes the least mean SSIM, 0-1");
        options.minSsim = t;
      }
      break;
  }
  return options;
}

}  // namespace articula::cli
