// forwardKinematics allocates nothing: every global operator new and delete of this test binary is
// replaced by a counting version (support/counting_allocator.hpp), and the count over many calls
// must be zero.
#include <gtest/gtest.h>

#include "kinematics/figure.hpp"
#include "support/counting_allocator.hpp"
#include "support/robots.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/

TEST(Allocation, TheCounterSeesAnAllocation) {
  // Guards the guard: a direct call of operator new cannot be elided the way a new-expression can.
  void* volatile sink = nullptr;
  EXPECT_EQ(allocationsDuring([&] { sink = ::operator new(64); }), 1);
  ::operator delete(sink);
}

TEST(Allocation, ForwardKinematicsAllocatesNothing) {
  // A DH arm (identity X_PJ, general X_JL) and a tree with general axes, prismatic and fixed
  // joints.
  const Figure ur5Figure = figureFromTable(ur5(), Convention::Standard);
  std::vector<LinkSpec> specs{{"root", -1, {}, std::nullopt}};
  for (int i = 1; i < 30; ++i) {
    Joint joint;
    joint.type = i % 5 == 0   ? JointType::Fixed
                 : i % 3 == 0 ? JointType::Prismatic
                              : JointType::Revolute;
    joint.X_PJ =
        Eigen::Translation3d(0.1, 0.0, 0.05) * Eigen::AngleAxisd(0.1 * i, Eigen::Vector3d::UnitY());
    joint.axis = Eigen::Vector3d(1.0, i % 2, 0.5).normalized();
    specs.push_back({"link" + std::to_string(i), i % 7 == 0 ? 0 : i - 1, joint, std::nullopt});
  }
  const Figure tree(std::move(specs));

  for (const Figure* figure : {&ur5Figure, &tree}) {
    std::vector<double> q(static_cast<size_t>(figure->dof()), 0.3);
    std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure->linkCount()));
    const long count = allocationsDuring([&] {
      for (int call = 0; call < 100; ++call) {
        q[0] += 1e-3;
        forwardKinematics(*figure, Eigen::Isometry3d::Identity(), q, X_WL);
      }
    });
    EXPECT_EQ(count, 0) << "allocations in 100 calls on a figure of " << figure->linkCount()
                        << " links";
  }
}

}  // namespace
}  // namespace articula::kinematics::test
