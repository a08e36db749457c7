// Figure's constructor rejects what the scene loader should have caught (joint names and mimics
// among it), with std::invalid_argument; forwardKinematics rejects buffers of the wrong size; the
// accessors report what was built.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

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

// Joint names (a joint's own, or its link's) and mimic joints: what Figure builds, what it
// rejects, and what applyMimics writes.

LinkSpec link(std::string name, int parent, JointType type, std::string jointName = {},
              std::optional<Mimic> mimic = std::nullopt) {
  LinkSpec spec;
  spec.name = std::move(name);
  spec.parent = parent;
  spec.joint.type = type;
  spec.jointName = std::move(jointName);
  spec.mimic = mimic;
  return spec;
}

// A gripper: a palm on a revolute wrist, two fingers, the second mimicking the first (declared
// before it, as URDF files may), and a fixed camera mount.
std::vector<LinkSpec> gripper() {
  return {link("base", -1, JointType::Fixed),
          link("palm", 0, JointType::Revolute, "wrist_joint"),
          link("right_finger", 1, JointType::Prismatic, "right_finger_joint",
               Mimic{3, -0.5, 0.01}),
          link("left_finger", 1, JointType::Prismatic, "left_finger_joint"),
          link("camera", 1, JointType::Fixed, "camera_mount")};
}

TEST(JointNames, OwnNameOrTheLinks) {
  std::vector<LinkSpec> specs = gripper();
  specs[1].jointName.clear();  // palm's joint is named by its link
  const Figure figure(std::move(specs));
  ASSERT_EQ(figure.dof(), 3);
  EXPECT_EQ(figure.jointName(0), "palm");
  EXPECT_EQ(figure.jointName(1), "right_finger_joint");
  EXPECT_EQ(figure.jointName(2), "left_finger_joint");
  EXPECT_EQ(figure.findJoint("left_finger_joint"), 2);
  EXPECT_EQ(figure.findJoint("palm"), 0);
  EXPECT_EQ(figure.findJoint("left_finger"), -1);  // a link's name once its joint has its own
  EXPECT_EQ(figure.findJoint("camera_mount"), -1);  // fixed joints have no variable
}

TEST(JointNames, DuplicateJointNameIsRejected) {
  std::vector<LinkSpec> specs = gripper();
  specs[3].jointName = "wrist_joint";
  expectRejected(std::move(specs), "link 3 ('left_finger'): duplicate joint name 'wrist_joint'");
  // A joint named like another link whose joint goes by that link's name.
  std::vector<LinkSpec> clash = gripper();
  clash[1].jointName.clear();
  clash[3].jointName = "palm";
  expectRejected(std::move(clash), "duplicate joint name 'palm'");
}

TEST(Mimics, FollowTheirJointAfterApplyMimics) {
  const Figure figure(gripper());
  EXPECT_FALSE(figure.mimic(0));
  ASSERT_TRUE(figure.mimic(1));
  EXPECT_EQ(figure.mimic(1)->link, 2);  // the followed joint variable, not the link index
  EXPECT_EQ(figure.mimic(1)->multiplier, -0.5);
  ASSERT_EQ(figure.independentJoints().size(), 2u);
  EXPECT_EQ(figure.independentJoints()[0], 0);
  EXPECT_EQ(figure.independentJoints()[1], 2);

  std::vector<double> q{0.3, 123.0, 0.04};
  applyMimics(figure, q);
  EXPECT_EQ(q[0], 0.3);
  EXPECT_DOUBLE_EQ(q[1], -0.5 * 0.04 + 0.01);
  EXPECT_EQ(q[2], 0.04);
  std::vector<double> wrongSize(2);
  EXPECT_THROW(applyMimics(figure, wrongSize), std::invalid_argument);
}

TEST(Mimics, InvalidMimicsAreRejected) {
  // The gripper with right_finger independent, and one mimic set.
  auto with = [](int index, Mimic mimic, JointType type = JointType::Prismatic) {
    std::vector<LinkSpec> specs = gripper();
    specs[2].mimic.reset();
    specs[static_cast<size_t>(index)].mimic = mimic;
    specs[static_cast<size_t>(index)].joint.type = type;
    return specs;
  };
  expectRejected(with(4, Mimic{3}, JointType::Fixed), "a fixed joint cannot be a mimic");
  expectRejected(with(3, Mimic{3}), "link 3 ('left_finger'): mimic link index 3 is not another link");
  expectRejected(with(3, Mimic{9}), "mimic link index 9");
  expectRejected(with(3, Mimic{0}), "mimics 'base', whose joint variable is of another kind");
  expectRejected(with(3, Mimic{1}), "mimics 'palm', whose joint variable is of another kind");
  std::vector<LinkSpec> chain = gripper();  // right_finger mimics left_finger
  chain[4].joint.type = JointType::Prismatic;
  chain[4].mimic = Mimic{2};
  expectRejected(std::move(chain), "link 4 ('camera'): mimics 'right_finger', which is a mimic itself");
  expectRejected(with(2, Mimic{3, NAN}), "mimic multiplier or offset is not finite");
}

}  // namespace
}  // namespace articula::kinematics::test
