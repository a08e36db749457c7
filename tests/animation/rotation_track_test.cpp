// RotationTrack: key hits, unit norm, shortest arc, slerp, the spherical Catmull-Rom (which for
// one fixed axis is the scalar Catmull-Rom of the angle), C1 at keys, and extrapolation.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <random>
#include <vector>

#include "animation/channel.hpp"
#include "animation/rotation_track.hpp"

namespace articula::animation {
namespace {

using Eigen::AngleAxisd;
using Eigen::Quaterniond;
using Eigen::Vector3d;

// The angle of the rotation taking a to b, insensitive to the sign of either quaternion.
double angleBetween(const Quaterniond& a, const Quaterniond& b) {
  const Quaterniond d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

Quaterniond about(double angle, const Vector3d& axis) {
  return Quaterniond(AngleAxisd(angle, axis.normalized()));
}

std::vector<RotationKey> randomKeys(std::mt19937_64& rng, int count) {
  std::uniform_real_distribution<double> gap(0.1, 0.6), coordinate(-1.0, 1.0);
  std::vector<RotationKey> keys;
  double t = 0.0;
  for (int k = 0; k < count; ++k) {
    keys.push_back(
        {.t = t,
         .q = Quaterniond(coordinate(rng), coordinate(rng), coordinate(rng), coordinate(rng))
                  .normalized()});
    t += gap(rng);
  }
  return keys;
}

TEST(RotationTrack, KeyHitsForEveryKind) {
  std::mt19937_64 rng(11);
  const std::vector<RotationKey> keys = randomKeys(rng, 8);
  for (Interpolation kind : allInterpolations) {
    const RotationTrack track(keys, kind, Extrapolation::Hold);
    for (const RotationKey& key : keys) {
      const Quaterniond q = track.sample(key.t);
      const double sign = q.dot(key.q) < 0.0 ? -1.0 : 1.0;  // the hemisphere alignment may negate
      EXPECT_LE((sign * q.coeffs() - key.q.coeffs()).cwiseAbs().maxCoeff(), 1e-15)
          << name(kind) << " t = " << key.t;
    }
  }
}

TEST(RotationTrack, SamplesAreUnitQuaternions) {
  std::mt19937_64 rng(12);
  const std::vector<RotationKey> keys = randomKeys(rng, 8);
  for (Interpolation kind : allInterpolations) {
    for (Extrapolation mode : allExtrapolations) {
      const RotationTrack track(keys, kind, mode);
      for (int i = 0; i < 300; ++i) {
        const double t = -3.0 + i * 0.037;
        EXPECT_NEAR(track.sample(t).norm(), 1.0, 1e-14)
            << name(kind) << " " << name(mode) << " t = " << t;
      }
    }
  }
}

TEST(RotationTrack, ShortestArcAcrossTheDoubleCover) {
  // The second key is written as -q: the same rotation as 10 degrees about z. Interpolation
  // must go 10 degrees, not 350.
  const Quaterniond q1 = about(10.0 * std::numbers::pi / 180.0, Vector3d::UnitZ());
  const Quaterniond minusQ1(-q1.w(), -q1.x(), -q1.y(), -q1.z());
  for (Interpolation kind : {Interpolation::Linear, Interpolation::CatmullRom}) {
    const RotationTrack track({{.t = 0.0}, {.t = 1.0, .q = minusQ1}, {.t = 2.0}}, kind,
                              Extrapolation::Hold);
    double worst = 0.0;
    for (int i = 0; i <= 200; ++i)
      worst = std::max(worst, angleBetween(Quaterniond::Identity(), track.sample(i / 100.0)));
    EXPECT_LT(worst, 10.0 * std::numbers::pi / 180.0 + 1e-9) << name(kind);
    // Slerp: half way. Catmull-Rom: tangents 10 deg/s and 0, Hermite at s = 1/2: 5 + 10/8 degrees.
    const double degrees = kind == Interpolation::Linear ? 5.0 : 6.25;
    EXPECT_LT(angleBetween(track.sample(0.5),
                           about(degrees * std::numbers::pi / 180.0, Vector3d::UnitZ())),
              1e-12);
  }
}

TEST(RotationTrack, QuaternionPathHasNoSignJumps) {
  // Keys given with alternating signs: the samples still form a continuous path in R^4 (the
  // keys are aligned to one hemisphere), so anything blending the output further is safe.
  std::vector<RotationKey> keys;
  for (int k = 0; k < 6; ++k) {
    const Quaterniond q = about(0.4 * k, Vector3d(0, 1, 1));
    keys.push_back(
        {.t = 0.5 * k, .q = k % 2 == 0 ? q : Quaterniond(-q.w(), -q.x(), -q.y(), -q.z())});
  }
  for (Interpolation kind :
       {Interpolation::Step, Interpolation::Linear, Interpolation::CatmullRom}) {
    const RotationTrack track(keys, kind, Extrapolation::Hold);
    Quaterniond previous = track.sample(0.0);
    for (int i = 1; i <= 300; ++i) {
      const Quaterniond q = track.sample(i / 100.0);
      EXPECT_GT(previous.dot(q), 0.9) << name(kind) << " t = " << i / 100.0;
      previous = q;
    }
  }
}

TEST(RotationTrack, NearlyOppositeQuaternionNeighboursStayClose) {
  // Keys q and almost -q are a tiny rotation apart: the curve between them stays near both.
  const Quaterniond q = about(1.0, Vector3d(1, 2, 3));
  const Quaterniond r = q * about(1e-3, Vector3d(0, 1, 0));
  const Quaterniond minusR(-r.w(), -r.x(), -r.y(), -r.z());
  const RotationTrack track({{.t = 0, .q = q}, {.t = 1, .q = minusR}, {.t = 2, .q = q}},
                            Interpolation::CatmullRom, Extrapolation::Hold);
  for (int i = 0; i <= 100; ++i) EXPECT_LT(angleBetween(q, track.sample(i / 50.0)), 2e-3);
}

TEST(RotationTrack, LinearIsSlerp) {
  const Quaterniond a = about(0.3, Vector3d(1, 0, 1)), b = about(2.0, Vector3d(0, 1, -1));
  const RotationTrack track({{.t = 1.0, .q = a}, {.t = 3.0, .q = b}}, Interpolation::Linear,
                            Extrapolation::Hold);
  for (double s : {0.1, 0.25, 0.5, 0.9}) {
    EXPECT_LT(angleBetween(track.sample(1.0 + 2.0 * s), a.slerp(s, b)), 1e-12) << s;
  }
}

TEST(RotationTrack, StepHolds) {
  const Quaterniond a = about(0.3, Vector3d(1, 0, 1)), b = about(2.0, Vector3d(0, 1, -1));
  const RotationTrack track({{.t = 0.0, .q = a}, {.t = 1.0, .q = b}}, Interpolation::Step,
                            Extrapolation::Hold);
  EXPECT_LT(angleBetween(track.sample(0.999), a), 1e-15);
  EXPECT_LT(angleBetween(track.sample(1.0), b), 1e-15);
}

// Keys about one fixed axis at uneven times, and the scalar channel of their angles.
struct FixedAxis {
  Vector3d axis = Vector3d(1, -2, 0.5).normalized();
  std::vector<double> t = {0.0, 0.4, 0.5, 1.7, 2.0, 3.1};
  std::vector<double> angle = {0.0, 0.8, 1.1, 2.5, 2.2, 3.9};  // neighbours less than pi apart

  std::vector<RotationKey> keys() const {
    std::vector<RotationKey> k;
    for (std::size_t i = 0; i < t.size(); ++i) k.push_back({.t = t[i], .q = about(angle[i], axis)});
    return k;
  }
  Channel channel(Extrapolation mode) const {
    ChannelSpec spec{.interpolation = Interpolation::CatmullRom, .extrapolation = mode};
    for (std::size_t i = 0; i < t.size(); ++i) spec.keys.push_back({.t = t[i], .v = angle[i]});
    return Channel(spec);
  }
};

TEST(RotationTrack, FixedAxisSplineIsTheScalarCatmullRomOfTheAngle) {
  const FixedAxis data;
  for (Extrapolation mode : allExtrapolations) {
    const RotationTrack track(data.keys(), Interpolation::CatmullRom, mode);
    const Channel channel = data.channel(mode);
    for (int i = 0; i <= 500; ++i) {
      const double t = -2.0 + i * 0.0143;
      EXPECT_LT(angleBetween(track.sample(t), about(channel.sample(t), data.axis)), 1e-9)
          << name(mode) << " t = " << t;
    }
  }
}

TEST(RotationTrack, SplineIsC1AtKeys) {
  std::mt19937_64 rng(5);
  std::vector<RotationKey> keys = randomKeys(rng, 6);
  // Keep neighbours within a quarter turn so the test is about smoothness, not wrap-around.
  for (std::size_t k = 1; k < keys.size(); ++k)
    keys[k].q = keys[k - 1].q * about(0.7, keys[k].q.vec());
  const RotationTrack track(keys, Interpolation::CatmullRom, Extrapolation::Hold);
  const double d = 1e-5;
  for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
    const double t = keys[k].t;
    const Quaterniond q = track.sample(t);
    // Body angular velocity from one-sided differences.
    auto velocity = [&](const Quaterniond& from, const Quaterniond& to) {
      Quaterniond r = from.conjugate() * to;
      if (r.w() < 0) r.coeffs() = -r.coeffs();
      return Vector3d(2.0 * r.vec() / d);
    };
    const Vector3d left = velocity(track.sample(t - d), q),
                   right = velocity(q, track.sample(t + d));
    EXPECT_LT((left - right).norm(), 1e-3 * (1.0 + right.norm())) << "key " << k;
  }
}

TEST(RotationTrack, CycleRepeatsTheRotation) {
  std::mt19937_64 rng(8);
  const std::vector<RotationKey> keys = randomKeys(rng, 5);
  const double period = keys.back().t - keys.front().t;
  const RotationTrack track(keys, Interpolation::CatmullRom, Extrapolation::Cycle);
  for (double t : {0.05, 0.3, 0.77}) {
    EXPECT_LT(angleBetween(track.sample(t + 3.0 * period), track.sample(t)), 1e-9);
    EXPECT_LT(angleBetween(track.sample(t - 2.0 * period), track.sample(t)), 1e-9);
  }
}

TEST(RotationTrack, CycleOffsetCarriesTheNetRotationOn) {
  // General keys: cycle n is the base cycle pre-multiplied by D^n, D = q_last q_first^-1, and the
  // curve is continuous across the boundary.
  std::mt19937_64 rng(9);
  const std::vector<RotationKey> keys = randomKeys(rng, 5);
  const double first = keys.front().t, last = keys.back().t, period = last - first;
  const RotationTrack track(keys, Interpolation::Linear, Extrapolation::CycleOffset);
  const Quaterniond d = track.sample(last) * track.sample(first).conjugate();
  EXPECT_LT(angleBetween(track.sample(last + 1e-9), track.sample(last)), 1e-6);
  for (double t : {0.05, 0.3}) {
    EXPECT_LT(angleBetween(track.sample(first + t + 2.0 * period), d * d * track.sample(first + t)),
              1e-9);
    EXPECT_LT(
        angleBetween(track.sample(first + t - period), d.conjugate() * track.sample(first + t)),
        1e-9);
  }
}

TEST(RotationTrack, PingPongMirrors) {
  std::mt19937_64 rng(10);
  const std::vector<RotationKey> keys = randomKeys(rng, 4);
  const double last = keys.back().t;
  const RotationTrack track(keys, Interpolation::CatmullRom, Extrapolation::PingPong);
  for (double d : {0.01, 0.2, 0.5})
    EXPECT_LT(angleBetween(track.sample(last + d), track.sample(last - d)), 1e-12);
}

}  // namespace
}  // namespace articula::animation
