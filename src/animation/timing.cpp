#include "animation/timing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace articula::animation {

int frameCount(const Timing& timing) {
  if (!std::isfinite(timing.fps) || !(timing.fps > 0.0)) {
    throw std::invalid_argument("animation::frameCount: fps must be finite and positive");
  }
  if (!std::isfinite(timing.duration) || !(timing.duration >= 0.0)) {
    throw std::invalid_argument("animation::frameCount: duration must be finite and not negative");
  }
  if (!std::isfinite(timing.start)) {
    throw std::invalid_argument("animation::frameCount: start must be finite");
  }
  const double x = timing.duration * timing.fps;
  // x itself is rounded (4.1 s * 30 fps = 122.99999999999999), hence the tolerance.
  const double eps = 1e-9 * std::max(1.0, x);
  const double count = timing.loop ? std::max(1.0, std::ceil(x - eps)) : std::floor(x + eps) + 1.0;
  if (!(count <= static_cast<double>(std::numeric_limits<int>::max()))) {
    throw std::invalid_argument("animation::frameCount: too many frames");
  }
  return static_cast<int>(count);
}

double frameTime(const Timing& timing, int frame) {
  return timing.start + static_cast<double>(frame) / timing.fps;
}

}  // namespace articula::animation
