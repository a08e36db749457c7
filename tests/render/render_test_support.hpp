#pragma once
// Helpers for the render tests: small scenes, pixel statistics, and images written into the build
// tree (as PAM, which needs no library) so that a failing render can be looked at.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "geometry/frame_setup.hpp"
#include "geometry/framing.hpp"
#include "image/image.hpp"
#include "render/gl_context.hpp"
#include "support/paths.hpp"

namespace articula::render::test {

// The back end named by ARTICULA_GL ("auto" or unset: auto), so that CI runs the tests that draw
// once per back end. A name that is no back end throws std::invalid_argument.
inline GlRequest requestedGl() {
  const char* value = std::getenv("ARTICULA_GL");
  if (value == nullptr || *value == '\0' || std::string(value) == "auto") return {};
  const std::optional<GlBackend> backend = parseGlBackend(value);
  if (!backend) throw std::invalid_argument(std::string("ARTICULA_GL=") + value + " names no GL back end");
  return {.backend = backend, .device = std::nullopt};
}

// The automatic camera's three-quarter view framing the eight corners of `stage` in a width x
// height image.
inline geometry::Camera framedCamera(const geometry::Bounds& stage, int width, int height) {
  return geometry::frameView(geometry::corners(stage), geometry::Camera{}, geometry::kAutomaticAzimuthDegrees,
                             geometry::kAutomaticElevationDegrees, static_cast<double>(width) / height);
}

// Writes the image to <build>/test_output/render/NAME.pam and returns the path.
inline std::string writeImage(const image::Image& image, const std::string& name) {
  const std::filesystem::path dir =
      articula::test::binaryPath("test_output/render");
  std::filesystem::create_directories(dir);
  const std::filesystem::path path = dir / (name + ".pam");
  if (std::FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\nTUPLTYPE RGB_ALPHA\nENDHDR\n",
                 image.width, image.height);
    std::fwrite(image.rgba.data(), 1, image.rgba.size(), f);
    std::fclose(f);
  }
  return path.string();
}

inline std::array<int, 4> pixel(const image::Image& image, int x, int y) {
  const std::uint8_t* p = image.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

// Mean luminance-ish value (R + G + B) / 3 over the (2r+1)^2 block around (x, y).
inline double meanValue(const image::Image& image, int x, int y, int r = 2) {
  double sum = 0;
  int n = 0;
  for (int j = y - r; j <= y + r; ++j)
    for (int i = x - r; i <= x + r; ++i) {
      if (i < 0 || j < 0 || i >= image.width || j >= image.height) continue;
      const std::uint8_t* p = image.pixel(i, j);
      sum += (p[0] + p[1] + p[2]) / 3.0;
      ++n;
    }
  return n > 0 ? sum / n : 0;
}

inline int maxChannelDifference(const image::Image& a, const image::Image& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a.pixel(x, y)[c] - b.pixel(x, y)[c]));
  return d;
}

// Centroid of the pixels where the two images differ by more than `threshold` in some channel.
struct Blob {
  int count = 0;
  double x = 0, y = 0;
};
inline Blob differenceBlob(const image::Image& a, const image::Image& b, int threshold = 12) {
  Blob blob;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (maxChannelDifference(a, b, x, y) > threshold) {
        ++blob.count;
        blob.x += x;
        blob.y += y;
      }
  if (blob.count > 0) {
    blob.x /= blob.count;
    blob.y /= blob.count;
  }
  return blob;
}

}  // namespace articula::render::test
