// Forward kinematics over seeded random trees: rotations stay orthonormal with det +1, the bottom
// row is exactly (0 0 0 1), and the fast loop (which rewrites joints about z and skips identity
// placements) agrees with the plain definition X_WL = X_WP * X_PJ * M(q) * X_JL.
#include <gtest/gtest.h>

#include <random>

#include "kinematics/figure.hpp"
#include "support/eigen_compare.hpp"
#include "support/random_figures.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/

constexpr double kTolerance = 1e-12;

// Trees with 1 joint in 4 fixed and 1 in 4 prismatic, mostly chains, branching back to any
// earlier link 1 time in 4.
class RandomFigures : public RandomFigureGenerator {
 public:
  explicit RandomFigures(std::uint64_t seed) : RandomFigureGenerator(seed, {4, 4}) {}

  Eigen::Vector3d unitVector() {
    Eigen::Vector3d v;
    do {
      const std::array<double, 3> r{gaussian_(random_), gaussian_(random_), gaussian_(random_)};
      v = Eigen::Vector3d(r[0], r[1], r[2]);
    } while (v.norm() < 1e-3);
    return v.normalized();
  }

  Eigen::Isometry3d rigid() {
    const std::array<double, 3> p{uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)};
    Eigen::Isometry3d X(Eigen::Translation3d(p[0], p[1], p[2]));
    X.rotate(Eigen::AngleAxisd(uniform(-3.2, 3.2), unitVector()));
    return X;
  }

  // Every shape the loop special-cases: identity, pure translation, general.
  Eigen::Isometry3d placement() override {
    switch (pick(3)) {
      case 0:
        return Eigen::Isometry3d::Identity();
      case 1:
        return Eigen::Isometry3d(Eigen::Translation3d(uniform(-1, 1), 0.0, uniform(-1, 1)));
      default:
        return rigid();
    }
  }

  // Coordinate axes take their own path through the constructor, the rest (one of them a hair
  // off x) are rewritten about z.
  Eigen::Vector3d axis() override {
    switch (pick(6)) {
      case 0:
        return Eigen::Vector3d::UnitZ();
      case 1:
        return -Eigen::Vector3d::UnitZ();
      case 2:
        return Eigen::Vector3d::UnitX();
      case 3:
        return -Eigen::Vector3d::UnitY();
      case 4:
        return Eigen::Vector3d(1.0, 1e-9, 0.0).normalized();
      default:
        return unitVector();
    }
  }

  Figure tree(int links) { return Figure(specs(links)); }

 private:
  std::normal_distribution<double> gaussian_;
};

TEST(FkInvariants, SeededRandomTreesMatchTheDefinitionAndStayRigid) {
  RandomFigures random(1234);
  for (int figureIndex = 0; figureIndex < 20; ++figureIndex) {
    const Figure figure = random.tree(40);
    for (int trial = 0; trial < 10; ++trial) {
      const Eigen::Isometry3d X_WR = random.rigid();
      const std::vector<double> q = random.configuration(figure);
      // Poison the buffer: the loop must overwrite every entry, bottom row included.
      std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()));
      for (auto& X : X_WL) X.matrix().setConstant(NAN);
      forwardKinematics(figure, X_WR, q, X_WL);
      const auto expected = referenceFk(figure, X_WR, q);
      for (size_t i = 0; i < X_WL.size(); ++i) {
        SCOPED_TRACE(::testing::Message()
                     << "figure " << figureIndex << " trial " << trial << " link " << i);
        const Eigen::Matrix3d R = X_WL[i].linear();
        ASSERT_TRUE(matricesNear(R.transpose() * R, Eigen::Matrix3d::Identity(), kTolerance));
        ASSERT_NEAR(R.determinant(), 1.0, kTolerance);
        ASSERT_TRUE(matricesNear(X_WL[i].matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1), 0.0));
        // Forty random links reach about 40 m from the origin: 1e-12 relative.
        ASSERT_TRUE(posesNear(X_WL[i], expected[i], 40 * kTolerance));
      }
    }
  }
}

TEST(FkInvariants, RootPlacementMayAliasTheFirstOutput) {
  RandomFigures random(99);
  const Figure figure = random.tree(10);
  const std::vector<double> q = random.configuration(figure);
  const Eigen::Isometry3d X_WR = random.rigid();
  std::vector<Eigen::Isometry3d> separate(10), aliased(10);
  forwardKinematics(figure, X_WR, q, separate);
  aliased[0] = X_WR;
  forwardKinematics(figure, aliased[0], q, aliased);
  for (size_t i = 0; i < 10; ++i)
    EXPECT_TRUE(posesNear(aliased[i], separate[i], 0.0)) << "link " << i;
}

TEST(FkInvariants, JointMotionIsRotationOrTranslationByQPlusOffset) {
  Joint joint;
  joint.type = JointType::Revolute;
  joint.axis = Eigen::Vector3d(1, 2, 2) / 3.0;
  joint.offset = 0.25;
  EXPECT_TRUE(posesNear(jointMotion(joint, 0.5),
                        Eigen::Isometry3d(Eigen::AngleAxisd(0.75, joint.axis)), kTolerance));
  joint.type = JointType::Prismatic;
  EXPECT_TRUE(posesNear(jointMotion(joint, 0.5),
                        Eigen::Isometry3d(Eigen::Translation3d(0.75 * joint.axis)), kTolerance));
  joint.type = JointType::Fixed;
  EXPECT_TRUE(posesNear(jointMotion(joint, 0.5), Eigen::Isometry3d::Identity(), 0.0));
}

}  // namespace
}  // namespace articula::kinematics::test
