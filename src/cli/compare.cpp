// `articula compare`: two PNG files held against the image thresholds; exit 1 when they differ,
// with a difference image on request.
#include <ostream>

#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "image/compare.hpp"
#include "io/png.hpp"

namespace articula::cli {

int compareCommand(const CompareOptions& options, std::ostream& out) {
  const image::Image reference = io::readPng(options.reference);
  const image::Image actual = io::readPng(options.actual);
  image::CompareOptions c;
  c.threshold = options.threshold;
  c.maxFraction = options.maxFraction;
  const image::CompareResult result = image::compare(reference, actual, c);
  out << image::summary(result, c) << '\n';
  if (options.diff && result.sameSize) io::writePng(image::diffImage(reference, actual, c.threshold), *options.diff, {});
  return result.alike ? kOk : kNegative;
}

}  // namespace articula::cli
