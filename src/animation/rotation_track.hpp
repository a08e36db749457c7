#pragma once
// A key-framed rotation (a rotating root), interpolated as a rotation rather than per component.
//
// Keys are unit quaternions at strictly increasing times (seconds). Consecutive keys are first
// brought onto one hemisphere (a key whose dot product with the previous one is negative is
// negated: the same rotation), so every segment takes the shortest arc: keys q and almost -q are
// neighbours a tiny rotation apart, not a full turn.
//
// Exp(r) below is the unit quaternion of the rotation by |r| radians about r/|r|, Log its inverse
// with |r| <= pi; angular velocities are in the body frame of the curve (rad/s).
// Per segment k (from key k to key k+1, h = t[k+1] - t[k], s = (t - t[k]) / h), by the kind of
// key k, else the track's default:
//   Step    q[k] until t[k+1].
//   Linear  slerp: q[k] Exp(s Log(q[k]^-1 q[k+1])), constant angular velocity.
//   every smooth kind (CatmullRom, Natural, Monotone, Bezier, Tcb: rotation keys carry no
//           handles or TCB parameters) is the same spline, a Catmull-Rom on the sphere: the
//           angular velocity at an inner key is w[k] = (Log(q[k]^-1 q[k+1]) - Log(q[k]^-1 q[k-1]))
//           / (t[k+1] - t[k-1]), at the first and last key the one-sided slerp velocity; the
//           segment is the cumulative cubic Hermite of Kim, Kim and Shin (SIGGRAPH 1995):
//             q(s) = q[k] Exp(b1(s) w1) Exp(b2(s) w2) Exp(b3(s) w3),
//             w1 = w[k] h / 3,  w3 = w[k+1] h / 3,  w2 = Log(Exp(-w1) q[k]^-1 q[k+1] Exp(-w3)),
//             b1 = 1 - (1-s)³,  b2 = 3s² - 2s³,  b3 = s³.
//           It passes through the keys with angular velocity w[k] at each, so it is C1 at the keys
//           for any spacing, and for keys about one fixed axis (neighbours less than pi apart) it
//           is the scalar Catmull-Rom curve (channel.hpp) of the angle, up to rounding.
// Extrapolation: Hold the end key; Linear keeps turning at the end's angular velocity (0 after a
// Step segment); Cycle and PingPong as for channels; CycleOffset multiplies cycle n by
// D^n from the left, D = q[last] q[first]^-1, so each cycle starts where the previous one ended.
//
// The samples are unit quaternions. At a key's time the result is that key, normalized (negated
// if the hemisphere alignment above flipped it). The quaternion path is continuous in R^4, except
// where a spline segment's middle turn w2 exceeds half a turn (tangents that large over one
// segment): there the sign may flip at the next key. Treat q and -q as the same rotation.
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <vector>

#include "animation/interpolation.hpp"

namespace articula::animation {

struct RotationKey {
  double t = 0.0;  // seconds
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  std::optional<Interpolation> interpolation{};  // for the segment that STARTS at this key
};

class RotationTrack {
 public:
  // Preconditions, checked (std::invalid_argument): at least one key; times finite and strictly
  // increasing; quaternions finite with a norm within 1e-3 of 1 (they are then normalized).
  RotationTrack(std::vector<RotationKey> keys,
                Interpolation interpolation = Interpolation::CatmullRom,
                Extrapolation extrapolation = Extrapolation::Hold);

  // The rotation at time t (seconds, finite).
  Eigen::Quaterniond sample(double t) const;
  // The same result, bit for bit, faster for sequential times; see Channel::sample.
  Eigen::Quaterniond sample(double t, std::size_t& segmentHint) const;

  double firstTime() const { return times_.front(); }
  double lastTime() const { return times_.back(); }

 private:
  enum class Kind { Step, Slerp, Spline };
  // Exp(b r) for a scalar b, with r stored as axis and angle so sampling needs no square root.
  struct Turn {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();
    double angle = 0.0;
  };
  struct Segment {
    Kind kind = Kind::Step;
    double h = 0.0;
    Turn w1, w2, w3;  // Slerp uses w1 for the whole segment's turn
  };

  static Turn turnOf(const Eigen::Vector3d& r);
  static Eigen::Quaterniond power(const Turn& turn, double b);  // Exp(b * angle * axis)
  Eigen::Quaterniond sampleInside(double t, std::size_t& segmentHint) const;

  std::vector<double> times_;
  std::vector<Eigen::Quaterniond> q_;  // normalized, hemisphere-aligned keys
  std::vector<Segment> segments_;
  Extrapolation extrapolation_ = Extrapolation::Hold;
  Eigen::Vector3d firstVelocity_ = Eigen::Vector3d::Zero();  // body frame, rad/s, for Linear
  Eigen::Vector3d lastVelocity_ = Eigen::Vector3d::Zero();
  Turn cycleOffset_;  // D = q[last] q[first]^-1 as Exp(angle * axis)
};

}  // namespace articula::animation
