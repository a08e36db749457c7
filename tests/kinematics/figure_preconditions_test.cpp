// Figure's constructor rejects what the scene loader should have caught, with
// std::invalid_argument; forwardKinematics rejects buffers of the wrong size; the accessors report
// what was built.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "kinematics/dh.hpp"
#include "kinematics/figure.hpp"

namespace articula::kinematics::test {
namespace {

Joint revolute(const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ()) {
  Joint joint;
  joint.type = JointType::Revolute;
  joint.axis = axis;
  return joint;
}

// Expects std::invalid_argument whose message contains `fragment`.
void expectRejected(std::vector<LinkSpec> specs, const std::string& fragment) {
  try {
    Figure figure(std::move(specs));
    ADD_FAILURE() << "no exception; expected one mentioning '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << "message: " << e.what();
  }
}

TEST(FigurePreconditions, EmptyFigure) {
  expectRejected({}, "no links");
}

TEST(FigurePreconditions, RootWithAParent) {
  expectRejected({{"base", 0, {}, std::nullopt}}, "link 0 ('base'): the root");
}

TEST(FigurePreconditions, RootWithAMovingJoint) {
  expectRejected({{"base", -1, revolute(), std::nullopt}}, "root's joint must be fixed");
}

TEST(FigurePreconditions, ParentIndexOutOfOrder) {
  // Parent must come first: a forward reference, a self reference, a negative and a huge index.
  for (const int parent : {2, 1, -1, -7, 1000}) {
    SCOPED_TRACE(parent);
    expectRejected({{"base", -1, {}, std::nullopt},
                    {"a", parent, revolute(), std::nullopt},
                    {"b", 0, revolute(), std::nullopt}},
                   "link 1 ('a'): parent index " + std::to_string(parent));
  }
}

TEST(FigurePreconditions, DuplicateNames) {
  expectRejected({{"base", -1, {}, std::nullopt},
                  {"arm", 0, revolute(), std::nullopt},
                  {"arm", 1, revolute(), std::nullopt}},
                 "link 2 ('arm'): duplicate link name");
}

TEST(FigurePreconditions, NonUnitAxes) {
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(0, 0, 2), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.7, 0.7, 0),
        Eigen::Vector3d(0, 0, 1 + 2e-3), Eigen::Vector3d(NAN, 0, 1)}) {
    SCOPED_TRACE(::testing::Message() << axis.transpose());
    Joint prismatic = revolute(axis);
    prismatic.type = JointType::Prismatic;
    expectRejected({{"base", -1, {}, std::nullopt}, {"arm", 0, prismatic, std::nullopt}},
                   "link 1 ('arm')");
    expectRejected({{"base", -1, {}, std::nullopt}, {"arm", 0, revolute(axis), std::nullopt}},
                   "link 1 ('arm')");
  }
}

TEST(FigurePreconditions, AxisWithinToleranceIsAcceptedAndRenormalised) {
  const Figure figure(
      {{"base", -1, {}, std::nullopt},
       {"arm", 0, revolute(Eigen::Vector3d(0, 0, 1 + 0.5 * kAxisUnitTolerance)), std::nullopt}});
  EXPECT_DOUBLE_EQ(figure.joint(1).axis.norm(), 1.0);
}

TEST(FigurePreconditions, FourDigitPublishedAxisIsAccepted) {
  // A URDF's typical axis, 1 - 1.6e-5 long: accepted, and stored as the exact unit vector.
  const Figure figure({{"base", -1, {}, std::nullopt},
                       {"arm", 0, revolute(Eigen::Vector3d(0, -0.7071, 0.7071)), std::nullopt}});
  EXPECT_DOUBLE_EQ(figure.joint(1).axis.norm(), 1.0);
  EXPECT_DOUBLE_EQ(figure.joint(1).axis.z(), std::sqrt(0.5));
}

TEST(FigurePreconditions, FixedJointAxisIsNotChecked) {
  Joint fixed;
  fixed.axis = Eigen::Vector3d::Zero();
  EXPECT_NO_THROW(Figure({{"base", -1, {}, std::nullopt}, {"tool", 0, fixed, std::nullopt}}));
}

TEST(FigurePreconditions, NonFinitePlacementAndBackwardsLimits) {
  Joint bad = revolute();
  bad.X_PJ.translation().x() = INFINITY;
  expectRejected({{"base", -1, {}, std::nullopt}, {"arm", 0, bad, std::nullopt}}, "not finite");
  Joint badOffset = revolute();
  badOffset.offset = NAN;
  expectRejected({{"base", -1, {}, std::nullopt}, {"arm", 0, badOffset, std::nullopt}},
                 "not finite");
  expectRejected({{"base", -1, {}, std::nullopt}, {"arm", 0, revolute(), JointLimits{1.0, -1.0}}},
                 "lower > upper");
}

TEST(FigurePreconditions, DhRowsNeedAMovingJoint) {
  EXPECT_THROW(modifiedDh({}, JointType::Fixed), std::invalid_argument);
  EXPECT_THROW(standardDh({}, JointType::Fixed), std::invalid_argument);
}

TEST(FigureAccessors, NumberJointsInDeclarationOrderOverMovingLinks) {
  Joint fixed;
  Joint prismatic = revolute(Eigen::Vector3d::UnitX());
  prismatic.type = JointType::Prismatic;
  const Figure figure({{"base", -1, {}, std::nullopt},
                       {"shoulder", 0, revolute(), JointLimits{-1.0, 1.0}},
                       {"bracket", 1, fixed, std::nullopt},
                       {"slider", 2, prismatic, std::nullopt},
                       {"branch", 1, revolute(), std::nullopt}});
  EXPECT_EQ(figure.linkCount(), 5);
  EXPECT_EQ(figure.dof(), 3);
  EXPECT_EQ(figure.jointIndex(0), -1);
  EXPECT_EQ(figure.jointIndex(1), 0);
  EXPECT_EQ(figure.jointIndex(2), -1);
  EXPECT_EQ(figure.jointIndex(3), 1);
  EXPECT_EQ(figure.jointIndex(4), 2);
  EXPECT_EQ(figure.linkOfJoint(0), 1);
  EXPECT_EQ(figure.linkOfJoint(1), 3);
  EXPECT_EQ(figure.linkOfJoint(2), 4);
  EXPECT_EQ(figure.parent(4), 1);
  EXPECT_EQ(figure.name(3), "slider");
  EXPECT_EQ(figure.findLink("slider"), 3);
  EXPECT_EQ(figure.findLink("forarm"), -1);
  ASSERT_TRUE(figure.limits(1).has_value());
  EXPECT_EQ(figure.limits(1)->upper, 1.0);
  EXPECT_FALSE(figure.limits(2).has_value());
  EXPECT_EQ(figure.joint(3).type, JointType::Prismatic);
}

TEST(ForwardKinematics, WrongBufferSizesThrow) {
  const Figure figure({{"base", -1, {}, std::nullopt}, {"arm", 0, revolute(), std::nullopt}});
  std::vector<Eigen::Isometry3d> X_WL(2, Eigen::Isometry3d::Identity());
  std::vector<Eigen::Isometry3d> tooFew(1, Eigen::Isometry3d::Identity());
  const std::vector<double> q{0.5};
  const std::vector<double> qTooMany{0.5, 0.1};
  EXPECT_NO_THROW(forwardKinematics(figure, Eigen::Isometry3d::Identity(), q, X_WL));
  EXPECT_THROW(forwardKinematics(figure, Eigen::Isometry3d::Identity(), qTooMany, X_WL),
               std::invalid_argument);
  EXPECT_THROW(forwardKinematics(figure, Eigen::Isometry3d::Identity(), {}, X_WL),
               std::invalid_argument);
  EXPECT_THROW(forwardKinematics(figure, Eigen::Isometry3d::Identity(), q, tooFew),
               std::invalid_argument);
}

}  // namespace
}  // namespace articula::kinematics::test
