// The URDF reader against the reference parser: urdfdom (what ROS and pinocchio use) parses each
// URDF, this file composes its transforms with Eigen (origin xyz, the origin's rotation as urdfdom
// makes it from rpy, the axis normalised, R(q, axis) or T(q axis), mimic q = m q_src + offset), and
// articula's forward kinematics of the same file, loaded by scene::loadScene, must give every link
// within 1e-12 at seeded random joint vectors inside the limits.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "kinematics/figure.hpp"
#include "scene/scene.hpp"
#include "support/bad_corpus.hpp"
#include "support/eigen_compare.hpp"

namespace articula::scene {
namespace {

namespace fs = std::filesystem;

fs::path robots() { return test::source() / "tests/data/robots"; }

struct Reference {
  urdf::ModelInterfaceSharedPtr model;

  explicit Reference(const fs::path& file) : model(urdf::parseURDFFile(file.string())) {}

  // Every joint's value: independent ones from `independent`, mimics from what they follow.
  double value(const std::string& joint, const std::map<std::string, double>& independent) const {
    const urdf::JointConstSharedPtr j = model->getJoint(joint);
    if (j->mimic) return j->mimic->multiplier * value(j->mimic->joint_name, independent) + j->mimic->offset;
    const auto it = independent.find(joint);
    return it == independent.end() ? 0.0 : it->second;
  }

  Eigen::Isometry3d pose(const urdf::Pose& p) const {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
    X.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
    return X;
  }

  // X_WL of the link: the root at the identity, each joint T(xyz) R(rpy) M(q).
  Eigen::Isometry3d linkPose(const std::string& link, const std::map<std::string, double>& independent) const {
    const urdf::LinkConstSharedPtr l = model->getLink(link);
    if (!l->parent_joint) return Eigen::Isometry3d::Identity();
    const urdf::Joint& j = *l->parent_joint;
    const Eigen::Vector3d axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
    const double q = value(j.name, independent);
    Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
    switch (j.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS: M.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix(); break;
      case urdf::Joint::PRISMATIC: M.translation() = q * axis; break;
      default: break;
    }
    return linkPose(j.parent_link_name, independent) * pose(j.parent_to_joint_origin_transform) * M;
  }
};

void checkAgainstReference(const fs::path& file, int expectedLinks, int expectedDof) {
  SCOPED_TRACE(file.string());
  const Reference reference(file);
  ASSERT_TRUE(reference.model) << "urdfdom cannot parse " << file;
  const Scene scene = loadScene(file, {.allowedPaths = {}, .packagePaths = {robots()},
                                       .geometry = UrdfGeometry::Collision});
  const kinematics::Figure& figure = scene.figure;
  ASSERT_EQ(figure.linkCount(), static_cast<int>(reference.model->links_.size()));
  EXPECT_EQ(figure.linkCount(), expectedLinks);
  EXPECT_EQ(figure.dof(), expectedDof);

  std::mt19937 random(13);
  for (int trial = 0; trial < 50; ++trial) {
    std::map<std::string, double> independent;
    std::vector<double> q(static_cast<std::size_t>(figure.dof()), 0.0);
    for (const int j : figure.independentJoints()) {
      const urdf::JointConstSharedPtr joint = reference.model->getJoint(figure.jointName(j));
      ASSERT_TRUE(joint) << figure.jointName(j);
      double lower = -std::numbers::pi, upper = std::numbers::pi;
      if (joint->type != urdf::Joint::CONTINUOUS) {
        lower = joint->limits->lower;
        upper = joint->limits->upper;
      }
      const double v = std::uniform_real_distribution<double>(lower, upper)(random);
      independent[joint->name] = v;
      q[static_cast<std::size_t>(j)] = v;
    }
    kinematics::applyMimics(figure, q);
    std::vector<Eigen::Isometry3d> X_WL(static_cast<std::size_t>(figure.linkCount()));
    kinematics::forwardKinematics(figure, Eigen::Isometry3d::Identity(), q, X_WL);
    for (const auto& [name, link] : reference.model->links_) {
      const int index = figure.findLink(name);
      ASSERT_GE(index, 0) << name;
      EXPECT_TRUE(test::posesNear(X_WL[static_cast<std::size_t>(index)], reference.linkPose(name, independent), 1e-12))
          << "link " << name << ", trial " << trial;
    }
  }
}

TEST(UrdfForwardKinematics, Ur5MatchesTheReferenceParser) {
  checkAgainstReference(robots() / "ur_description/urdf/ur5.urdf", 11, 6);
}

TEST(UrdfForwardKinematics, PandaMatchesTheReferenceParser) {
  checkAgainstReference(robots() / "panda_description/urdf/panda.urdf", 12, 9);
}

TEST(UrdfForwardKinematics, TheLeggedFigureMatchesTheReferenceParser) {
  checkAgainstReference(test::source() / "tests/data/urdf/legged.urdf", 12, 10);
}

}  // namespace
}  // namespace articula::scene
