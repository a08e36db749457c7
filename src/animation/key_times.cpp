#include "animation/key_times.hpp"

#include <algorithm>
#include <cmath>

namespace articula::animation {

WrappedTime wrapTime(double t, double first, double last, Extrapolation mode) {
  if (mode != Extrapolation::Cycle && mode != Extrapolation::CycleOffset &&
      mode != Extrapolation::PingPong) {
    return {t, 0.0};
  }
  const double period = last - first;
  const double span = mode == Extrapolation::PingPong ? 2.0 * period : period;
  const double x = t - first;
  // floor and one product instead of std::fmod, which costs as much as the rest of a sample;
  // the phase is off by about an ulp of x, the precision of t itself, and nothing accumulates.
  double cycle = std::floor(x / span);
  double r = x - cycle * span;
  if (r < 0.0) {
    r += span;
    cycle -= 1.0;
  } else if (r >= span) {
    r -= span;
    cycle += 1.0;
  }
  if (mode == Extrapolation::PingPong) {
    if (r > period) r = span - r;
    return {std::min(first + r, last), 0.0};
  }
  return {std::min(first + r, last), cycle};
}

}  // namespace articula::animation
