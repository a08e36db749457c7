#include "image/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace articula::image {
namespace {

Size sizeOf(const Image& image) {
  return {image.width, image.height};
}

std::string text(Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

// Percentages of tiny fractions would print as "0.000%", which reads as "nothing differs".
std::string percent(double fraction) {
  std::ostringstream out;
  const double p = 100.0 * fraction;
  if (p > 0 && p < 0.001) {
    out << "<0.001%";
  } else {
    out << std::fixed << std::setprecision(3) << p << '%';
  }
  return out.str();
}

int largestChannelDifference(const std::uint8_t* a, const std::uint8_t* b) {
  int largest = 0;
  for (int c = 0; c < 4; ++c) largest = std::max(largest, std::abs(int{a[c]} - int{b[c]}));
  return largest;
}

}  // namespace

CompareResult compare(const Image& reference, const Image& actual, const CompareOptions& options) {
  CompareResult r;
  r.referenceSize = sizeOf(reference);
  r.actualSize = sizeOf(actual);
  if (r.referenceSize != r.actualSize) {
    r.sameSize = false;
    r.alike = false;
    r.psnr = 0;
    return r;
  }
  r.total = static_cast<std::size_t>(reference.width) * static_cast<std::size_t>(reference.height);
  // Sums of squares fit easily: 255^2 * 4 channels * 2^40 pixels < 2^64.
  std::uint64_t sumOfSquares = 0;
  for (std::size_t i = 0; i < r.total; ++i) {
    const std::uint8_t* a = reference.rgba.data() + 4 * i;
    const std::uint8_t* b = actual.rgba.data() + 4 * i;
    int largest = 0;
    for (int c = 0; c < 4; ++c) {
      const int d = std::abs(int{a[c]} - int{b[c]});
      largest = std::max(largest, d);
      sumOfSquares += static_cast<std::uint64_t>(d * d);
    }
    r.maxDifference = std::max(r.maxDifference, largest);
    if (largest > options.threshold) ++r.differing;
  }
  if (r.total > 0) {
    r.fraction = static_cast<double>(r.differing) / static_cast<double>(r.total);
    if (sumOfSquares > 0) {
      const double mse = static_cast<double>(sumOfSquares) / (4.0 * static_cast<double>(r.total));
      r.psnr = 10.0 * std::log10(255.0 * 255.0 / mse);
    }
  }
  r.alike = r.fraction <= options.maxFraction;
  return r;
}

std::string summary(const CompareResult& r, const CompareOptions& options) {
  if (!r.sameSize) return "differ: sizes " + text(r.referenceSize) + " and " + text(r.actualSize);
  const std::string verdict = r.alike ? "alike: " : "differ: ";
  if (r.maxDifference == 0) return verdict + "identical (" + std::to_string(r.total) + " pixels)";
  std::ostringstream out;
  out << verdict << r.differing << " of " << r.total << " pixels (" << percent(r.fraction)
      << ") exceed " << options.threshold << "/255; max difference " << r.maxDifference
      << "/255; PSNR " << std::fixed << std::setprecision(1) << r.psnr << " dB (limit "
      << percent(options.maxFraction) << ")";
  return out.str();
}

Image diffImage(const Image& reference, const Image& actual, int threshold) {
  if (sizeOf(reference) != sizeOf(actual)) {
    throw std::invalid_argument("diffImage: sizes " + text(sizeOf(reference)) + " and " +
                                text(sizeOf(actual)) + " differ");
  }
  Image out(reference.width, reference.height);
  const double floorLevel = std::max(threshold, 1);
  const double logRange = std::log(255.0 / floorLevel);
  const std::size_t total = out.rgba.size() / 4;
  for (std::size_t i = 0; i < total; ++i) {
    const std::uint8_t* a = reference.rgba.data() + 4 * i;
    const std::uint8_t* b = actual.rgba.data() + 4 * i;
    std::uint8_t* o = out.rgba.data() + 4 * i;
    const int d = largestChannelDifference(a, b);
    if (d > threshold) {
      // Log scale: a difference of 4 must not look like nothing next to one of 255.
      const double s =
          logRange > 0 ? std::clamp(std::log(d / floorLevel) / logRange, 0.0, 1.0) : 1.0;
      o[0] = static_cast<std::uint8_t>(std::lround(170.0 + 85.0 * s));
      o[1] = o[2] = static_cast<std::uint8_t>(std::lround(70.0 * (1.0 - s)));
    } else {
      const double luma = 0.2126 * a[0] + 0.7152 * a[1] + 0.0722 * a[2];
      o[0] = o[1] = o[2] = static_cast<std::uint8_t>(std::lround(80.0 + luma * (96.0 / 255.0)));
    }
    o[3] = 255;
  }
  return out;
}

}  // namespace articula::image
