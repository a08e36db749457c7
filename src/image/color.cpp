#include "image/color.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace articula::image {

float srgbToLinear(float encoded) {
  encoded = std::clamp(encoded, 0.0f, 1.0f);
  return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

double srgbToLinear(double encoded) {
  encoded = std::clamp(encoded, 0.0, 1.0);
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

float linearToSrgb(float linear) {
  linear = std::clamp(linear, 0.0f, 1.0f);
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

float toneMap(float linear) {
  if (linear <= kToneKnee) return linear;
  const float over = linear - kToneKnee;
  return kToneKnee + over / (1.0f + over / (1.0f - kToneKnee));
}

Eigen::Vector3f linearFromSrgb8(int red, int green, int blue) {
  return {srgbToLinear(static_cast<float>(red) / 255.0f),
          srgbToLinear(static_cast<float>(green) / 255.0f),
          srgbToLinear(static_cast<float>(blue) / 255.0f)};
}

Eigen::Vector3f paletteColor(int index) {
  // Muted, mutually distinguishable hues that stay readable under light and shadow.
  static const std::array<Eigen::Vector3f, 8> palette = {
      linearFromSrgb8(76, 120, 168),  linearFromSrgb8(238, 133, 44), linearFromSrgb8(84, 162, 75),
      linearFromSrgb8(214, 84, 82),   linearFromSrgb8(94, 176, 172), linearFromSrgb8(226, 190, 60),
      linearFromSrgb8(168, 115, 160), linearFromSrgb8(157, 117, 93)};
  const int n = static_cast<int>(palette.size());
  return palette[static_cast<std::size_t>(((index % n) + n) % n)];
}

}  // namespace articula::image
