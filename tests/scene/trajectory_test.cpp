// Recorded trajectories played back by a scene: CSV and ROS JSON give the same clip, SI values
// whatever the scene's units, linear by default or another interpolation, combined with keyed
// channels, and the clip lasting as long as the recording. (Their errors are in the bad corpus.)
#include <gtest/gtest.h>

#include <numbers>
#include <string>

#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace articula::scene {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

const std::filesystem::path kFolder = test::sourcePath("tests/data/trajectories");

// The gripper of tests/data/scenes/gripper.yaml, without meshes, with `animation` appended.
Scene gripper(const std::string& animation) {
  const std::string text = R"(articula: 1
units: {length: mm, angle: deg}
figure:
  links:
    - name: base
    - name: upper_arm
      joint: {name: shoulder_pan_joint, type: revolute, axis: [0, 0, 1], limits: [-90, 90]}
    - name: wrist
      joint: {name: wrist_joint, type: continuous, axis: [0, 0, 1]}
    - name: left_finger
      joint: {name: finger_joint, type: prismatic, axis: [0, 1, 0], limits: [0, 40]}
    - name: right_finger
      parent: wrist
      joint: {name: right_finger_joint, type: prismatic, axis: [0, -1, 0], mimic: {joint: finger_joint}}
animation:
)" + animation;
  return parseScene(text, kFolder / "scene.yaml");
}

std::vector<double> sample(const Scene& s, double t) {
  std::vector<double> q(static_cast<std::size_t>(s.figure.dof()));
  Eigen::Isometry3d X_WR;
  s.sample(t, q, X_WR);
  return q;
}

TEST(Trajectory, CsvPlaysBackInSiUnitsLinearlyAndMimicsFollow) {
  const Scene s = gripper("  trajectory: gripper_wave.csv\n");
  // In radians and metres although the scene's units are degrees and millimetres.
  const std::vector<double> q = sample(s, 0.25);
  EXPECT_NEAR(q[0], 0.25, 1e-15);
  EXPECT_NEAR(q[2], 0.005, 1e-15);
  EXPECT_NEAR(q[3], 0.005, 1e-15);  // the mimic finger
  // The clip lasts as long as the recording, and holds after it.
  EXPECT_DOUBLE_EQ(s.timing.duration, 1.5);
  EXPECT_FALSE(s.timing.loop);
  EXPECT_NEAR(sample(s, 1.5)[0], 0.25, 1e-15);
}

TEST(Trajectory, RosJsonGivesTheSameClipAsCsv) {
  const Scene csv = gripper("  trajectory: gripper_wave.csv\n");
  const Scene json = gripper("  trajectory: gripper_wave.json\n");
  for (const double t : {0.0, 0.2, 0.5, 0.77, 1.0, 1.3, 1.5}) {
    const std::vector<double> a = sample(csv, t), b = sample(json, t);
    for (std::size_t j = 0; j < a.size(); ++j) EXPECT_NEAR(a[j], b[j], 1e-15) << "t = " << t << ", joint " << j;
  }
}

TEST(Trajectory, TakesAnyInterpolationAndCombinesWithKeyedChannels) {
  const Scene s = gripper(R"(  trajectory: {file: gripper_wave.csv, interpolation: step}
  duration: 2
  channels:
    - {joint: wrist_joint, interpolation: linear, keys: [[0, 0], [2, 720]]}
)");
  ASSERT_EQ(s.channels.size(), 3u);
  const std::vector<double> q = sample(s, 0.75);
  EXPECT_EQ(q[0], 0.5);  // step: the sample at 0.5 s holds until 1 s
  EXPECT_NEAR(q[1], 270 * kDeg, 1e-12);
  EXPECT_DOUBLE_EQ(s.timing.duration, 2.0);
}

}  // namespace
}  // namespace articula::scene
