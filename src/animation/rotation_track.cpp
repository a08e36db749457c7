#include "animation/rotation_track.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "animation/key_times.hpp"

namespace articula::animation {
namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("animation::RotationTrack: " + what);
}

// Log of a unit quaternion as a rotation vector, the shorter way round (|r| <= pi).
Eigen::Vector3d logShortest(Eigen::Quaterniond q) {
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double n = q.vec().norm();
  if (n == 0.0) return Eigen::Vector3d::Zero();
  return (2.0 * std::atan2(n, q.w()) / n) * q.vec();
}

Eigen::Quaterniond expRotation(const Eigen::Vector3d& r) {
  const double angle = r.norm();
  if (angle == 0.0) return Eigen::Quaterniond::Identity();
  const Eigen::Vector3d v = (std::sin(0.5 * angle) / angle) * r;
  return Eigen::Quaterniond(std::cos(0.5 * angle), v.x(), v.y(), v.z());
}

}  // namespace

RotationTrack::Turn RotationTrack::turnOf(const Eigen::Vector3d& r) {
  Turn turn;
  turn.angle = r.norm();
  if (turn.angle > 0.0) turn.axis = r / turn.angle;
  return turn;
}

Eigen::Quaterniond RotationTrack::power(const Turn& turn, double b) {
  const double half = 0.5 * b * turn.angle;
  const Eigen::Vector3d v = std::sin(half) * turn.axis;
  return Eigen::Quaterniond(std::cos(half), v.x(), v.y(), v.z());
}

RotationTrack::RotationTrack(std::vector<RotationKey> keys, Interpolation interpolation,
                             Extrapolation extrapolation)
    : extrapolation_(extrapolation) {
  if (keys.empty()) fail("a rotation track needs at least one key");
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const std::string where = "key " + std::to_string(k);
    const RotationKey& key = keys[k];
    if (!std::isfinite(key.t)) fail(where + ": time is not finite");
    if (k > 0 && !(key.t > keys[k - 1].t)) fail(where + ": time is not after the previous key's");
    if (!key.q.coeffs().allFinite()) fail(where + ": quaternion is not finite");
    if (std::abs(key.q.norm() - 1.0) > 1e-3) fail(where + ": quaternion is not of unit norm");
    Eigen::Quaterniond q = key.q.normalized();
    if (k > 0 && q_.back().dot(q) < 0.0) q.coeffs() = -q.coeffs();  // shortest arc
    times_.push_back(key.t);
    q_.push_back(q);
  }
  const std::size_t n = q_.size();
  if (n == 1) return;

  // Body-frame rotation vector from key a to key b.
  auto relative = [&](std::size_t a, std::size_t b) {
    return logShortest(q_[a].conjugate() * q_[b]);
  };
  auto velocity = [&](std::size_t k) -> Eigen::Vector3d {
    if (k == 0) return relative(0, 1) / (times_[1] - times_[0]);
    if (k == n - 1) return relative(n - 2, n - 1) / (times_[n - 1] - times_[n - 2]);
    return (relative(k, k + 1) - relative(k, k - 1)) / (times_[k + 1] - times_[k - 1]);
  };

  segments_.resize(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k) {
    Segment& seg = segments_[k];
    seg.h = times_[k + 1] - times_[k];
    switch (keys[k].interpolation.value_or(interpolation)) {
      case Interpolation::Step:
        seg.kind = Kind::Step;
        break;
      case Interpolation::Linear:
        seg.kind = Kind::Slerp;
        seg.w1 = turnOf(relative(k, k + 1));
        break;
      case Interpolation::CatmullRom:
      case Interpolation::Natural:
      case Interpolation::Monotone:
      case Interpolation::Bezier:
      case Interpolation::Tcb: {
        seg.kind = Kind::Spline;
        const Eigen::Vector3d w1 = velocity(k) * (seg.h / 3.0);
        const Eigen::Vector3d w3 = velocity(k + 1) * (seg.h / 3.0);
        const Eigen::Quaterniond middle =
            expRotation(-w1) * (q_[k].conjugate() * q_[k + 1]) * expRotation(-w3);
        seg.w1 = turnOf(w1);
        seg.w2 = turnOf(logShortest(middle));
        seg.w3 = turnOf(w3);
        break;
      }
    }
  }
  // Slerp and the spline both leave an end key at the one-sided slerp velocity.
  if (segments_.front().kind != Kind::Step) firstVelocity_ = velocity(0);
  if (segments_.back().kind != Kind::Step) lastVelocity_ = velocity(n - 1);

  // D with its sign kept (angle up to 2 pi), so that D^n q[first] continues D^(n-1) q[last]
  // as a quaternion, not only as a rotation.
  const Eigen::Quaterniond d = q_.back() * q_.front().conjugate();
  const double vn = d.vec().norm();
  cycleOffset_.angle = 2.0 * std::atan2(vn, d.w());
  if (vn > 0.0) cycleOffset_.axis = d.vec() / vn;
}

Eigen::Quaterniond RotationTrack::sampleInside(double t, std::size_t& segmentHint) const {
  const std::size_t k = findSegment(times_, t, segmentHint);
  const double u = t - times_[k];
  const Segment& seg = segments_[k];
  if (u == 0.0 || seg.kind == Kind::Step) return q_[k];
  const double s = u / seg.h;
  Eigen::Quaterniond q;
  if (seg.kind == Kind::Slerp) {
    q = q_[k] * power(seg.w1, s);
  } else {
    const double r = 1.0 - s;
    q = q_[k] * power(seg.w1, 1.0 - r * r * r) * power(seg.w2, s * s * (3.0 - 2.0 * s)) *
        power(seg.w3, s * s * s);
  }
  return q.normalized();
}

Eigen::Quaterniond RotationTrack::sample(double t) const {
  std::size_t hint = std::numeric_limits<std::size_t>::max();
  return sample(t, hint);
}

Eigen::Quaterniond RotationTrack::sample(double t, std::size_t& segmentHint) const {
  const double first = times_.front(), last = times_.back();
  if (t >= first && t < last) [[likely]]
    return sampleInside(t, segmentHint);
  if (segments_.empty() || t == last) return t < first ? q_.front() : q_.back();
  switch (extrapolation_) {
    case Extrapolation::Hold:
      break;
    case Extrapolation::Linear:
      return t < first ? (q_.front() * expRotation((t - first) * firstVelocity_)).normalized()
                       : (q_.back() * expRotation((t - last) * lastVelocity_)).normalized();
    case Extrapolation::Cycle:
    case Extrapolation::CycleOffset:
    case Extrapolation::PingPong: {
      const WrappedTime w = wrapTime(t, first, last, extrapolation_);
      const Eigen::Quaterniond q = w.t >= last ? q_.back() : sampleInside(w.t, segmentHint);
      if (extrapolation_ != Extrapolation::CycleOffset || w.cycle == 0.0) return q;
      return (power(cycleOffset_, w.cycle) * q).normalized();
    }
  }
  return t < first ? q_.front() : q_.back();
}

}  // namespace articula::animation
