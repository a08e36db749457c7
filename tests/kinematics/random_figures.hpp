#pragma once
// Seeded random figures for the forward kinematics loop's tests, and the check of the loop against
// the plain definition X_WL = X_WP * linkPlacement(joint, q) (what linkPlacement computes), link by
// link.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "eigen_compare.hpp"
#include "kinematics/figure.hpp"

namespace articula::kinematics::test {

// A rotation about coordinate axis k written out entry by entry, so that the axis' row and column
// are exactly those of the identity (the pattern the loop recognises).
inline Eigen::Matrix3d exactAxisRotation(int k, double angle) {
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

// How randomTree draws a tree's joints.
struct TreeOdds {
  int kinds = 4;  // a joint is fixed or prismatic with odds 1 in kinds each, else revolute
  int branchOneIn = 4;  // a link hangs off a random earlier link with odds 1 in branchOneIn
  bool withHelical = false;  // two of the kinds that are revolute become helical instead
};

// A random tree from any source with pick(n), uniform(lo, hi), placement() and axis(); the draws,
// in order per link: kind, X_PJ, axis, offset, X_JL, pitch (helical only), branch.
template <typename Random>
std::vector<LinkSpec> randomTree(Random& random, int links, const TreeOdds& odds) {
  std::vector<LinkSpec> specs;
  Joint mount;
  mount.X_PJ = random.placement();
  specs.push_back({"root", -1, mount, std::nullopt});
  for (int i = 1; i < links; ++i) {
    Joint joint;
    const int kind = random.pick(odds.kinds);
    joint.type = kind == 0 ? JointType::Fixed
                 : kind == 1 ? JointType::Prismatic
                             : JointType::Revolute;
    joint.X_PJ = random.placement();
    joint.axis = random.axis();
    joint.offset = random.uniform(-1, 1);
    joint.X_JL = random.placement();
    if (odds.withHelical && (kind == 2 || kind == 3)) {
      joint.type = JointType::Helical;
      joint.pitch = random.uniform(-0.3, 0.3);
    }
    const int parent = random.pick(odds.branchOneIn) == 0 ? random.pick(i) : i - 1;
    specs.push_back({"link" + std::to_string(i), parent, joint, std::nullopt});
  }
  return specs;
}

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : random_(seed) {}

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random_);
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }

  Eigen::Vector3d randomVector() { return {uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)}; }

  // Identity, translation, exact rotation about x, y or z (with and without a translation),
  // general.
  Eigen::Isometry3d placement() {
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

  Eigen::Vector3d axis() {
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

  // Mostly revolute joints, so that long figures need several blocks of sines and cosines; with
  // helical joints, a quarter of the joints are screws instead (the same draws otherwise).
  std::vector<LinkSpec> specs(int links, bool withHelical = false) {
    return randomTree(*this, links, {.kinds = 8, .branchOneIn = 5, .withHelical = withHelical});
  }

  std::vector<double> configuration(const Figure& figure) {
    std::vector<double> q;
    for (int j = 0; j < figure.dof(); ++j) q.push_back(uniform(-4, 4));
    return q;
  }

  Eigen::Isometry3d rigid() {
    Eigen::Isometry3d X{Eigen::Translation3d(randomVector())};
    X.rotate(Eigen::AngleAxisd(uniform(-3.2, 3.2), randomVector().normalized()));
    return X;
  }

 private:
  std::mt19937_64 random_;
};

inline std::vector<Eigen::Isometry3d> referenceFk(const Figure& figure,
                                                  const Eigen::Isometry3d& X_WR,
                                                  const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> X_WL;
  for (int i = 0; i < figure.linkCount(); ++i) {
    const int j = figure.jointIndex(i);
    const double qi = j < 0 ? 0.0 : q[static_cast<size_t>(j)];
    const Eigen::Isometry3d& X_WP = i == 0 ? X_WR : X_WL[static_cast<size_t>(figure.parent(i))];
    X_WL.push_back(X_WP * linkPlacement(figure.joint(i), qi));
  }
  return X_WL;
}

// Revolute and helical joints: the ones whose sines and cosines the loop evaluates in blocks.
inline int rotatingCount(const Figure& figure) {
  int count = 0;
  for (int i = 0; i < figure.linkCount(); ++i)
    count += jointTraits(figure.joint(i).type).rotates ? 1 : 0;
  return count;
}

inline void expectMatchesDefinition(const Figure& figure, const Eigen::Isometry3d& X_WR,
                                    const std::vector<double>& q, double tolerance) {
  std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()));
  for (auto& X : X_WL) X.matrix().setConstant(NAN);
  forwardKinematics(figure, X_WR, q, X_WL);
  const auto expected = referenceFk(figure, X_WR, q);
  for (size_t i = 0; i < X_WL.size(); ++i) {
    SCOPED_TRACE(::testing::Message() << "link " << i << " of " << X_WL.size() << " ("
                                      << rotatingCount(figure) << " rotating)");
    ASSERT_TRUE(matricesNear(X_WL[i].matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1), 0.0));
    ASSERT_TRUE(posesNear(X_WL[i], expected[i], tolerance));
  }
}

}  // namespace articula::kinematics::test
