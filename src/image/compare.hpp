#pragma once
// Comparing two images with thresholds, for `articula compare` and the golden-image tests.
//
// Two images are *alike* when they have the same size and at most a fraction `maxFraction` of
// their pixels differ by more than `threshold` levels (out of 255) in some channel. Two knobs
// rather than one because the renderer's legitimate variation (another Mesa version, a different
// rasterisation of an edge pixel) is small in level and rare in area, while a real regression (a
// joint in the wrong place, a missing light) is large in level or wide in area.
#include <cstddef>
#include <limits>
#include <string>

#include "image/image.hpp"

namespace articula::image {

struct CompareOptions {
  // A pixel differs when its largest channel difference over R, G, B and A exceeds this many
  // levels out of 255. 3 absorbs rounding and dithering differences between GL drivers (they are
  // 1-2 levels) while any visible change is more than 3.
  int threshold = 3;
  // The images are alike when at most this fraction of all pixels differs (<= passes). 0.1% is
  // 76 pixels of a 320x240 golden: a few antialiased edge pixels may move, a shifted limb cannot.
  double maxFraction = 0.001;
};

struct Size {
  int width = 0;
  int height = 0;
  bool operator==(const Size&) const = default;
};

struct CompareResult {
  bool sameSize = true;
  Size referenceSize;
  Size actualSize;
  // The fields below are computed only for images of the same size; for different sizes they stay
  // zero (psnr too), and alike is false.
  std::size_t differing = 0;  // pixels whose largest channel difference exceeds the threshold
  std::size_t total = 0;      // width * height
  double fraction = 0;        // differing / total (0 for empty images)
  int maxDifference = 0;      // largest channel difference anywhere, 0..255
  // Peak signal-to-noise ratio in dB, 10 log10(255^2 / MSE), where MSE is the mean squared level
  // difference over all four channels (R, G, B and A) of every pixel, so that an alpha-only change
  // is not reported as identical. Infinity when the images are identical (or empty). For opaque
  // images this is 1.25 dB above the RGB-only PSNR of other tools (MSE over 4 channels, not 3).
  double psnr = std::numeric_limits<double>::infinity();
  bool alike = true;  // sameSize && fraction <= maxFraction
};

// Compares actual against reference, pixel by pixel. Never throws; images of different sizes give
// sameSize == false and alike == false.
CompareResult compare(const Image& reference, const Image& actual, const CompareOptions& = {});

// The one line `articula compare` prints, starting with "alike: " or "differ: ", e.g.
//   "differ: 1234 of 76800 pixels (1.607%) exceed 3/255; max difference 87/255; PSNR 31.2 dB
//    (limit 0.100%)"
//   "alike: identical (76800 pixels)"
//   "differ: sizes 320x240 and 640x480" (reference first)
std::string summary(const CompareResult&, const CompareOptions&);

// A picture of where two images of the same size differ: every pixel is the reference's luma
// dimmed to a low-contrast grey (levels 80..176), except the pixels compare() counts as differing
// (largest channel difference > threshold), which are red: a dull red (170, 70, 70) just above the
// threshold, brightening and saturating to pure red (255, 0, 0) at a difference of 255, on a
// logarithmic scale so that small differences remain visible. Opaque.
// Throws std::invalid_argument if the sizes differ (check CompareResult::sameSize first).
Image diffImage(const Image& reference, const Image& actual, int threshold);

}  // namespace articula::image
