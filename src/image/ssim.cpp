#include "image/ssim.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace articula::image {
namespace {

constexpr int kRadius = kSsimWindow / 2;
constexpr double kC1 = (0.01 * 255) * (0.01 * 255);
constexpr double kC2 = (0.03 * 255) * (0.03 * 255);

std::array<double, kSsimWindow> gaussian() {
  std::array<double, kSsimWindow> w{};
  double sum = 0;
  for (int i = 0; i < kSsimWindow; ++i) {
    const double d = i - kRadius;
    w[static_cast<std::size_t>(i)] = std::exp(-d * d / (2 * 1.5 * 1.5));
    sum += w[static_cast<std::size_t>(i)];
  }
  for (double& v : w) v /= sum;  // the 2-D window w(i) w(j) then sums to 1 too
  return w;
}

using Plane = std::vector<double>;

// Mean SSIM of two planes of width x height values on the 0-255 scale. The 2-D Gaussian is
// separable: each input row is filtered along x once into a ring of the last 11 rows of the five
// moments (x, y, x^2, y^2, xy), and each output row sums that ring along y.
double meanSsim(const Plane& a, const Plane& b, int width, int height) {
  static const std::array<double, kSsimWindow> w = gaussian();
  const std::size_t outWidth = static_cast<std::size_t>(width - 2 * kRadius);
  const std::size_t rowSize = 5 * outWidth;
  std::vector<double> ring(kSsimWindow * rowSize);
  std::vector<double> products(3 * static_cast<std::size_t>(width));
  double total = 0;
  for (int y = 0; y < height; ++y) {
    const double* ra = a.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    const double* rb = b.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    double* aa = products.data();
    double* bb = aa + width;
    double* ab = bb + width;
    for (int x = 0; x < width; ++x) {
      aa[x] = ra[x] * ra[x];
      bb[x] = rb[x] * rb[x];
      ab[x] = ra[x] * rb[x];
    }
    double* row = ring.data() + static_cast<std::size_t>(y % kSsimWindow) * rowSize;
    const double* sources[5] = {ra, rb, aa, bb, ab};
    for (int m = 0; m < 5; ++m) {
      double* dst = row + static_cast<std::size_t>(m) * outWidth;
      const double* src = sources[m];
      for (std::size_t x = 0; x < outWidth; ++x) {
        double s = 0;
        for (int i = 0; i < kSsimWindow; ++i) s += w[static_cast<std::size_t>(i)] * src[x + static_cast<std::size_t>(i)];
        dst[x] = s;
      }
    }
    if (y < kSsimWindow - 1) continue;
    // Rows y-10..y are in the ring; row r of the window is at (y - 10 + r) % 11.
    const int first = y - (kSsimWindow - 1);
    for (std::size_t x = 0; x < outWidth; ++x) {
      double m[5] = {0, 0, 0, 0, 0};
      for (int r = 0; r < kSsimWindow; ++r) {
        const double* src = ring.data() + static_cast<std::size_t>((first + r) % kSsimWindow) * rowSize + x;
        const double wr = w[static_cast<std::size_t>(r)];
        for (int k = 0; k < 5; ++k) m[k] += wr * src[static_cast<std::size_t>(k) * outWidth];
      }
      const double muA = m[0], muB = m[1];
      const double varA = m[2] - muA * muA, varB = m[3] - muB * muB, cov = m[4] - muA * muB;
      total += ((2 * muA * muB + kC1) * (2 * cov + kC2)) / ((muA * muA + muB * muB + kC1) * (varA + varB + kC2));
    }
  }
  return total / static_cast<double>(outWidth * static_cast<std::size_t>(height - 2 * kRadius));
}

Plane luma(const Image& image) {
  const std::size_t n = image.rgba.size() / 4;
  Plane y(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* p = image.rgba.data() + 4 * i;
    const double alpha = p[3] / 255.0;
    y[i] = alpha * (0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]);
  }
  return y;
}

bool opaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4)
    if (image.rgba[i] != 255) return false;
  return true;
}

Plane alphaPlane(const Image& image) {
  const std::size_t n = image.rgba.size() / 4;
  Plane a(n);
  for (std::size_t i = 0; i < n; ++i) a[i] = image.rgba[4 * i + 3];
  return a;
}

}  // namespace

double ssim(const Image& reference, const Image& actual) {
  if (reference.width != actual.width || reference.height != actual.height)
    throw std::invalid_argument("ssim: the images' sizes differ");
  if (reference.width < kSsimWindow || reference.height < kSsimWindow)
    throw std::invalid_argument("ssim: images of " + std::to_string(reference.width) + "x" +
                                std::to_string(reference.height) + " are smaller than the 11x11 window");
  const int w = reference.width, h = reference.height;
  const double y = meanSsim(luma(reference), luma(actual), w, h);
  if (opaque(reference) && opaque(actual)) return y;
  return std::min(y, meanSsim(alphaPlane(reference), alphaPlane(actual), w, h));
}

}  // namespace articula::image
