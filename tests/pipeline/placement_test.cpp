// The pipeline's pure geometry, no GL context: where --show-frames draws the joint axes, and
// where `articula preview` stands a mesh on its turntable.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

#include "geometry/mesh.hpp"
#include "kinematics/figure.hpp"
#include "pipeline/renderer_setup.hpp"
#include "pipeline/turntable.hpp"

namespace articula::pipeline {
namespace {

TEST(JointAxes, AreTheJointFramesAxisSeenFromTheLinkItMoves) {
  std::vector<kinematics::LinkSpec> specs(3);
  specs[0].name = "base";
  specs[1].name = "arm";
  specs[1].parent = 0;
  specs[1].joint.type = kinematics::JointType::Revolute;
  specs[1].joint.axis = Eigen::Vector3d::UnitY();
  specs[1].joint.X_JL = Eigen::Isometry3d(Eigen::Translation3d(0, 0, -0.5));  // the link 0.5 below its joint
  specs[2].name = "tool";
  specs[2].parent = 1;  // fixed: no axis
  const kinematics::Figure figure(specs);

  const std::vector<render::JointAxis> axes = jointAxes(figure);
  ASSERT_EQ(axes.size(), 1u);
  EXPECT_EQ(axes[0].link, 1);
  EXPECT_TRUE(axes[0].p_LJ.isApprox(Eigen::Vector3d(0, 0, 0.5))) << axes[0].p_LJ.transpose();
  EXPECT_TRUE(axes[0].axis_L.isApprox(Eigen::Vector3d::UnitY())) << axes[0].axis_L.transpose();
}

// A triad is a fraction of its link's size (the farther of its children and its meshes' box), at
// most a fifth of the stage's radius; a bare frame takes its parent's.
TEST(FrameLengths, FollowTheLinksSize) {
  // A revolute joint d along x and z from its parent's origin.
  const auto joint = [](double x, double z) {
    kinematics::Joint j;
    j.type = kinematics::JointType::Revolute;
    j.X_PJ = Eigen::Isometry3d(Eigen::Translation3d(x, 0, z));
    return j;
  };
  const kinematics::Figure figure({{"base", -1, {}, std::nullopt},
                                   {"arm", 0, joint(0, 0.1), std::nullopt},    // 0.1 above the base
                                   {"hand", 1, joint(0.6, 0), std::nullopt},   // 0.6 along the arm
                                   {"tool", 2, {}, std::nullopt}});            // fixed, bare, at the hand
  Stage stage;
  stage.meshes.push_back(geometry::makeBox(Eigen::Vector3d(0.1, 0.1, 0.2)));
  render::Instance onHand;
  onHand.mesh = 0;
  onHand.attachment.link = 2;
  onHand.attachment.X_LM = Eigen::Affine3d(Eigen::Translation3d(0, 0, 0.05)) * Eigen::Scaling(0.5);  // 0.1 tall
  stage.instances.push_back(onHand);
  stage.bounds.extend(Eigen::Vector3d(-2, -2, 0));
  stage.bounds.extend(Eigen::Vector3d(2, 2, 2));  // radius 3: the cap (0.6) does not bind

  const std::vector<double> lengths = frameLengths(figure, stage);
  ASSERT_EQ(lengths.size(), 4u);
  EXPECT_NEAR(lengths[0], kFrameFraction * 0.1, 1e-12);  // its child 0.1 away
  EXPECT_NEAR(lengths[1], kFrameFraction * 0.6, 1e-12);
  EXPECT_NEAR(lengths[2], kFrameFraction * 0.1, 1e-7);  // its mesh's largest side (float)
  EXPECT_NEAR(lengths[3], lengths[2], 1e-12);            // bare: its parent's

  stage.bounds = {};
  stage.bounds.extend(Eigen::Vector3d(0, 0, 0));
  stage.bounds.extend(Eigen::Vector3d(0.3, 0.4, 0));  // radius 0.25: at most 0.05 long
  EXPECT_NEAR(frameLengths(figure, stage)[1], 0.05, 1e-12);
}

TEST(Turntable, StandsAMeshOnTheAxisScaledToOneMetre) {
  const Turntable t = placeOnTurntable(geometry::makeBox(Eigen::Vector3d(2, 1, 4)));
  EXPECT_EQ(t.triangles, 12u);
  EXPECT_TRUE(t.size.isApprox(Eigen::Vector3d(2, 1, 4)));
  const geometry::Bounds placed = geometry::bounds(geometry::makeBox(Eigen::Vector3d(2, 1, 4)));
  const Eigen::Vector3d low = t.X_LM * placed.min, high = t.X_LM * placed.max;
  EXPECT_NEAR(low.z(), 0, 1e-12);   // on the ground
  EXPECT_NEAR(high.z(), 1, 1e-12);  // the largest side is 1 m
  EXPECT_NEAR(low.x() + high.x(), 0, 1e-12);  // centred on the axis
  EXPECT_NEAR(low.y() + high.y(), 0, 1e-12);
  // Any turn about z stays inside the bounds: their half-width is the placed box's half-diagonal.
  EXPECT_NEAR(t.bounds.max.x(), 0.5 * std::hypot(0.5, 0.25), 1e-12);
  EXPECT_NEAR(t.bounds.max.z(), 1, 1e-12);
}

TEST(Turntable, AnEmptyMeshGetsAUnitCube) {
  const Turntable t = placeOnTurntable(geometry::Mesh{});
  EXPECT_EQ(t.triangles, 0u);
  EXPECT_TRUE(t.size.isZero());
  EXPECT_TRUE(t.bounds.size().isApprox(Eigen::Vector3d(1, 1, 1)));
}

}  // namespace
}  // namespace articula::pipeline
