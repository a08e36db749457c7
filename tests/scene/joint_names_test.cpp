// Joints in a YAML scene: their own names key the animation, 'continuous' joints, and mimic joints
// that follow their source when the scene is sampled. (Their errors are in the bad corpus.)
#include <gtest/gtest.h>

#include <numbers>

#include "kinematics/figure.hpp"
#include "scene/scene.hpp"

namespace articula::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

constexpr const char* kGripper = R"(articula: 1
units: {length: m, angle: deg}
figure:
  links:
    - name: base
    - name: upper_arm
      joint: {name: shoulder_pan_joint, type: revolute, axis: [0, 0, 1], limits: [-90, 90]}
    - name: wrist
      joint: {type: continuous, axis: [1, 0, 0]}
    - name: left_finger
      joint: {name: finger_joint, type: prismatic, axis: [0, 1, 0], limits: [0, 0.04]}
    - name: right_finger
      parent: wrist
      joint: {name: right_finger_joint, type: prismatic, axis: [0, -1, 0],
              mimic: {joint: finger_joint, multiplier: 2, offset: 0.001}}
    - name: thumb
      parent: wrist
      joint: {type: revolute, axis: [0, 0, 1], mimic: {joint: shoulder_pan_joint, multiplier: -1, offset: 10}}
animation:
  interpolation: linear
  channels:
    - {joint: shoulder_pan_joint, keys: [[0, 0], [1, 60]]}
    - {joint: finger_joint, keys: [[0, 0], [1, 0.02]]}
  keyframes:
    - {t: 0, pose: {wrist: 0}}
    - {t: 1, pose: {wrist: 720}}
)";

TEST(JointNames, KeyTheAnimationByTheJointsOwnNameOrItsLinks) {
  const Scene s = parseScene(kGripper, "gripper.yaml");
  ASSERT_EQ(s.figure.dof(), 5);
  EXPECT_EQ(s.figure.jointName(0), "shoulder_pan_joint");
  EXPECT_EQ(s.figure.jointName(1), "wrist");
  ASSERT_EQ(s.channels.size(), 3u);
  EXPECT_EQ(s.channels[0].name, "shoulder_pan_joint");
  EXPECT_EQ(s.channels[0].target.index, 0);
  EXPECT_EQ(s.channels[2].name, "wrist");
  EXPECT_EQ(s.channels[2].target.index, 1);
}

TEST(JointNames, ContinuousIsARevoluteJointWithoutLimitsAndIsRecorded) {
  const Scene s = parseScene(kGripper, "gripper.yaml");
  const int wrist = s.figure.findLink("wrist");
  EXPECT_EQ(s.figure.joint(wrist).type, kinematics::JointType::Revolute);
  EXPECT_FALSE(s.figure.limits(wrist).has_value());
  ASSERT_EQ(s.continuousJoint.size(), 5u);
  EXPECT_EQ(s.continuousJoint, (std::vector<bool>{false, true, false, false, false}));
  // Two turns, not clamped.
  std::vector<double> q(5);
  Eigen::Isometry3d X_WR;
  s.sample(1.0, q, X_WR);
  EXPECT_NEAR(q[1], 720 * kDeg, 1e-12);
}

TEST(JointNames, MimicJointsFollowTheirSourceWhenSampled) {
  const Scene s = parseScene(kGripper, "gripper.yaml");
  const int right = s.figure.findJoint("right_finger_joint");
  const int thumb = s.figure.findJoint("thumb");
  ASSERT_TRUE(s.figure.mimic(right).has_value());
  EXPECT_EQ(s.figure.mimic(right)->link, s.figure.findJoint("finger_joint"));
  EXPECT_EQ(s.figure.independentJoints().size(), 3u);
  std::vector<double> q(5);
  Eigen::Isometry3d X_WR;
  s.sample(0.5, q, X_WR);
  EXPECT_NEAR(q[static_cast<std::size_t>(right)], 2 * 0.01 + 0.001, 1e-15);
  // The offset is in the scene's units of the joint's kind: degrees here.
  EXPECT_NEAR(q[static_cast<std::size_t>(thumb)], -30 * kDeg + 10 * kDeg, 1e-12);
}

}  // namespace
}  // namespace articula::scene
