#pragma once
// Seeded random figures for the forward kinematics tests that compare the fast loop with its
// definition: the tree skeleton, the random numbers and the reference FK they share. Each test
// says which placements and axes it draws (the shapes the loop special-cases), by overriding
// placement() and axis(); the same seed always gives the same figures.
#include <Eigen/Geometry>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "kinematics/figure.hpp"

namespace articula::test {

class RandomFigureGenerator {
 public:
  // A tree's joints are fixed with odds 1 in `jointKindOdds`, prismatic with the same odds, else
  // revolute; a link branches back to any earlier link with odds 1 in `branchOdds`, else continues
  // the chain from the previous one.
  struct TreeOdds {
    int jointKindOdds;
    int branchOdds;
  };

  RandomFigureGenerator(std::uint64_t seed, TreeOdds odds) : random_(seed), odds_(odds) {}
  virtual ~RandomFigureGenerator() = default;

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random_);
  }
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }

  // A joint placement (X_PJ or X_JL) and a unit joint axis.
  virtual Eigen::Isometry3d placement() = 0;
  virtual Eigen::Vector3d axis() = 0;

  // `links` link specs: "root" mounted at a random placement, then "link1".."linkN-1", each with a
  // random joint (type, X_PJ, axis, offset in [-1, 1], X_JL) and parent as the odds say.
  std::vector<kinematics::LinkSpec> specs(int links) {
    std::vector<kinematics::LinkSpec> specs;
    kinematics::Joint mount;
    mount.X_PJ = placement();
    specs.push_back({"root", -1, mount, std::nullopt});
    for (int i = 1; i < links; ++i) {
      kinematics::Joint joint;
      const int kind = pick(odds_.jointKindOdds);
      joint.type = kind == 0   ? kinematics::JointType::Fixed
                   : kind == 1 ? kinematics::JointType::Prismatic
                               : kinematics::JointType::Revolute;
      joint.X_PJ = placement();
      joint.axis = axis();
      joint.offset = uniform(-1, 1);
      joint.X_JL = placement();
      const int parent = pick(odds_.branchOdds) == 0 ? pick(i) : i - 1;
      specs.push_back({"link" + std::to_string(i), parent, joint, std::nullopt});
    }
    return specs;
  }

  // One joint value in [-4, 4] per degree of freedom of `figure`.
  std::vector<double> configuration(const kinematics::Figure& figure) {
    std::vector<double> q;
    for (int j = 0; j < figure.dof(); ++j) q.push_back(uniform(-4, 4));
    return q;
  }

 protected:
  std::mt19937_64 random_;

 private:
  TreeOdds odds_;
};

// The definition X_WL = X_WP * linkPlacement(joint, q), one Isometry3d product at a time, with the
// root's parent at X_WR: the reference the fast loop is checked against.
inline std::vector<Eigen::Isometry3d> referenceFk(const kinematics::Figure& figure,
                                                  const Eigen::Isometry3d& X_WR,
                                                  const std::vector<double>& q) {
  std::vector<Eigen::Isometry3d> X_WL;
  for (int i = 0; i < figure.linkCount(); ++i) {
    const int j = figure.jointIndex(i);
    const double qi = j < 0 ? 0.0 : q[static_cast<size_t>(j)];
    const Eigen::Isometry3d& X_WP = i == 0 ? X_WR : X_WL[static_cast<size_t>(figure.parent(i))];
    X_WL.push_back(X_WP * kinematics::linkPlacement(figure.joint(i), qi));
  }
  return X_WL;
}

}  // namespace articula::test
