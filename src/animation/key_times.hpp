#pragma once
// Finding a time among sorted key times, and where a time outside the keys lands under the
// periodic extrapolation modes. Channel and RotationTrack share these, so scalar and rotation
// tracks pick segments and loop identically.
#include <cstddef>
#include <span>

#include "animation/interpolation.hpp"

namespace articula::animation {

// The segment k with times[k] <= t < times[k+1], for strictly increasing times (size >= 2) and
// times.front() <= t < times.back(). `hint` is tried first, then the segment after it, then a
// binary search; whatever the hint (any value is accepted), the result is the same. The hint is
// set to the result.
inline std::size_t findSegment(std::span<const double> times, double t, std::size_t& hint) {
  const std::size_t segments = times.size() - 1;
  std::size_t k = hint;
  if (k < segments && times[k] <= t) {
    if (t < times[k + 1]) return k;                                 // the same segment as last time
    if (k + 1 < segments && t < times[k + 2]) return hint = k + 1;  // the next frame crossed a key
  }
  // Branch-free search for the last segment start <= t.
  const double* base = times.data();
  std::size_t len = segments;
  while (len > 1) {
    const std::size_t half = len / 2;
    base = base[half] <= t ? base + half : base;
    len -= half;
  }
  return hint = static_cast<std::size_t>(base - times.data());
}

struct WrappedTime {
  double t = 0.0;      // the equivalent time inside [first, last] (seconds)
  double cycle = 0.0;  // Cycle and CycleOffset: whole periods removed (negative before `first`)
};

// Maps t into [first, last] for Extrapolation::Cycle and CycleOffset (t - cycle * period, period =
// last - first) and PingPong (forward over even periods, backward over odd ones, so the result is
// continuous in t). Hold and Linear return t itself with cycle 0. Precondition: first < last, both
// finite. A t just below a period boundary may land exactly on `last`; callers treat that as the
// last key, which is also the left limit of the curve there.
WrappedTime wrapTime(double t, double first, double last, Extrapolation mode);

}  // namespace articula::animation
