// The published robots (support/robots.hpp): their known poses, and forward kinematics against an
// independent product of explicit DH matrices at fixed and seeded random configurations.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/figure.hpp"
#include "support/eigen_compare.hpp"
#include "support/robots.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/

constexpr double kTolerance = 1e-12;

std::vector<Eigen::Isometry3d> solve(const Figure& figure, const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()));
  forwardKinematics(figure, Eigen::Isometry3d::Identity(), q, X_WL);
  return X_WL;
}

Eigen::Matrix4d pose(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X.topLeftCorner<3, 3>() = R;
  X.topRightCorner<3, 1>() = p;
  return X;
}

TEST(Puma560, ZeroPoseMatchesThePublishedOne) {
  // Hand derivation from the table at q = 0: every Rz is the identity, and
  //   0T3 = Rx(-90) * [I | (a2, 0, d3)]         = [Rx(-90) | (a2, d3, 0)]
  //   3T6 = Rx(-90) Tx(a3) Tz(d4) Rx(90) Rx(-90) = [Rx(-90) | (a3, d4, 0)]
  //   0T6 = [Rx(-180) | (a2 + a3, d3, -d4)],
  // which is the published known pose (the forearm points down, along -z).
  const Figure figure = figureFromTable(puma560(), Convention::Modified);
  const auto X_WL = solve(figure, std::vector<double>(6, 0.0));
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  const Eigen::Matrix4d expected = pose(R, {kPumaA2 + kPumaA3, kPumaD3, -kPumaD4});
  EXPECT_TRUE(matricesNear(X_WL[6].matrix(), expected, kTolerance));
}

TEST(Ur5, ZeroPoseMatchesThePublishedOne) {
  const Figure figure = figureFromTable(ur5(), Convention::Standard);
  const auto X_WL = solve(figure, std::vector<double>(6, 0.0));
  Eigen::Matrix3d R;
  R << 1, 0, 0, 0, 0, -1, 0, 1, 0;
  const Eigen::Matrix4d expected = pose(R, {-0.81725, -0.19145, -0.005491});
  EXPECT_TRUE(matricesNear(X_WL[6].matrix(), expected, kTolerance));
  // The same flange from the table's symbols, (a2 + a3, -(d4 + d6), d1 - d5).
  EXPECT_TRUE(matricesNear(X_WL[6].translation(),
                           Eigen::Vector3d(kUr5A2 + kUr5A3, -(kUr5D4 + kUr5D6), kUr5D1 - kUr5D5),
                           kTolerance));
}

TEST(StanfordArm, HandDerivedPoseWithTheSlideOut) {
  // q = (0, 0, d3, 0, 0, 0): 0T2 = [I | (0, d2, d1)], 2T3 = [Rz(-90) | (0, -a3, d3)], 3T6 = Tz(d6),
  // so 0T6 = [Rz(-90) | (0, d2 - a3, d1 + d3 + d6)].
  const Figure figure = figureFromTable(stanfordArm(), Convention::Standard);
  const double d3 = 0.5;
  const auto X_WL = solve(figure, {0.0, 0.0, d3, 0.0, 0.0, 0.0});
  Eigen::Matrix3d R;
  R << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  const Eigen::Matrix4d expected = pose(R, {0.0, 0.154 - 0.0203, 0.412 + d3 + 0.263});
  EXPECT_TRUE(matricesNear(X_WL[6].matrix(), expected, kTolerance));
  // Sliding joint 3 moves the flange along frame 2's z, which is the world z here.
  const auto X_WL_out = solve(figure, {0.0, 0.0, d3 + 0.25, 0.0, 0.0, 0.0});
  EXPECT_TRUE(matricesNear(Eigen::Vector3d(X_WL_out[6].translation() - X_WL[6].translation()),
                           Eigen::Vector3d(0.0, 0.0, 0.25), kTolerance));
}

// Every link pose against the running product of explicit matrices.
void expectMatchesReference(const std::vector<TableRow>& table, Convention convention,
                            const std::vector<double>& q) {
  const Figure figure = figureFromTable(table, convention);
  const auto X_WL = solve(figure, q);
  for (size_t n = 1; n <= table.size(); ++n) {
    const std::vector<TableRow> head(table.begin(), table.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_TRUE(matricesNear(X_WL[n].matrix(), referenceEndPose(head, convention, q), kTolerance))
        << "link " << n;
  }
}

TEST(Puma560, NonZeroConfigurationMatchesExplicitProduct) {
  expectMatchesReference(puma560(), Convention::Modified,
                         {deg(10), deg(-30), deg(45), deg(60), deg(-20), deg(100)});
}

TEST(Ur5, NonZeroConfigurationMatchesExplicitProduct) {
  expectMatchesReference(ur5(), Convention::Standard,
                         {deg(30), deg(-60), deg(90), deg(-45), deg(120), deg(-170)});
}

TEST(StanfordArm, NonZeroConfigurationMatchesExplicitProduct) {
  expectMatchesReference(stanfordArm(), Convention::Standard,
                         {deg(25), deg(-40), 0.8, deg(70), deg(-35), deg(150)});
}

TEST(Puma560, SeededRandomConfigurationsInRangeMatchExplicitProduct) {
  std::mt19937_64 random(560);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> q;
    for (const auto& range : kPumaRangesDeg) {
      q.push_back(deg(std::uniform_real_distribution<double>(range[0], range[1])(random)));
    }
    SCOPED_TRACE(trial);
    expectMatchesReference(puma560(), Convention::Modified, q);
  }
}

TEST(Ur5, SeededRandomConfigurationsInRangeMatchExplicitProduct) {
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> angle(deg(-360), deg(360));
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> q;
    for (int j = 0; j < 6; ++j) q.push_back(angle(random));
    SCOPED_TRACE(trial);
    expectMatchesReference(ur5(), Convention::Standard, q);
  }
}

TEST(StanfordArm, SeededRandomConfigurationsInRangeMatchExplicitProduct) {
  std::mt19937_64 random(1972);
  std::uniform_real_distribution<double> angle(deg(-170), deg(170));
  std::uniform_real_distribution<double> slide(0.3048, 1.27);
  for (int trial = 0; trial < 50; ++trial) {
    const std::vector<double> q{angle(random),
                                angle(random),
                                slide(random),
                                angle(random),
                                deg(std::uniform_real_distribution<double>(-90, 90)(random)),
                                angle(random)};
    SCOPED_TRACE(trial);
    expectMatchesReference(stanfordArm(), Convention::Standard, q);
  }
}

}  // namespace
}  // namespace articula::kinematics::test
