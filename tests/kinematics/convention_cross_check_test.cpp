// One spatial RRPR mechanism written three ways (modified DH, standard DH, paired joint
// coordinates) gives the same poses.
//
// The three descriptions put the links' body frames in different places, so only frames that are
// physically the same may be compared:
// - Modified DH frame i lies on joint i's axis; standard DH frame i on joint i+1's axis. Both are
//   rigidly attached to link i and share the x axis (the common normal from joint i to i+1), so
//   X_W(std_i) = X_W(mod_i) * Tx(a_i) Rx(alpha_i), where (a_i, alpha_i) is modified row i+1's pair.
//   Rx and Tx commute, so this is also the first half of modified row i+1.
// - The paired description uses body frames of its own, BF_i = mod_i * C_i (C_i arbitrary, chosen
//   below), outer frames at joint i+1 tilted by an arbitrary G_{i+1} so that the joint axes are
//   not z, and inner frames that coincide with the outer ones at q = 0:
//     X_PO = C_{i-1}^-1 Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i) G_i,  X_CI = C_i^-1 G_i,  u = G_i^T z,
//   so that X_PO R(q, u) X_CI^-1 = C_{i-1}^-1 Rx Tx Tz Rz(q) C_i, since G R(q, G^T z) G^T = Rz(q).
// - A tool link (the flange, fixed to link 4) is the same physical frame in all three: std frame 4
//   = mod_4 * Tx(a_4) Rx(alpha_4), the tool row of the modified chain, and the paired tool's outer
//   frame.
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "kinematics/dh.hpp"
#include "kinematics/figure.hpp"
#include "support/eigen_compare.hpp"
#include "support/robots.hpp"

namespace articula::kinematics::test {
namespace {

using namespace articula::test;  // the helpers of tests/support/

constexpr double kTolerance = 1e-12;

// Modified rows (a_{i-1}, alpha_{i-1}, d_i, theta_i) of joints 1..4, then the tool's (a_4,
// alpha_4). a_0 = alpha_0 = 0, so standard frame 0 and modified frame 0 coincide.
const std::vector<TableRow> kModified{
    {0.0, 0.0, 0.3, 0.0, JointType::Revolute},
    {0.1, deg(-90), 0.05, 0.0, JointType::Revolute},
    {0.4, deg(90), 0.0, deg(30), JointType::Prismatic},
    {0.05, deg(-60), 0.2, 0.0, JointType::Revolute},
};
constexpr double kToolA = 0.07, kToolAlpha = deg(90);

// (a_i, alpha_i) of each link i = 1..4: modified row i+1's, the tool's for link 4.
std::pair<double, double> distalPair(size_t i) {
  if (i == kModified.size()) return {kToolA, kToolAlpha};
  return {kModified[i].a, kModified[i].alpha};
}

Eigen::Isometry3d rotX(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()));
}
Eigen::Isometry3d rotZ(double angle) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
}
Eigen::Isometry3d transX(double a) {
  return Eigen::Isometry3d(Eigen::Translation3d(a, 0.0, 0.0));
}
Eigen::Isometry3d transZ(double d) {
  return Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, d));
}

Figure modifiedFigure() {
  std::vector<LinkSpec> specs{{"base", -1, {}, std::nullopt}};
  for (size_t i = 0; i < kModified.size(); ++i) {
    const TableRow& r = kModified[i];
    specs.push_back({"link" + std::to_string(i + 1), static_cast<int>(i),
                     modifiedDh({r.a, r.alpha, r.d, r.theta}, r.type), std::nullopt});
  }
  Joint tool;
  tool.X_PJ = rotX(kToolAlpha) * transX(kToolA);
  specs.push_back({"tool", 4, tool, std::nullopt});
  return Figure(std::move(specs));
}

Figure standardFigure() {
  std::vector<LinkSpec> specs{{"base", -1, {}, std::nullopt}};
  for (size_t i = 0; i < kModified.size(); ++i) {
    const TableRow& r = kModified[i];
    const auto [a, alpha] = distalPair(i + 1);
    specs.push_back({"link" + std::to_string(i + 1), static_cast<int>(i),
                     standardDh({a, alpha, r.d, r.theta}, r.type), std::nullopt});
  }
  specs.push_back({"tool", 4, Joint{}, std::nullopt});
  return Figure(std::move(specs));
}

// C_i: where the paired description puts link i's body frame, relative to modified frame i.
Eigen::Isometry3d bodyOffset(size_t i) {
  Eigen::Isometry3d C =
      Eigen::Isometry3d(Eigen::Translation3d(0.02 * double(i), -0.03, 0.01 * double(i) + 0.05));
  C.rotate(Eigen::AngleAxisd(0.3 + 0.2 * double(i), Eigen::Vector3d(1.0, -2.0, 0.5).normalized()));
  return C;
}

// G_i: tilts joint i's outer and inner frames so that its axis u = G_i^T z is a general vector.
Eigen::Isometry3d jointTilt(size_t i) {
  return Eigen::Isometry3d(
      Eigen::AngleAxisd(0.7 * double(i), Eigen::Vector3d(0.3, 1.0, -0.4).normalized()));
}

Figure pairedFigure() {
  std::vector<LinkSpec> specs;
  Joint mount;
  mount.X_PJ = bodyOffset(0);  // BF_0 = frame 0 * C_0, placed through the root's fixed mount
  specs.push_back({"base", -1, mount, std::nullopt});
  for (size_t i = 1; i <= kModified.size(); ++i) {
    const TableRow& r = kModified[i - 1];
    const Eigen::Isometry3d G = jointTilt(i);
    const Eigen::Vector3d u = G.linear().transpose() * Eigen::Vector3d::UnitZ();
    // The row's constant goes where it is constant: theta into the outer frame of a prismatic
    // joint, d into the outer frame of a revolute one; the other becomes the joint's offset.
    const Eigen::Isometry3d X_PO = bodyOffset(i - 1).inverse() * rotX(r.alpha) * transX(r.a) *
                                   (r.type == JointType::Revolute ? transZ(r.d) : rotZ(r.theta)) *
                                   G;
    const Eigen::Isometry3d X_CI = bodyOffset(i).inverse() * G;
    const double offset = r.type == JointType::Revolute ? r.theta : r.d;
    specs.push_back({"link" + std::to_string(i), static_cast<int>(i - 1),
                     pairedJoint(X_PO, X_CI, u, r.type, offset), std::nullopt});
  }
  const Eigen::Isometry3d toolOuter = bodyOffset(4).inverse() * rotX(kToolAlpha) * transX(kToolA);
  specs.push_back({"tool", 4,
                   pairedJoint(toolOuter, Eigen::Isometry3d::Identity(), Eigen::Vector3d::UnitZ(),
                               JointType::Fixed),
                   std::nullopt});
  return Figure(std::move(specs));
}

std::vector<Eigen::Isometry3d> solve(const Figure& figure, const std::vector<double>& q,
                                     const Eigen::Isometry3d& X_WR) {
  std::vector<Eigen::Isometry3d> X_WL(static_cast<size_t>(figure.linkCount()));
  forwardKinematics(figure, X_WR, q, X_WL);
  return X_WL;
}

void expectSamePoses(const std::vector<double>& q, const Eigen::Isometry3d& X_WR) {
  const auto mod = solve(modifiedFigure(), q, X_WR);
  const auto standard = solve(standardFigure(), q, X_WR);
  const auto paired = solve(pairedFigure(), q, X_WR);
  ASSERT_EQ(mod.size(), 6u);
  ASSERT_EQ(standard.size(), 6u);
  ASSERT_EQ(paired.size(), 6u);
  // The flange is one physical frame: all three must agree on it exactly.
  EXPECT_TRUE(posesNear(standard[5], mod[5], kTolerance)) << "tool, standard vs modified";
  EXPECT_TRUE(posesNear(paired[5], mod[5], kTolerance)) << "tool, paired vs modified";
  // Link frames: the constant offsets of the file comment.
  for (size_t i = 0; i <= 4; ++i) {
    const auto [a, alpha] = i == 0 ? std::pair{0.0, 0.0} : distalPair(i);
    EXPECT_TRUE(posesNear(standard[i], mod[i] * transX(a) * rotX(alpha), kTolerance))
        << "link " << i;
    EXPECT_TRUE(posesNear(paired[i], mod[i] * bodyOffset(i), kTolerance)) << "link " << i;
  }
  // And the modified chain is the plain product of the lecture's matrices.
  std::vector<TableRow> rows = kModified;
  rows.push_back({kToolA, kToolAlpha, 0.0, 0.0, JointType::Revolute});
  std::vector<double> qTool = q;
  qTool.push_back(0.0);
  EXPECT_TRUE(matricesNear(mod[5].matrix(),
                           X_WR.matrix() * referenceEndPose(rows, Convention::Modified, qTool),
                           kTolerance));
}

TEST(ConventionCrossCheck, ZeroConfiguration) {
  expectSamePoses({0.0, 0.0, 0.0, 0.0}, Eigen::Isometry3d::Identity());
}

TEST(ConventionCrossCheck, SeededRandomConfigurations) {
  std::mt19937_64 random(20240531);
  std::uniform_real_distribution<double> angle(-deg(180), deg(180));
  std::uniform_real_distribution<double> slide(-0.2, 0.6);
  for (int trial = 0; trial < 100; ++trial) {
    // Braced lists: their elements are drawn in order, unlike a function's arguments.
    const std::array<double, 3> p{slide(random), slide(random), slide(random)};
    const std::array<double, 3> w{angle(random), angle(random), angle(random)};
    Eigen::Isometry3d X_WR(Eigen::Translation3d(p[0], p[1], p[2]));
    X_WR.rotate(Eigen::AngleAxisd(w[0], Eigen::Vector3d(w[1], 1.0, w[2]).normalized()));
    SCOPED_TRACE(trial);
    expectSamePoses({angle(random), angle(random), slide(random), angle(random)}, X_WR);
  }
}

}  // namespace
}  // namespace articula::kinematics::test
