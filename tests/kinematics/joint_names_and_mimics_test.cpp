// Joint names (a joint's own, or its link's) and mimic joints: what Figure builds, what it
// rejects, and what applyMimics writes.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "kinematics/figure.hpp"

namespace articula::kinematics::test {
namespace {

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

void expectRejected(std::vector<LinkSpec> specs, const std::string& fragment) {
  try {
    Figure figure(std::move(specs));
    ADD_FAILURE() << "no exception; expected one mentioning '" << fragment << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << "message: " << e.what();
  }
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
