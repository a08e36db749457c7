#pragma once
// What `compare` and `render --reference` take to judge images: --metric, --threshold (per
// metric), --max-fraction (pixel) and --report.
#include <filesystem>
#include <optional>
#include <string>

#include "image/metric.hpp"

namespace CLI {
class App;
}

namespace articula::cli {

struct MetricChoice {
  std::string metric = "pixel";            // pixel | ssim | flip (refused: not available)
  std::optional<std::string> threshold;    // pixel: levels 0-255 [3]; ssim: the least mean SSIM, 0-1
  std::optional<double> maxFraction;       // pixel only [0.001]
  std::optional<std::filesystem::path> report;  // .xml (JUnit) or .json
};

// Adds --metric, --threshold, --max-fraction and --report to a command.
void addMetricOptions(CLI::App& command, MetricChoice& choice);

// The metric and its limits. Throws InputError for flip (not available: why), a threshold out of
// its metric's range, --max-fraction with another metric than pixel, and a --report name that is
// neither .xml nor .json.
image::MetricOptions metricOptions(const MetricChoice& choice);

}  // namespace articula::cli
