// The helical joint as scene files write it: the pitch in the file's units (length per angle),
// converted to metres per radian, in paired joint coordinates and in a DH row, checked against
// poses worked out by hand.
#include <gtest/gtest.h>

#include <numbers>

#include "kinematics/figure.hpp"
#include "scene/scene.hpp"
#include "support/eigen_compare.hpp"

namespace articula::scene {
namespace {

constexpr double kPi = std::numbers::pi;

std::vector<Eigen::Isometry3d> posesAt(const Scene& s, std::vector<double> q) {
  std::vector<Eigen::Isometry3d> X(static_cast<std::size_t>(s.figure.linkCount()), Eigen::Isometry3d::Identity());
  kinematics::forwardKinematics(s.figure, Eigen::Isometry3d::Identity(), q, X);
  return X;
}

std::string errorsOf(std::string_view text) {
  try {
    parseScene(text, "scene.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

// A screw of 5 mm lead per turn: 5/360 mm per degree.
TEST(HelicalJoint, PairedCoordinatesTurnAndAdvanceByThePitch) {
  const Scene s = parseScene(R"(articula: 1
units: {length: mm, angle: deg}
figure:
  links:
    - name: base
    - name: nut
      joint: {type: helical, axis: [0, 0, 1], outer_frame: {origin: [100, 0, 0]}, pitch: 0.013888888888888889}
)", "scene.yaml");
  ASSERT_EQ(s.figure.dof(), 1);
  // 5 mm per 2 pi rad, in metres per radian.
  EXPECT_NEAR(s.figure.joint(1).pitch, 0.005 / (2 * kPi), 1e-15);
  EXPECT_EQ(s.jointUnitScale[0], kPi / 180);  // the variable is an angle, in degrees

  // A quarter turn: Rz(90 deg) and 5/4 mm up, after the 100 mm outer frame.
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.linear() << 0, -1, 0,  //
      1, 0, 0,                    //
      0, 0, 1;
  expected.translation() << 0.1, 0, 0.00125;
  EXPECT_TRUE(test::posesNear(posesAt(s, {kPi / 2})[1], expected, 1e-12));
}

TEST(HelicalJoint, ADhRowAddsThePitchTimesTheAngleToD) {
  const Scene s = parseScene(R"(articula: 1
units: {length: mm, angle: deg}
figure:
  dh_convention: modified
  links:
    - name: base
    - name: nut
      joint: {type: helical, dh: {a: 20, alpha: 0, d: 10, theta: 0}, pitch: 0.013888888888888889}
)", "scene.yaml");
  // One whole turn: the rotation is back to the identity, d = 10 + 5 mm.
  Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
  expected.translation() << 0.02, 0, 0.015;
  EXPECT_TRUE(test::posesNear(posesAt(s, {2 * kPi})[1], expected, 1e-12));
  // Half a turn: Rz(180 deg) and d = 12.5 mm.
  expected.linear() = Eigen::Vector3d(-1, -1, 1).asDiagonal();
  expected.translation() << 0.02, 0, 0.0125;
  EXPECT_TRUE(test::posesNear(posesAt(s, {kPi})[1], expected, 1e-12));
}

// A helical joint's variable is an angle: its channel reads (and `curves` plots it) in the file's
// angle unit, while a prismatic joint's is a length.
TEST(HelicalJoint, ItsChannelIsInTheFilesAngleUnit) {
  const Scene s = parseScene(R"(articula: 1
units: {length: mm, angle: deg}
figure:
  links:
    - name: base
    - name: nut
      joint: {type: helical, axis: [0, 0, 1], pitch: 0.01}
    - name: slide
      joint: {type: prismatic, axis: [1, 0, 0]}
animation:
  channels:
    - {joint: nut, interpolation: linear, keys: [[0, 0], [1, 720]]}
    - {joint: slide, interpolation: linear, keys: [[0, 0], [1, 50]]}
)", "scene.yaml");
  ASSERT_EQ(s.channels.size(), 2u);
  const Scene::FileUnit screw = s.unitOf(s.channels[0].target);
  EXPECT_EQ(screw.name, "deg");
  EXPECT_NEAR(screw.perInternal, 180 / kPi, 1e-12);
  const Scene::FileUnit slide = s.unitOf(s.channels[1].target);
  EXPECT_EQ(slide.name, "mm");
  EXPECT_NEAR(slide.perInternal, 1000, 1e-9);
  // Two turns at 0.01 mm/deg: the nut has moved 7.2 mm up at the end.
  std::vector<double> q(2);
  Eigen::Isometry3d X_WR;
  s.sample(1.0, q, X_WR);
  EXPECT_NEAR(posesAt(s, q)[1].translation().z(), 0.0072, 1e-12);
}

TEST(HelicalJoint, NeedsAPitchAndOnlyItHasOne) {
  EXPECT_EQ(errorsOf(R"(articula: 1
figure:
  links:
    - name: base
    - name: nut
      joint: {type: helical, axis: [0, 0, 1]}
units: {angle: deg}  # last, so that the lines above keep their numbers
)"),
            "scene.yaml:6:21: error: the joint of link 'nut' is helical: it needs a 'pitch' (length per angle, "
            "in the file's units)\n"
            " 6 |       joint: {type: helical, axis: [0, 0, 1]}\n"
            "   |                     ^\n");
  EXPECT_EQ(errorsOf(R"(articula: 1
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, axis: [0, 0, 1], pitch: 0.1}
units: {angle: deg}  # last, so that the lines above keep their numbers
)"),
            "scene.yaml:6:55: error: the joint of link 'arm' is revolute: 'pitch' belongs to a helical joint\n"
            " 6 |       joint: {type: revolute, axis: [0, 0, 1], pitch: 0.1}\n"
            "   |                                                       ^\n");
}

}  // namespace
}  // namespace articula::scene
