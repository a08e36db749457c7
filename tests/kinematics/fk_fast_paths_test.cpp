// The forward kinematics loop's special cases against the plain definition
// X_WL = X_WP * X_PJ * M(q) * X_JL: placements that are exact rotations about a coordinate axis
// (with or without a translation), the straight-line code for standard DH, modified DH and paired
// joints, figures with more revolute joints than one block of sines and cosines (odd and even
// counts), branches back to earlier links, and bit-for-bit repeatability.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "kinematics/dh.hpp"
#include "kinematics/figure.hpp"
#include "support/eigen_compare.hpp"
#include "support/random_figures.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/

constexpr double kTolerance = 1e-12;

// A rotation about coordinate axis k written out entry by entry, so that the axis' row and column
// are exactly those of the identity (the pattern the loop recognises).
Eigen::Matrix3d exactAxisRotation(int k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  R(k, k) = 1.0;
  R(a, a) = c;
  R(b, a) = s;
  R(a, b) = -s;
  R(b, b) = c;
  return R;
}

// Trees with joints mostly revolute (1 in 8 fixed, 1 in 8 prismatic), so that long figures need
// several blocks of sines and cosines, branching back to any earlier link 1 time in 5.
class Generator : public RandomFigureGenerator {
 public:
  explicit Generator(std::uint64_t seed) : RandomFigureGenerator(seed, {8, 5}) {}

  Eigen::Vector3d randomVector() { return {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}; }

  // Identity, translation, exact rotation about x, y or z (with and without a translation),
  // general.
  Eigen::Isometry3d placement() override {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    switch (pick(6)) {
      case 0:
        break;
      case 1:
        X.translation() = randomVector();
        break;
      case 2:
        X.linear() = exactAxisRotation(pick(3), uniform(-3.2, 3.2));
        break;
      case 3:
        X.linear() = exactAxisRotation(pick(3), uniform(-3.2, 3.2));
        X.translation() = randomVector();
        break;
      default:
        X.linear() = Eigen::AngleAxisd(uniform(-3.2, 3.2), randomVector().normalized()).toRotationMatrix();
        X.translation() = randomVector();
        break;
    }
    return X;
  }

  Eigen::Vector3d axis() override {
    switch (pick(5)) {
      case 0:
        return Eigen::Vector3d::Unit(pick(3));
      case 1:
        return -Eigen::Vector3d::Unit(pick(3));
      case 2:
        return Eigen::Vector3d::UnitZ();
      default:
        return randomVector().normalized();
    }
  }

  Eigen::Isometry3d rigid() {
    Eigen::Isometry3d X{Eigen::Translation3d(randomVector())};
    X.rotate(Eigen::AngleAxisd(uniform(-3.2, 3.2), randomVector().normalized()));
    return X;
  }
};

int revoluteCount(const Figure& figure) {
  int count = 0;
  for (int i = 0; i < figure.linkCount(); ++i)
    count += figure.joint(i).type == JointType::Revolute ? 1 : 0;
  return count;
}

void expectMatchesDefinition(const Figure& figure, const Eigen::Isometry3d& X_WR,
                             const std::vector<double>& q, double tolerance) {
  std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()));
  for (auto& X : X_WL) X.matrix().setConstant(NAN);
  forwardKinematics(figure, X_WR, q, X_WL);
  const auto expected = referenceFk(figure, X_WR, q);
  for (size_t i = 0; i < X_WL.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "link " << i << " of " << X_WL.size() << " ("
                                      << revoluteCount(figure) << " revolute)");
    ASSERT_TRUE(matricesNear(X_WL[i].matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1), 0.0));
    ASSERT_TRUE(posesNear(X_WL[i], expected[i], tolerance));
  }
}

TEST(FkFastPaths, AxisRotationPlacementsAndLongFiguresMatchTheDefinition) {
  Generator random(20240611);
  // Link counts around multiples of one block (32 revolute joints) and odd and even counts.
  for (const int links : {2, 3, 10, 33, 40, 41, 70, 71, 150}) {
    for (int figureIndex = 0; figureIndex < 4; ++figureIndex) {
      const Figure figure(random.specs(links));
      for (int trial = 0; trial < 3; ++trial) {
        // Placements stay within about 1 m, so poses within about `links` m.
        expectMatchesDefinition(figure, random.rigid(), random.configuration(figure),
                                links * kTolerance);
        if (::testing::Test::HasFatalFailure()) return;
      }
    }
  }
}

TEST(FkFastPaths, LongSerialChainsOfEveryDhKind) {
  // Standard DH rows with and without a twist, modified DH rows, and paired joints about each
  // coordinate axis, each in a chain long enough for several blocks of sines and cosines.
  Generator random(7);
  std::vector<LinkSpec> standard{{"base", -1, {}, std::nullopt}};
  std::vector<LinkSpec> modified{{"base", -1, {}, std::nullopt}};
  std::vector<LinkSpec> paired{{"base", -1, {}, std::nullopt}};
  constexpr double quarter = std::numbers::pi / 2;
  const std::array<double, 5> twists{0.0, quarter, -quarter, 0.3, 0.0};
  for (int i = 1; i <= 101; ++i) {
    const DhRow row{random.uniform(-0.3, 0.3), twists[static_cast<size_t>(i % 5)],
                    random.uniform(-0.3, 0.3), random.uniform(-1, 1)};
    const std::string name = "link" + std::to_string(i);
    standard.push_back({name, i - 1, standardDh(row, JointType::Revolute), std::nullopt});
    modified.push_back({name, i - 1, modifiedDh(row, JointType::Revolute), std::nullopt});
    const Eigen::Isometry3d X_PO(Eigen::Translation3d(random.randomVector() * 0.2));
    const Eigen::Isometry3d X_CI(Eigen::Translation3d(random.randomVector() * 0.2));
    const Eigen::Vector3d axis = (i % 7 == 0 ? -1.0 : 1.0) * Eigen::Vector3d::Unit(i % 3);
    paired.push_back({name, i - 1, pairedJoint(X_PO, X_CI, axis, JointType::Revolute),
                      std::nullopt});
  }
  for (auto* specs : {&standard, &modified, &paired}) {
    const Figure figure(*specs);
    for (int trial = 0; trial < 3; ++trial) {
      expectMatchesDefinition(figure, random.rigid(), random.configuration(figure),
                              60 * kTolerance);
      if (::testing::Test::HasFatalFailure()) return;
    }
  }
}

TEST(FkFastPaths, RepeatedCallsAgreeBitForBit) {
  Generator random(99);
  const Figure figure(random.specs(80));
  const std::vector<double> q = random.configuration(figure);
  const Eigen::Isometry3d X_WR = random.rigid();
  std::vector<Eigen::Isometry3d> first(80), second(80);
  forwardKinematics(figure, X_WR, q, first);
  forwardKinematics(figure, X_WR, q, second);
  for (size_t i = 0; i < first.size(); ++i) {
    for (Eigen::Index k = 0; k < 16; ++k) {
      ASSERT_EQ(std::bit_cast<std::uint64_t>(first[i].data()[k]),
                std::bit_cast<std::uint64_t>(second[i].data()[k]))
          << "link " << i << " entry " << k;
    }
  }
}

}  // namespace
}  // namespace articula::kinematics::test
