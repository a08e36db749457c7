// The helical (screw) joint: its motion against matrices written out by hand (about z, about a
// general axis, with an offset, in a chain with revolute and prismatic joints, from DH rows), pitch
// 0 as a revolute joint, the forward kinematics loop against linkPlacement on random trees with
// screws, what Figure rejects, and the joint type table covering every JointType.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "kinematics/dh.hpp"
#include "kinematics/figure.hpp"
#include "support/eigen_compare.hpp"
#include "support/random_figures.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/
using ::testing::HasSubstr;
using ::testing::ThrowsMessage;

constexpr double kTolerance = 1e-14;

Joint helical(const Eigen::Vector3d& axis, double pitch, double offset = 0.0) {
  Joint joint;
  joint.type = JointType::Helical;
  joint.axis = axis;
  joint.pitch = pitch;
  joint.offset = offset;
  return joint;
}

// Homogeneous matrices, entry by entry.
Eigen::Matrix4d translation(double x, double y, double z) {
  Eigen::Matrix4d T;
  T << 1, 0, 0, x,
       0, 1, 0, y,
       0, 0, 1, z,
       0, 0, 0, 1;
  return T;
}

Eigen::Matrix4d rotationZ(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix4d R;
  R << c, -s, 0, 0,
       s,  c, 0, 0,
       0,  0, 1, 0,
       0,  0, 0, 1;
  return R;
}

Eigen::Matrix4d rotationX(double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Eigen::Matrix4d R;
  R << 1, 0,  0, 0,
       0, c, -s, 0,
       0, s,  c, 0,
       0, 0,  0, 1;
  return R;
}

// The world poses forwardKinematics gives for q, with the base at the identity.
std::vector<Eigen::Isometry3d> poses(const Figure& figure, const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()));
  forwardKinematics(figure, Eigen::Isometry3d::Identity(), q, X_WL);
  return X_WL;
}

// Trees with joints mostly revolute (1 in 8 fixed, 1 in 8 prismatic), branching back to an
// earlier link 1 time in 5; withScrews turns about half of the revolute joints into screws.
class ScrewTrees : public RandomFigureGenerator {
 public:
  explicit ScrewTrees(std::uint64_t seed) : RandomFigureGenerator(seed, {8, 5}) {}

  // Identity, an exact turn about z with a translation (a shape the loop special-cases), general.
  Eigen::Isometry3d placement() override {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    switch (pick(3)) {
      case 0:
        break;
      case 1:
        X.linear() << std::cos(0.7), -std::sin(0.7), 0, std::sin(0.7), std::cos(0.7), 0, 0, 0, 1;
        X.translation() = Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
        break;
      default:
        X = rigid();
        break;
    }
    return X;
  }

  // Coordinate axes of both signs (kept by the loop) and general ones (rewritten about z).
  Eigen::Vector3d axis() override {
    const int k = pick(3);
    switch (pick(3)) {
      case 0:
        return Eigen::Vector3d::Unit(k);
      case 1:
        return -Eigen::Vector3d::Unit(k);
      default:
        return Eigen::Vector3d(uniform(-1, 1), uniform(-1, 1), 1.0).normalized();
    }
  }

  Eigen::Isometry3d rigid() {
    Eigen::Isometry3d X(Eigen::Translation3d(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
    X.rotate(Eigen::AngleAxisd(uniform(-3.2, 3.2), Eigen::Vector3d(1.0, uniform(-1, 1), 0.5)
                                                       .normalized()));
    return X;
  }

  std::vector<LinkSpec> withScrews(int links) {
    std::vector<LinkSpec> specs = this->specs(links);
    for (LinkSpec& spec : specs) {
      if (spec.joint.type == JointType::Revolute && pick(2) == 0) {
        spec.joint.type = JointType::Helical;
        spec.joint.pitch = uniform(-0.3, 0.3);
      }
    }
    return specs;
  }
};

// A root and one link on the given joint.
Figure oneJoint(const Joint& joint) {
  return Figure({{"base", -1, {}, std::nullopt}, {"screw", 0, joint, std::nullopt}});
}

TEST(Helical, AboutZIsRzAndPitchTimesQAlongZ) {
  constexpr double pitch = 0.05;  // 5 cm per radian
  const Joint joint = helical(Eigen::Vector3d::UnitZ(), pitch);
  const Figure figure = oneJoint(joint);
  for (const double q : {0.0, 0.7, -2.5, 7.0}) {
    SCOPED_TRACE(q);
    const double c = std::cos(q), s = std::sin(q);
    Eigen::Matrix4d expected;
    expected << c, -s, 0, 0,
                s,  c, 0, 0,
                0,  0, 1, pitch * q,
                0,  0, 0, 1;
    EXPECT_TRUE(matricesNear(jointMotion(joint, q).matrix(), expected, kTolerance));
    EXPECT_TRUE(matricesNear(poses(figure, {q})[1].matrix(), expected, kTolerance));
  }
}

TEST(Helical, AboutAGeneralAxisIsRodriguesAndPitchTimesQAlongIt) {
  // u = (1, 2, 2) / 3, off every coordinate axis, so the loop takes its rotated-frame path.
  const Eigen::Vector3d u(1.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0);
  constexpr double pitch = -0.2;
  const Joint joint = helical(u, pitch);
  const Figure figure = oneJoint(joint);
  for (const double q : {0.4, -1.3, 3.0}) {
    SCOPED_TRACE(q);
    // Rodrigues: R = c I + s [u]x + (1 - c) u u^T.
    const double c = std::cos(q), s = std::sin(q), v = 1.0 - c;
    const double x = u.x(), y = u.y(), z = u.z();
    Eigen::Matrix4d expected;
    expected << c + v * x * x,     v * x * y - s * z, v * x * z + s * y, pitch * q * x,
                v * x * y + s * z, c + v * y * y,     v * y * z - s * x, pitch * q * y,
                v * x * z - s * y, v * y * z + s * x, c + v * z * z,     pitch * q * z,
                0,                 0,                 0,                 1;
    EXPECT_TRUE(matricesNear(jointMotion(joint, q).matrix(), expected, kTolerance));
    EXPECT_TRUE(matricesNear(poses(figure, {q})[1].matrix(), expected, kTolerance));
  }
}

TEST(Helical, OffsetIsAddedBeforeBothTurnAndTravel) {
  constexpr double pitch = 0.1, offset = 0.3, q = 0.5;
  // Along -x: a screw about -x by a is one about +x by -a, the same pitch.
  const Joint joint = helical(-Eigen::Vector3d::UnitX(), pitch, offset);
  const double angle = -(q + offset);
  const Eigen::Matrix4d expected = translation(pitch * angle, 0, 0) * rotationX(angle);
  EXPECT_TRUE(matricesNear(jointMotion(joint, q).matrix(), expected, kTolerance));
  EXPECT_TRUE(matricesNear(poses(oneJoint(joint), {q})[1].matrix(), expected, kTolerance));
}

TEST(Helical, ChainOfRevoluteHelicalPrismaticIsTheProductOfItsMatrices) {
  Joint turn;
  turn.type = JointType::Revolute;
  turn.X_PJ.translation() = Eigen::Vector3d(0.0, 0.0, 0.3);
  Joint screw = helical(Eigen::Vector3d::UnitX(), 0.02, 0.1);
  screw.X_PJ.translation() = Eigen::Vector3d(0.4, 0.0, 0.0);
  screw.X_JL.translation() = Eigen::Vector3d(0.0, 0.05, 0.0);
  Joint slide;
  slide.type = JointType::Prismatic;
  slide.axis = Eigen::Vector3d::UnitY();
  slide.X_PJ.translation() = Eigen::Vector3d(0.1, 0.0, 0.0);
  const Figure figure({{"base", -1, {}, std::nullopt},
                       {"turn", 0, turn, std::nullopt},
                       {"screw", 1, screw, std::nullopt},
                       {"slide", 2, slide, std::nullopt}});
  ASSERT_EQ(figure.dof(), 3);
  const std::vector<double> q{0.8, -1.2, 0.25};
  const Eigen::Matrix4d X_W1 = translation(0, 0, 0.3) * rotationZ(q[0]);
  const double screwAngle = q[1] + 0.1;
  const Eigen::Matrix4d X_W2 = X_W1 * translation(0.4, 0, 0) *
                               (translation(0.02 * screwAngle, 0, 0) * rotationX(screwAngle)) *
                               translation(0, 0.05, 0);
  const Eigen::Matrix4d X_W3 = X_W2 * translation(0.1, 0, 0) * translation(0, q[2], 0);
  const std::vector<Eigen::Isometry3d> X_WL = poses(figure, q);
  EXPECT_TRUE(matricesNear(X_WL[1].matrix(), X_W1, kTolerance));
  EXPECT_TRUE(matricesNear(X_WL[2].matrix(), X_W2, kTolerance));
  EXPECT_TRUE(matricesNear(X_WL[3].matrix(), X_W3, kTolerance));
}

TEST(Helical, DhRowsMoveThetaAndDTogether) {
  const DhRow row{0.35, 0.4, 0.12, 0.6};
  constexpr double pitch = 0.03, offset = 0.1, q = -0.7;
  const double s = q + offset;
  // Modified: Rx(alpha) Tx(a) Tz(d + pitch s) Rz(theta + s).
  EXPECT_TRUE(matricesNear(
      linkPlacement(modifiedDh(row, JointType::Helical, offset, pitch), q).matrix(),
      rotationX(row.alpha) * translation(row.a, 0, 0) * translation(0, 0, row.d + pitch * s) *
          rotationZ(row.theta + s),
      kTolerance));
  // Standard: Rz(theta + s) Tz(d + pitch s) Tx(a) Rx(alpha).
  EXPECT_TRUE(matricesNear(
      linkPlacement(standardDh(row, JointType::Helical, offset, pitch), q).matrix(),
      rotationZ(row.theta + s) * translation(0, 0, row.d + pitch * s) *
          translation(row.a, 0, 0) * rotationX(row.alpha),
      kTolerance));
}

TEST(Helical, PairedJointIsOuterTimesScrewTimesInverseInner) {
  const Eigen::Isometry3d X_PO(Eigen::Translation3d(0.1, -0.2, 0.3));
  const Eigen::Isometry3d X_CI(Eigen::Translation3d(0.0, 0.0, -0.05));
  const Joint joint =
      pairedJoint(X_PO, X_CI, Eigen::Vector3d::UnitZ(), JointType::Helical, 0.2, 0.04);
  const double s = 0.5 + 0.2;
  EXPECT_TRUE(matricesNear(linkPlacement(joint, 0.5).matrix(),
                           X_PO.matrix() * translation(0, 0, 0.04 * s) * rotationZ(s) *
                               X_CI.inverse().matrix(),
                           kTolerance));
}

TEST(Helical, PitchZeroIsRevolute) {
  ScrewTrees random(31);
  std::vector<LinkSpec> screws = random.specs(40);
  std::vector<LinkSpec> turns = screws;
  for (LinkSpec& spec : screws) {
    if (spec.joint.type == JointType::Revolute) spec.joint.type = JointType::Helical;
  }
  const Figure screwFigure(screws), turnFigure(turns);
  const std::vector<double> q = random.configuration(turnFigure);
  const std::vector<Eigen::Isometry3d> expected = poses(turnFigure, q);
  const std::vector<Eigen::Isometry3d> actual = poses(screwFigure, q);
  for (size_t i = 0; i < actual.size(); ++i) {
    SCOPED_TRACE(i);
    ASSERT_TRUE(posesNear(actual[i], expected[i], 40 * 1e-12));
  }
}

TEST(Helical, LoopMatchesLinkPlacementOnRandomTreesWithScrews) {
  ScrewTrees random(4711);
  int screws = 0;
  // Around one block of sines and cosines (32 rotating joints), odd and even counts.
  for (const int links : {2, 9, 34, 71}) {
    for (int figureIndex = 0; figureIndex < 4; ++figureIndex) {
      const Figure figure(random.withScrews(links));
      for (int i = 0; i < figure.linkCount(); ++i)
        screws += figure.joint(i).type == JointType::Helical ? 1 : 0;
      const Eigen::Isometry3d X_WR = random.rigid();
      const std::vector<double> q = random.configuration(figure);
      const std::vector<Eigen::Isometry3d> expected = referenceFk(figure, X_WR, q);
      std::vector<Eigen::Isometry3d> X_WL(expected.size());
      forwardKinematics(figure, X_WR, q, X_WL);
      // Placements stay within about 1 m, so poses within about `links` m.
      for (size_t i = 0; i < X_WL.size(); ++i) {
        ASSERT_TRUE(posesNear(X_WL[i], expected[i], links * 1e-12))
            << "link " << i << " of " << links << ", figure " << figureIndex;
      }
    }
  }
  EXPECT_GT(screws, 20);  // the trees do test the screw
}

// Builds a figure of a root and one link on `joint`, for the rejection tests.
auto buildWith(const Joint& joint) {
  return [joint] { oneJoint(joint); };
}

TEST(Helical, FigureRejectsAPitchThatIsNotFinite) {
  for (const double pitch : {NAN, INFINITY, -INFINITY}) {
    SCOPED_TRACE(pitch);
    EXPECT_THAT(buildWith(helical(Eigen::Vector3d::UnitZ(), pitch)),
                ThrowsMessage<std::invalid_argument>(
                    HasSubstr("link 1 ('screw'): joint pitch is not finite")));
  }
}

TEST(Helical, FigureRejectsAPitchOnAJointThatIsNotHelical) {
  for (const JointType type : {JointType::Revolute, JointType::Prismatic, JointType::Fixed}) {
    SCOPED_TRACE(std::string(jointTraits(type).name));
    Joint joint = helical(Eigen::Vector3d::UnitZ(), 0.01);
    joint.type = type;
    EXPECT_THAT(buildWith(joint), ThrowsMessage<std::invalid_argument>(HasSubstr(
                                      "joint pitch is not 0 on a joint that is not helical")));
  }
}

TEST(Helical, FigureRejectsANonUnitAxisAndAHelicalRoot) {
  EXPECT_THAT(buildWith(helical(Eigen::Vector3d(0.0, 0.0, 2.0), 0.01)),
              ThrowsMessage<std::invalid_argument>(HasSubstr("joint axis is not a unit vector")));
  EXPECT_THAT([] { Figure({{"base", -1, helical(Eigen::Vector3d::UnitZ(), 0.01), std::nullopt}}); },
              ThrowsMessage<std::invalid_argument>(HasSubstr("root's joint must be fixed")));
}

TEST(Helical, JointHasAVariableMeasuredInRadians) {
  const Figure figure = oneJoint(helical(Eigen::Vector3d::UnitZ(), 0.01));
  EXPECT_EQ(figure.dof(), 1);
  EXPECT_EQ(figure.jointIndex(1), 0);
  const JointTraits traits = jointTraits(JointType::Helical);
  EXPECT_EQ(traits.name, "helical");
  EXPECT_EQ(traits.variable, JointVariable::Angle);
  EXPECT_TRUE(traits.rotates);
  EXPECT_TRUE(traits.translates);
}

TEST(JointTypes, EveryTypeIsListedOnceAndFoundByItsName) {
  int count = 0;
  for (int value = 0; !jointTraits(static_cast<JointType>(value)).name.empty(); ++value) {
    const JointType type = static_cast<JointType>(value);
    const std::string name(jointTraits(type).name);
    SCOPED_TRACE(name);
    EXPECT_EQ(std::count(kAllJointTypes.begin(), kAllJointTypes.end(), type), 1);
    EXPECT_EQ(jointTypeNamed(name), type);
    ++count;
  }
  EXPECT_EQ(count, static_cast<int>(kAllJointTypes.size()));
  EXPECT_EQ(jointTypeNamed("screw"), std::nullopt);
}

}  // namespace
}  // namespace articula::kinematics::test
