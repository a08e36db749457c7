// The joint sweep, the clip of a robot that comes without one: each settable joint in turn, from
// its rest value through its range and back, worked out by hand for a small figure.
#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "scene/joint_sweep.hpp"

namespace articula::scene {
namespace {

using kinematics::Joint;
using kinematics::JointLimits;
using kinematics::JointType;
using kinematics::LinkSpec;
using kinematics::Mimic;

Joint joint(JointType type) {
  Joint j;
  j.type = type;
  return j;
}

// shoulder [-1, 2] rad, a fixed mount, wrist continuous, a finger [0.01, 0.04] m (zero lies below:
// it rests at 0.01), a second finger mimicking it, a prismatic slide without limits, and an elbow
// whose limits are one value.
Scene robot() {
  Scene scene;
  scene.figure = kinematics::Figure(
      {{"base", -1, {}, std::nullopt},
       {"upper", 0, joint(JointType::Revolute), JointLimits{-1.0, 2.0}, "shoulder"},
       {"mount", 1, joint(JointType::Fixed), std::nullopt},
       {"hand", 2, joint(JointType::Revolute), std::nullopt, "wrist"},
       {"finger_a", 3, joint(JointType::Prismatic), JointLimits{0.01, 0.04}},
       {"finger_b", 3, joint(JointType::Prismatic), JointLimits{0.01, 0.04}, "", Mimic{4, 1.0, 0.0}},
       {"slide", 0, joint(JointType::Prismatic), std::nullopt},
       {"elbow", 1, joint(JointType::Revolute), JointLimits{0.5, 0.5}}});
  return scene;
}

std::vector<double> poseAt(const Scene& scene, double t) {
  std::vector<double> q(static_cast<std::size_t>(scene.figure.dof()));
  Eigen::Isometry3d X_WR;
  scene.sample(t, q, X_WR);
  return q;
}

TEST(JointSweep, EachJointInTurnThroughItsRange) {
  Scene scene = robot();
  setJointSweep(scene);
  // shoulder, wrist and finger_a sweep; finger_b follows, slide has no range, elbow holds 0.5.
  ASSERT_EQ(scene.channels.size(), 4u);
  EXPECT_EQ(scene.channels[0].name, "shoulder");
  EXPECT_EQ(scene.channels[1].name, "wrist");
  EXPECT_EQ(scene.channels[2].name, "finger_a");
  EXPECT_EQ(scene.channels[3].name, "elbow");
  EXPECT_EQ(scene.timing.duration, 3 * kSweepSecondsPerJoint);
  EXPECT_EQ(scene.frameCount(), 180);  // 6 s at 30 fps, looping: the last frame is not the first
  // A shot per turn (the elbow holds, it has no turn): the automatic camera frames each on its own.
  EXPECT_EQ(scene.shotStarts, (std::vector<double>{kSweepSecondsPerJoint, 2 * kSweepSecondsPerJoint}));

  const double h = kSweepSecondsPerJoint;
  // The rest pose: every joint at 0 clamped into its limits; finger_b follows finger_a.
  EXPECT_EQ(poseAt(scene, 0.0), (std::vector<double>{0.0, 0.0, 0.01, 0.01, 0.0, 0.5}));
  // The shoulder's turn: upper limit at a quarter, lower at three quarters, back at rest.
  EXPECT_DOUBLE_EQ(poseAt(scene, 0.25 * h)[0], 2.0);
  EXPECT_DOUBLE_EQ(poseAt(scene, 0.75 * h)[0], -1.0);
  for (double t = 0.0; t <= h; t += h / 50) {
    const double shoulder = poseAt(scene, t)[0];
    EXPECT_GE(shoulder, -1.0) << t;  // monotone: never past a limit
    EXPECT_LE(shoulder, 2.0) << t;
  }
  // The wrist turns once in its turn: half a turn half-way.
  EXPECT_DOUBLE_EQ(poseAt(scene, h)[1], 0.0);
  EXPECT_DOUBLE_EQ(poseAt(scene, 1.5 * h)[1], std::numbers::pi);
  EXPECT_DOUBLE_EQ(poseAt(scene, 2 * h)[1], 2 * std::numbers::pi);
  // finger_a opens in the third turn and finger_b follows it; the shoulder is back at rest.
  const std::vector<double> q = poseAt(scene, 2.25 * h);
  EXPECT_DOUBLE_EQ(q[0], 0.0);
  EXPECT_DOUBLE_EQ(q[2], 0.04);
  EXPECT_DOUBLE_EQ(q[3], 0.04);
}

TEST(JointSweep, AFigureWithNothingToSweepIsOneStillFrame) {
  Scene scene;
  scene.figure = kinematics::Figure({{"base", -1, {}, std::nullopt},
                                     {"tool", 0, joint(JointType::Fixed), std::nullopt}});
  setJointSweep(scene);
  EXPECT_TRUE(scene.channels.empty());
  EXPECT_EQ(scene.frameCount(), 1);
  EXPECT_TRUE(scene.shotStarts.empty());
}

}  // namespace
}  // namespace articula::scene
