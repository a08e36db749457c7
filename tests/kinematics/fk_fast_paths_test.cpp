// The forward kinematics loop's special cases against the plain definition
// X_WL = X_WP * X_PJ * M(q) * X_JL: placements that are exact rotations about a coordinate axis
// (with or without a translation), the straight-line code for standard DH, modified DH and paired
// joints, figures with more revolute joints than one block of sines and cosines (odd and even
// counts), branches back to earlier links, and bit-for-bit repeatability.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <numbers>

#include "kinematics/dh.hpp"
#include "kinematics/figure.hpp"
#include "random_figures.hpp"

namespace articula::kinematics::test {
namespace {

constexpr double kTolerance = 1e-12;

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
