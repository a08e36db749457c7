// Closed forms worked out by hand: planar 2R and 3R arms, prismatic joints, a small tree.
#include <gtest/gtest.h>

#include <cmath>

#include "kinematics/dh.hpp"
#include "kinematics/figure.hpp"
#include "support/eigen_compare.hpp"
#include "support/robots.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/

constexpr double kTolerance = 1e-12;

Eigen::Isometry3d translation(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

// A planar arm in the xy plane: link i turns about z at the tip of link i-1 (lengths[i-1] along
// its x), and its body frame sits at its own tip (standard DH with a = length, alpha = 0).
Figure planarArm(const std::vector<double>& lengths) {
  std::vector<LinkSpec> specs{{"base", -1, {}, std::nullopt}};
  for (size_t i = 0; i < lengths.size(); ++i) {
    specs.push_back({"link" + std::to_string(i + 1), static_cast<int>(i),
                     standardDh({lengths[i], 0.0, 0.0, 0.0}, JointType::Revolute), std::nullopt});
  }
  return Figure(std::move(specs));
}

std::vector<Eigen::Isometry3d> solve(
    const Figure& figure, const std::vector<double>& q,
    const Eigen::Isometry3d& X_WR = Eigen::Isometry3d::Identity()) {
  std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()));
  forwardKinematics(figure, X_WR, q, X_WL);
  return X_WL;
}

Eigen::Isometry3d planarPose(double x, double y, double heading) {
  Eigen::Isometry3d X = translation(x, y, 0.0);
  X.rotate(Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()));
  return X;
}

TEST(PlanarArm, TwoLinkEndPositionIsClosedForm) {
  const double l1 = 0.7, l2 = 0.4;
  const Figure figure = planarArm({l1, l2});
  for (const auto& [q1, q2] :
       {std::pair{0.0, 0.0}, std::pair{deg(90), 0.0}, std::pair{deg(30), deg(45)},
        std::pair{deg(-120), deg(170)}, std::pair{deg(180), deg(-90)}}) {
    const auto X_WL = solve(figure, {q1, q2});
    // Elbow at l1 (c1, s1); tip adds l2 (c12, s12); the tip's heading is q1 + q2.
    EXPECT_TRUE(
        posesNear(X_WL[1], planarPose(l1 * std::cos(q1), l1 * std::sin(q1), q1), kTolerance));
    EXPECT_TRUE(posesNear(X_WL[2],
                          planarPose(l1 * std::cos(q1) + l2 * std::cos(q1 + q2),
                                     l1 * std::sin(q1) + l2 * std::sin(q1 + q2), q1 + q2),
                          kTolerance))
        << "q = (" << q1 << ", " << q2 << ")";
  }
}

TEST(PlanarArm, TwoLinkNumbersWorkedOnPaper) {
  // l1 = 1, l2 = 1, q = (90, -90) deg: up to (0, 1), then right to (1, 1), heading 0.
  const auto X_WL = solve(planarArm({1.0, 1.0}), {deg(90), deg(-90)});
  EXPECT_TRUE(posesNear(X_WL[2], planarPose(1.0, 1.0, 0.0), kTolerance));
}

TEST(PlanarArm, ThreeLinkEndPoseIsClosedForm) {
  const double l1 = 0.5, l2 = 0.3, l3 = 0.2;
  const Figure figure = planarArm({l1, l2, l3});
  const double q1 = deg(20), q2 = deg(-75), q3 = deg(130);
  const auto X_WL = solve(figure, {q1, q2, q3});
  const double x = l1 * std::cos(q1) + l2 * std::cos(q1 + q2) + l3 * std::cos(q1 + q2 + q3);
  const double y = l1 * std::sin(q1) + l2 * std::sin(q1 + q2) + l3 * std::sin(q1 + q2 + q3);
  EXPECT_TRUE(posesNear(X_WL[3], planarPose(x, y, q1 + q2 + q3), kTolerance));
  // Folded back on itself: (0, 180, 180) deg puts the tip at l1 - l2 + l3 on x, heading 0 (mod 2
  // pi).
  const auto folded = solve(figure, {0.0, deg(180), deg(180)});
  EXPECT_TRUE(posesNear(folded[3], planarPose(l1 - l2 + l3, 0.0, 0.0), kTolerance));
}

TEST(PlanarArm, RootPlacementMovesEverything) {
  const Figure figure = planarArm({1.0, 1.0});
  Eigen::Isometry3d X_WR = translation(0.1, -0.2, 0.3);
  X_WR.rotate(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const auto atOrigin = solve(figure, {0.3, 0.5});
  const auto moved = solve(figure, {0.3, 0.5}, X_WR);
  for (size_t i = 0; i < moved.size(); ++i) {
    EXPECT_TRUE(posesNear(moved[i], X_WR * atOrigin[i], kTolerance)) << "link " << i;
  }
}

TEST(PlanarArm, JointAxisMinusZTurnsTheOtherWay) {
  Joint joint;
  joint.type = JointType::Revolute;
  joint.axis = -Eigen::Vector3d::UnitZ();
  joint.X_JL = translation(1.0, 0.0, 0.0);
  const Figure figure({{"base", -1, {}, std::nullopt}, {"arm", 0, joint, std::nullopt}});
  const auto X_WL = solve(figure, {deg(30)});
  EXPECT_TRUE(
      posesNear(X_WL[1], planarPose(std::cos(deg(-30)), std::sin(deg(-30)), deg(-30)), kTolerance));
}

TEST(Prismatic, SlideAlongRotatedArm) {
  // Turn by q1 about z, then slide along the turned x by q2 plus offset 0.25: the slider sits at
  // (q2 + 0.25) (cos q1, sin q1, 0) with heading q1.
  Joint turn;
  turn.type = JointType::Revolute;
  Joint slide;
  slide.type = JointType::Prismatic;
  slide.axis = Eigen::Vector3d::UnitX();
  slide.offset = 0.25;
  const Figure figure({{"base", -1, {}, std::nullopt},
                       {"turret", 0, turn, std::nullopt},
                       {"slider", 1, slide, JointLimits{0.0, 1.0}}});
  const double q1 = deg(40), q2 = 0.6;
  const auto X_WL = solve(figure, {q1, q2});
  EXPECT_TRUE(
      posesNear(X_WL[2], planarPose(0.85 * std::cos(q1), 0.85 * std::sin(q1), q1), kTolerance));
}

TEST(Prismatic, ModifiedDhSlideAlongZWithConstantTheta) {
  // Row (a = 0.2, alpha = 0, d = 0.1, theta = 90 deg), prismatic: Tx(0.2) Tz(0.1 + q) Rz(90).
  const Figure figure(
      {{"base", -1, {}, std::nullopt},
       {"slider", 0, modifiedDh({0.2, 0.0, 0.1, deg(90)}, JointType::Prismatic), std::nullopt}});
  const auto X_WL = solve(figure, {0.3});
  Eigen::Isometry3d expected = translation(0.2, 0.0, 0.4);
  expected.rotate(Eigen::AngleAxisd(deg(90), Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(posesNear(X_WL[1], expected, kTolerance));
}

TEST(Prismatic, AlongMinusZAndAlongADiagonal) {
  Joint down;
  down.type = JointType::Prismatic;
  down.axis = -Eigen::Vector3d::UnitZ();
  down.X_PJ = translation(0.0, 0.0, 2.0);
  Joint diagonal;
  diagonal.type = JointType::Prismatic;
  diagonal.axis = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  const Figure figure({{"base", -1, {}, std::nullopt},
                       {"down", 0, down, std::nullopt},
                       {"diagonal", 1, diagonal, std::nullopt}});
  const double s = std::sqrt(2.0);
  const auto X_WL = solve(figure, {0.5, s});
  EXPECT_TRUE(posesNear(X_WL[1], translation(0.0, 0.0, 1.5), kTolerance));
  EXPECT_TRUE(posesNear(X_WL[2], translation(1.0, 1.0, 1.5), kTolerance));
}

TEST(Tree, BranchesShareTheirParentsPose) {
  // A T: a trunk up z by 1, then two arms turning about z, reaching 0.5 along +x and -x of the
  // trunk.
  Joint trunk;
  trunk.type = JointType::Fixed;
  trunk.X_PJ = translation(0.0, 0.0, 1.0);
  Joint left;
  left.type = JointType::Revolute;
  left.X_JL = translation(0.5, 0.0, 0.0);
  Joint right = left;
  right.X_JL = translation(-0.5, 0.0, 0.0);
  const Figure figure({{"base", -1, {}, std::nullopt},
                       {"trunk", 0, trunk, std::nullopt},
                       {"left", 1, left, std::nullopt},
                       {"right", 1, right, std::nullopt}});
  ASSERT_EQ(figure.dof(), 2);
  const auto X_WL = solve(figure, {deg(90), deg(90)});
  EXPECT_TRUE(posesNear(X_WL[1], translation(0.0, 0.0, 1.0), kTolerance));
  Eigen::Isometry3d expectedLeft = translation(0.0, 0.5, 1.0);
  expectedLeft.rotate(Eigen::AngleAxisd(deg(90), Eigen::Vector3d::UnitZ()));
  Eigen::Isometry3d expectedRight = translation(0.0, -0.5, 1.0);
  expectedRight.rotate(Eigen::AngleAxisd(deg(90), Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(posesNear(X_WL[2], expectedLeft, kTolerance));
  EXPECT_TRUE(posesNear(X_WL[3], expectedRight, kTolerance));
}

TEST(Tree, RootMountIsAppliedAfterTheBasePlacement) {
  Joint mount;
  mount.X_PJ = translation(0.0, 0.0, 0.5);
  mount.X_JL = Eigen::Isometry3d(Eigen::AngleAxisd(deg(90), Eigen::Vector3d::UnitX()));
  const Figure figure({{"base", -1, mount, std::nullopt}});
  const Eigen::Isometry3d X_WR = translation(1.0, 0.0, 0.0);
  const auto X_WL = solve(figure, {}, X_WR);
  EXPECT_TRUE(posesNear(X_WL[0], X_WR * mount.X_PJ * mount.X_JL, kTolerance));
}

}  // namespace
}  // namespace articula::kinematics::test
