#include "image/color.hpp"

#include <algorithm>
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
  return linear <= 0.8f ? linear : 0.8f + 0.2f * (1.0f - std::exp(-(linear - 0.8f) / 0.2f));
}

}  // namespace articula::image
