// One DH row or paired joint at a time: the converted canonical joint reproduces the convention's
// matrix, written out entry by entry (support/robots.hpp), for both joint types and with an offset.
#include <gtest/gtest.h>

#include "kinematics/dh.hpp"
#include "support/eigen_compare.hpp"
#include "support/robots.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/

constexpr double kTolerance = 1e-12;
const DhRow kRow{0.35, deg(-70), 0.12, deg(25)};

TEST(ModifiedDh, RevoluteRowIsTheLectureMatrix) {
  const Joint joint = modifiedDh(kRow, JointType::Revolute, 0.1);
  for (const double q : {0.0, 0.4, -2.0}) {
    EXPECT_TRUE(matricesNear(linkPlacement(joint, q).matrix(),
                             modifiedDhMatrix(kRow.a, kRow.alpha, kRow.d, kRow.theta + q + 0.1),
                             kTolerance))
        << "q = " << q;
  }
}

TEST(ModifiedDh, PrismaticRowAddsQToD) {
  const Joint joint = modifiedDh(kRow, JointType::Prismatic, 0.1);
  EXPECT_TRUE(matricesNear(linkPlacement(joint, 0.3).matrix(),
                           modifiedDhMatrix(kRow.a, kRow.alpha, kRow.d + 0.3 + 0.1, kRow.theta),
                           kTolerance));
}

TEST(StandardDh, RevoluteRowIsRzTzTxRx) {
  const Joint joint = standardDh(kRow, JointType::Revolute, -0.2);
  EXPECT_TRUE(matricesNear(linkPlacement(joint, 1.1).matrix(),
                           standardDhMatrix(kRow.a, kRow.alpha, kRow.d, kRow.theta + 1.1 - 0.2),
                           kTolerance));
}

TEST(StandardDh, PrismaticRowAddsQToD) {
  const Joint joint = standardDh(kRow, JointType::Prismatic, -0.2);
  EXPECT_TRUE(matricesNear(linkPlacement(joint, 0.7).matrix(),
                           standardDhMatrix(kRow.a, kRow.alpha, kRow.d + 0.7 - 0.2, kRow.theta),
                           kTolerance));
}

TEST(StandardDh, ZeroTwistAndLengthGiveExactIdentities) {
  // Exact identities let forwardKinematics skip products; the conversion must not smear them.
  const Joint joint = standardDh({0.0, 0.0, 0.0, 0.0}, JointType::Revolute);
  EXPECT_TRUE(joint.X_PJ.matrix() == Eigen::Matrix4d::Identity());
  EXPECT_TRUE(joint.X_JL.matrix() == Eigen::Matrix4d::Identity());
}

TEST(PairedJoint, IsOuterTimesMotionTimesInverseInner) {
  Eigen::Isometry3d X_PO(Eigen::Translation3d(0.1, 0.2, 0.3));
  X_PO.rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 0, 1).normalized()));
  Eigen::Isometry3d X_CI(Eigen::Translation3d(-0.1, 0.0, 0.4));
  X_CI.rotate(Eigen::AngleAxisd(-1.2, Eigen::Vector3d(0, 1, 1).normalized()));
  const Eigen::Vector3d u = Eigen::Vector3d(2, -1, 2) / 3.0;
  const Joint rev = pairedJoint(X_PO, X_CI, u, JointType::Revolute, 0.2);
  EXPECT_TRUE(posesNear(linkPlacement(rev, 0.9), X_PO * Eigen::AngleAxisd(1.1, u) * X_CI.inverse(),
                        kTolerance));
  const Joint pri = pairedJoint(X_PO, X_CI, u, JointType::Prismatic, 0.2);
  EXPECT_TRUE(posesNear(linkPlacement(pri, 0.9),
                        X_PO * Eigen::Translation3d(1.1 * u) * X_CI.inverse(), kTolerance));
  const Joint fixed = pairedJoint(X_PO, X_CI, u, JointType::Fixed);
  EXPECT_TRUE(posesNear(linkPlacement(fixed, 0.9), X_PO * X_CI.inverse(), kTolerance));
}

}  // namespace
}  // namespace articula::kinematics::test
