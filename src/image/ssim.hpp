#pragma once
// The structural similarity index (SSIM) of Wang, Bovik, Sheikh and Simoncelli, "Image quality
// assessment: from error visibility to structural similarity", IEEE TIP 13(4), 2004, as their
// reference ssim_index.m computes it: an 11x11 Gaussian window of standard deviation 1.5
// (normalised to sum 1), K1 = 0.01, K2 = 0.03, L = 255, every window position wholly inside the
// image ("valid", no padding, no downsampling), the index the mean over those positions.
//
// What is compared is the luma of each pixel's colour composited over black (its 8-bit sRGB-coded
// values premultiplied by alpha), Y = 0.2126 R + 0.7152 G + 0.0722 B on the 0-255 scale, the
// coded values as they are (not decoded to linear light, as Wang et al. compare the coded values
// of 8-bit images); and, when either image is not opaque everywhere, alpha as a second plane. The
// score is the lower of the two (the luma's alone for opaque images): a change only in alpha, or
// a colour change where alpha is 0, is judged as it shows.
#include "image/image.hpp"

namespace articula::image {

inline constexpr int kSsimWindow = 11;  // the window's side, pixels

// The mean SSIM of two images of the same size, at least kSsimWindow x kSsimWindow: 1 for
// identical images (exactly), lower the more their structure differs (it can be negative).
// Throws std::invalid_argument for other sizes.
double ssim(const Image& reference, const Image& actual);

}  // namespace articula::image
