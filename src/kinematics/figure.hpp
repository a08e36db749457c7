#pragma once
// A validated articulated figure in the canonical joint form, and forward kinematics over it.
//
// Every link L except the root has one joint to its parent P. Whatever way the scene described it
// (paired joint coordinates, modified DH, standard DH), the joint is stored as
//     X_PL(q) = X_PJ * M(q) * X_JL
// where X_PJ is the fixed pose of the joint frame J in the parent's body frame, M(q) the joint's
// motion in J (a rotation by q + offset about the unit axis, a translation by q + offset along it,
// or the identity for a fixed joint), and X_JL the fixed pose of the link's body frame in J.
// Units: metres and radians inside, always.
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace articula::kinematics {

enum class JointType { Fixed, Revolute, Prismatic };

struct JointLimits {
  double lower = 0.0;  // joint units: rad or m
  double upper = 0.0;
};

// The canonical joint of one link: see the file comment.
struct JointPlacement {
  JointType type = JointType::Fixed;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in J
  double offset = 0.0;  // added to the joint variable before the motion is applied
  Eigen::Isometry3d X_JL = Eigen::Isometry3d::Identity();
};

// One link as handed to the Figure builder.
struct LinkSpec {
  std::string name;
  int parent = -1;  // index into the spec list; -1 only for the root (the first link)
  JointPlacement joint;
  std::optional<JointLimits> limits;
};

// Immutable figure: flat arrays in parent-before-child order (the order of the specs, which the
// constructor checks). Joint variables are numbered in declaration order over the non-fixed links.
class Figure {
 public:
  Figure() = default;
  // Precondition (checked, throws std::invalid_argument: the scene loader validates first):
  // specs non-empty, specs[0].parent == -1, every other parent in [0, i), unique names, unit axes.
  explicit Figure(std::vector<LinkSpec> specs);

  int linkCount() const { return static_cast<int>(names_.size()); }
  int dof() const { return dof_; }
  const std::string& name(int link) const { return names_[static_cast<size_t>(link)]; }
  int parent(int link) const { return parents_[static_cast<size_t>(link)]; }
  // Index of this link's joint variable in q, or -1 for the root and fixed joints.
  int jointIndex(int link) const { return jointIndex_[static_cast<size_t>(link)]; }
  // The link whose joint drives variable j.
  int linkOfJoint(int j) const { return jointLink_[static_cast<size_t>(j)]; }
  const JointPlacement& joint(int link) const { return joints_[static_cast<size_t>(link)]; }
  const std::optional<JointLimits>& limits(int link) const { return limits_[static_cast<size_t>(link)]; }
  // -1 when absent.
  int findLink(std::string_view name) const;

 private:
  std::vector<std::string> names_;
  std::vector<int> parents_;
  std::vector<int> jointIndex_;
  std::vector<int> jointLink_;
  std::vector<JointPlacement> joints_;
  std::vector<std::optional<JointLimits>> limits_;
  int dof_ = 0;
};

// The joint's motion M(q) for one joint variable value (q + offset is applied inside).
Eigen::Isometry3d jointMotion(const JointPlacement& joint, double q);

// Forward kinematics: the world pose of every link's body frame.
// X_WR is the root link's placement in the world; q holds figure.dof() joint variables;
// X_WL must hold figure.linkCount() entries and is overwritten. Allocates nothing.
void forwardKinematics(const Figure& figure, const Eigen::Isometry3d& X_WR,
                       std::span<const double> q, std::span<Eigen::Isometry3d> X_WL);

}  // namespace articula::kinematics
