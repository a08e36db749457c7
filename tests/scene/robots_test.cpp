// The example robots in scenes/: their DH tables as typed into the scene files reproduce the
// published poses, and agree with a plain product of DH matrices written out here from each
// convention's formula (not through the kinematics module).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "kinematics/figure.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace articula::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Scene load(const char* name) {
  return loadScene(test::sourcePath("scenes") / name, {{test::sourcePath("assets")}});
}

Eigen::Matrix4d endEffector(const Scene& s, const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> X(static_cast<std::size_t>(s.figure.linkCount()), Eigen::Isometry3d::Identity());
  kinematics::forwardKinematics(s.figure, Eigen::Isometry3d::Identity(), q, X);
  return (X[static_cast<std::size_t>(s.endEffectorLink)] * s.X_LT).matrix();
}

// Craig: Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i) Rz(theta_i), the lecture's explicit matrix.
Eigen::Matrix4d craig(double alpha, double a, double d, double theta) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  m << ct, -st, 0, a,
       st * ca, ct * ca, -sa, -sa * d,
       st * sa, ct * sa, ca, ca * d,
       0, 0, 0, 1;
  return m;
}

// Standard: Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
Eigen::Matrix4d distal(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct,
       st, ct * ca, -ct * sa, a * st,
       0, sa, ca, d,
       0, 0, 0, 1;
  return m;
}

void expectNear(const Eigen::Matrix4d& actual, const Eigen::Matrix4d& expected, double tolerance) {
  const double worst = (actual - expected).cwiseAbs().maxCoeff();
  EXPECT_LE(worst, tolerance) << "actual:\n" << actual << "\nexpected:\n" << expected;
}

TEST(Robots, Puma560MatchesCraigsZeroPose) {
  const Scene s = load("puma560.yaml");
  ASSERT_EQ(s.figure.dof(), 6);
  const double a2 = 0.4318, a3 = 0.02032, d3 = 0.14909, d4 = 0.43307;
  Eigen::Matrix4d expected;
  expected << 1, 0, 0, a2 + a3, 0, -1, 0, d3, 0, 0, -1, -d4, 0, 0, 0, 1;
  // By hand: Rx(-90) carries (a2, 0, d3) to (a2, d3, 0) and the forearm (a3, d4, 0) of frame 3 to
  // (a3, 0, -d4); the rotations Rx(-90) Rx(-90) Rx(90) Rx(-90) make Rx(180).
  expectNear(endEffector(s, std::vector<double>(6, 0.0)), expected, 1e-12);
}

TEST(Robots, Puma560AgreesWithExplicitDhMatricesAwayFromZero) {
  const Scene s = load("puma560.yaml");
  const double a2 = 0.4318, a3 = 0.02032, d3 = 0.14909, d4 = 0.43307;
  const std::vector<double> q{30 * kDeg, -40 * kDeg, 25 * kDeg, 70 * kDeg, -35 * kDeg, 120 * kDeg};
  const double table[6][3] = {{0, 0, 0}, {-90, 0, 0}, {0, a2, d3}, {-90, a3, d4}, {90, 0, 0}, {-90, 0, 0}};
  Eigen::Matrix4d product = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) product = product * craig(table[i][0] * kDeg, table[i][1], table[i][2], q[static_cast<std::size_t>(i)]);
  expectNear(endEffector(s, q), product, 1e-12);
}

TEST(Robots, Ur5MatchesItsMakersZeroPose) {
  const Scene s = load("ur5.yaml");
  ASSERT_EQ(s.figure.dof(), 6);
  Eigen::Matrix4d expected;
  expected << 1, 0, 0, -0.81725, 0, 0, -1, -0.19145, 0, 1, 0, -0.005491, 0, 0, 0, 1;
  expectNear(endEffector(s, std::vector<double>(6, 0.0)), expected, 1e-12);
}

TEST(Robots, Ur5AgreesWithExplicitDhMatricesAwayFromZero) {
  const Scene s = load("ur5.yaml");
  const double table[6][3] = {{0.089159, 0, 90}, {0, -0.425, 0}, {0, -0.39225, 0},
                              {0.10915, 0, 90}, {0.09465, 0, -90}, {0.0823, 0, 0}};
  const std::vector<double> q{10 * kDeg, -80 * kDeg, 95 * kDeg, -100 * kDeg, -90 * kDeg, 45 * kDeg};
  Eigen::Matrix4d product = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 6; ++i) product = product * distal(q[static_cast<std::size_t>(i)], table[i][0], table[i][1], table[i][2] * kDeg);
  expectNear(endEffector(s, q), product, 1e-12);
}

TEST(Robots, StanfordArmsPrismaticJointAddsToD) {
  const Scene s = load("stanford_arm.yaml");
  ASSERT_EQ(s.figure.dof(), 6);
  const std::vector<double> q{20 * kDeg, 70 * kDeg, 0.8, -30 * kDeg, 45 * kDeg, 10 * kDeg};
  // (theta, d, a, alpha); joint 3 is prismatic with constant theta -90 and d = q3.
  Eigen::Matrix4d product = distal(q[0], 0.412, 0, -90 * kDeg) * distal(q[1], 0.154, 0, 90 * kDeg) *
                            distal(-90 * kDeg, q[2], 0.0203, 0) * distal(q[3], 0, 0, -90 * kDeg) *
                            distal(q[4], 0, 0, 90 * kDeg) * distal(q[5], 0.263, 0, 0);
  expectNear(endEffector(s, q), product, 1e-12);
}

}  // namespace
}  // namespace articula::scene
