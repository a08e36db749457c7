// The end effector's state vector: extraction reproduces the matrix everywhere, gimbal lock and
// near-gimbal-lock included, with angles in their documented ranges.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "kinematics/state_vector.hpp"
#include "support/eigen_compare.hpp"
#include "support/robots.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/

constexpr double kTolerance = 1e-12;
constexpr double kPi = std::numbers::pi;

Eigen::Matrix3d rotX(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rotY(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rotZ(double a) {
  return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

Eigen::Isometry3d withRotation(const Eigen::Matrix3d& R,
                               const Eigen::Vector3d& p = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

::testing::AssertionResult inRanges(const StateVector& s) {
  if (s.psi_x >= -kPi && s.psi_x <= kPi && s.theta_y >= -kPi / 2 && s.theta_y <= kPi / 2 &&
      s.phi_z >= -kPi && s.phi_z <= kPi) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure() << "angles out of range: psi_x " << s.psi_x << ", theta_y "
                                       << s.theta_y << ", phi_z " << s.phi_z;
}

// Extract, range-check, rebuild T(p) Rz Ry Rx and compare with the input.
void expectRoundTrip(const Eigen::Isometry3d& X) {
  const StateVector s = stateVector(X);
  EXPECT_TRUE(inRanges(s));
  EXPECT_TRUE(posesNear(fromStateVector(s), X, kTolerance));
}

TEST(StateVector, RpyRotationIsRzRyRx) {
  // The lecture's product matrix against Eigen's own axis rotations, which also pins Ry's signs
  // (the slide "Pitch transformation" shows the wrong matrix; ERRATA.md).
  const double psi = 0.3, theta = -1.1, phi = 2.5;
  EXPECT_TRUE(
      matricesNear(rpyRotation(psi, theta, phi), rotZ(phi) * rotY(theta) * rotX(psi), kTolerance));
  Eigen::Matrix3d Ry;
  Ry << std::cos(theta), 0, std::sin(theta), 0, 1, 0, -std::sin(theta), 0, std::cos(theta);
  EXPECT_TRUE(matricesNear(rpyRotation(0.0, theta, 0.0), Ry, kTolerance));
}

TEST(StateVector, RecoversGenericAnglesAndPosition) {
  const StateVector s = stateVector(withRotation(rpyRotation(0.3, -1.1, 2.5), {1.0, -2.0, 3.0}));
  EXPECT_NEAR(s.psi_x, 0.3, kTolerance);
  EXPECT_NEAR(s.theta_y, -1.1, kTolerance);
  EXPECT_NEAR(s.phi_z, 2.5, kTolerance);
  EXPECT_TRUE(matricesNear(s.p, Eigen::Vector3d(1.0, -2.0, 3.0), 0.0));
}

TEST(StateVector, HundredThousandSeededRandomRotationsRoundTrip) {
  std::mt19937_64 random(42);
  std::normal_distribution<double> gaussian;
  std::uniform_real_distribution<double> position(-2.0, 2.0);
  double worst = 0.0;
  for (int i = 0; i < 100000; ++i) {
    // A normalised 4D Gaussian is a uniformly distributed unit quaternion.
    const std::array<double, 7> r{gaussian(random), gaussian(random), gaussian(random),
                                  gaussian(random), position(random), position(random),
                                  position(random)};
    const Eigen::Quaterniond rotation = Eigen::Quaterniond(r[0], r[1], r[2], r[3]).normalized();
    const Eigen::Isometry3d X = withRotation(rotation.toRotationMatrix(), {r[4], r[5], r[6]});
    const StateVector s = stateVector(X);
    const double error = (fromStateVector(s).matrix() - X.matrix()).cwiseAbs().maxCoeff();
    worst = std::max(worst, error);
    if (!(error <= kTolerance) || !inRanges(s)) {
      // One full report is enough to debug; stop before printing a hundred thousand.
      EXPECT_TRUE(posesNear(fromStateVector(s), X, kTolerance)) << "rotation " << i;
      EXPECT_TRUE(inRanges(s)) << "rotation " << i;
      return;
    }
  }
  RecordProperty("worst_error", std::to_string(worst));
}

TEST(StateVector, GimbalLockSetsPsiToZeroAndKeepsTheMatrix) {
  for (const double theta : {kPi / 2, -kPi / 2}) {
    for (const double psi : {-3.0, -1.2, 0.0, 0.4, 1.5707963267948966, 2.9}) {
      for (const double phi : {-2.5, 0.0, 0.7, 3.1}) {
        const Eigen::Matrix3d R = rotZ(phi) * rotY(theta) * rotX(psi);
        const StateVector s = stateVector(withRotation(R));
        SCOPED_TRACE(::testing::Message() << "theta " << theta << " psi " << psi << " phi " << phi);
        EXPECT_EQ(s.psi_x, 0.0);
        EXPECT_NEAR(s.theta_y, theta, kTolerance);
        EXPECT_TRUE(inRanges(s));
        EXPECT_TRUE(matricesNear(rpyRotation(s.psi_x, s.theta_y, s.phi_z), R, kTolerance));
        // Only phi -+ psi is defined: at theta = +90 deg the matrix depends on phi - psi, at -90 on
        // phi + psi, and with psi = 0 phi carries it all.
        const double expectedPhi = theta > 0 ? phi - psi : phi + psi;
        EXPECT_NEAR(std::remainder(s.phi_z - expectedPhi, 2 * kPi), 0.0, 1e-12);
      }
    }
  }
}

TEST(StateVector, NearGimbalLockStillReconstructs) {
  // Between "clearly regular" and "exactly locked" the two branches meet; both must rebuild the
  // matrix, whichever is taken, for every distance from the lock.
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (const double side : {1.0, -1.0}) {
    for (const double delta :
         {1e-3, 1e-6, 1e-8, 1e-10, 1e-12, 1e-13, 1e-14, 3e-15, 1e-15, 1e-16, 0.0}) {
      for (int trial = 0; trial < 20; ++trial) {
        const std::array<double, 2> a{angle(random), angle(random)};
        const double theta = side * (kPi / 2 - delta);
        SCOPED_TRACE(::testing::Message() << "theta " << theta << " delta " << delta);
        expectRoundTrip(withRotation(rotZ(a[1]) * rotY(theta) * rotX(a[0]), {0.1, 0.2, 0.3}));
      }
    }
  }
}

TEST(StateVector, IdentityAndHalfTurns) {
  expectRoundTrip(Eigen::Isometry3d::Identity());
  const StateVector identity = stateVector(Eigen::Isometry3d::Identity());
  EXPECT_EQ(identity.psi_x, 0.0);
  EXPECT_EQ(identity.theta_y, 0.0);
  EXPECT_EQ(identity.phi_z, 0.0);
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d::UnitX().eval(), Eigen::Vector3d::UnitY().eval(),
        Eigen::Vector3d::UnitZ().eval(), Eigen::Vector3d(1, 1, 0).normalized().eval(),
        Eigen::Vector3d(1, -1, 1).normalized().eval()}) {
    SCOPED_TRACE(::testing::Message() << "axis " << axis.transpose());
    expectRoundTrip(withRotation(Eigen::AngleAxisd(kPi, axis).toRotationMatrix()));
    // Exact half-turns as integer matrices too, without the rounding of cos(pi).
    Eigen::Matrix3d exact = 2.0 * axis * axis.transpose() - Eigen::Matrix3d::Identity();
    expectRoundTrip(withRotation(exact));
  }
  // 180 deg about x is psi = +-pi (atan2's range includes both ends).
  EXPECT_NEAR(std::abs(stateVector(withRotation(rotX(kPi))).psi_x), kPi, 1e-15);
}

TEST(StateVector, SeededRandomAnglesAwayFromLockComeBack) {
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> full(-kPi + 1e-6, kPi - 1e-6);
  std::uniform_real_distribution<double> half(-kPi / 2 + 1e-3, kPi / 2 - 1e-3);
  for (int i = 0; i < 1000; ++i) {
    const std::array<double, 3> a{full(random), half(random), full(random)};
    const StateVector s = stateVector(withRotation(rpyRotation(a[0], a[1], a[2])));
    // Conditioning degrades like 1 / cos(theta): about 1e-13 here.
    EXPECT_NEAR(s.psi_x, a[0], 1e-10);
    EXPECT_NEAR(s.theta_y, a[1], 1e-10);
    EXPECT_NEAR(s.phi_z, a[2], 1e-10);
  }
}

}  // namespace
}  // namespace articula::kinematics::test
