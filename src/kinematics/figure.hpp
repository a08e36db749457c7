#pragma once
// A validated articulated figure in the canonical joint form, and forward kinematics over it.
//
// Every link L except the root has one joint to its parent P. Whatever way the scene described it
// (paired joint coordinates, modified DH, standard DH), the joint is stored as
//     X_PL(q) = X_PJ * M(q) * X_JL
// where X_PJ is the fixed pose of the joint frame J in the parent's body frame, M(q) the joint's
// motion in J, and X_JL the fixed pose of the link's body frame in J. With the unit axis u and
// s = q + offset, the motion is
//     revolute   R(s, u)                a rotation by s about u
//     prismatic  T(s u)                 a translation by s along u
//     helical    T(pitch s u) R(s, u)   a screw: both at once (they commute), pitch in m/rad
//     fixed      the identity
// Units: metres and radians inside, always.
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kinematics/detail/fk_program.hpp"
#include "kinematics/joint_type.hpp"

namespace articula::kinematics {

struct JointLimits {
  double lower = 0.0;  // joint units: rad or m
  double upper = 0.0;
};

// The canonical joint of one link: see the file comment.
struct Joint {
  JointType type = JointType::Fixed;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, in J
  double offset = 0.0;  // added to the joint variable before the motion is applied
  double pitch = 0.0;  // helical only: metres along the axis per radian about it
  Eigen::Isometry3d X_JL = Eigen::Isometry3d::Identity();
};

// A joint that follows another: its variable is multiplier * q_source + offset (URDF's <mimic>,
// a gripper's second finger). Its own entry in q is overwritten by applyMimics.
struct Mimic {
  int link = -1;  // the link whose joint is followed (index into the spec list)
  double multiplier = 1.0;
  double offset = 0.0;  // in the followed joint's variable's units: rad or m
};

// One link as handed to the Figure builder. (A constructor rather than an aggregate, so that the
// many {name, parent, joint, limits} lists need not spell the rarer trailing members.)
struct LinkSpec {
  LinkSpec() = default;
  LinkSpec(std::string linkName, int parentIndex, Joint linkJoint,
           std::optional<JointLimits> jointLimits, std::string ownJointName = {},
           std::optional<Mimic> follows = std::nullopt)
      : name(std::move(linkName)), parent(parentIndex), joint(linkJoint), limits(jointLimits),
        jointName(std::move(ownJointName)), mimic(follows) {}

  std::string name;
  int parent = -1;  // index into the spec list; -1 only for the root (the first link)
  Joint joint;
  std::optional<JointLimits> limits;
  // The joint's own name (URDF's <joint name>); empty: the joint is named by its link.
  std::string jointName;
  std::optional<Mimic> mimic;  // moving joints only
};

// How far from 1 the norm of a moving (not Fixed) joint's axis may be before Figure rejects it;
// Figure renormalises what it accepts. Loose enough for the 4-digit axes of published robot
// descriptions ([0, -0.7071, 0.7071] is 1 - 1.6e-5), tight enough to catch a typo. The scene
// readers reject with a located diagnostic first, with this same tolerance.
inline constexpr double kAxisUnitTolerance = 1e-3;

// Immutable figure: flat arrays in parent-before-child order (the order of the specs, which the
// constructor checks). Joint variables are numbered in declaration order over the non-fixed links.
//
// The root link (specs[0]) has no joint variable: its joint must be Fixed, and its fixed placement
// X_PJ * X_JL mounts it on the figure's base, so the root's world pose is X_WR * X_PJ * X_JL
// (X_WR itself for the default identity placements). A moving root is animated through X_WR.
class Figure {
 public:
  Figure() = default;
  // Precondition (checked, throws std::invalid_argument naming the link: the scene loader
  // validates first): specs non-empty, specs[0].parent == -1 and specs[0].joint Fixed, every other
  // parent in [0, i), unique link names, unique joint names (a joint without its own name is
  // named by its link), unit axes on moving joints (within kAxisUnitTolerance; the stored axis is
  // renormalised), finite placements, axes, offsets and pitches, a non-zero pitch only on a
  // Helical joint, limits with lower <= upper, mimics only on moving joints and following a
  // moving joint that is not itself a mimic, with the same kind of variable (angle or length),
  // finite multiplier and offset.
  explicit Figure(std::vector<LinkSpec> specs);

  int linkCount() const { return static_cast<int>(names_.size()); }
  int dof() const { return dof_; }
  const std::string& name(int link) const { return names_[static_cast<size_t>(link)]; }
  int parent(int link) const { return parents_[static_cast<size_t>(link)]; }
  // Index of this link's joint variable in q, or -1 for the root and fixed joints.
  int jointIndex(int link) const { return jointIndex_[static_cast<size_t>(link)]; }
  // The link whose joint drives variable j.
  int linkOfJoint(int j) const { return jointLink_[static_cast<size_t>(j)]; }
  const Joint& joint(int link) const { return joints_[static_cast<size_t>(link)]; }
  const std::optional<JointLimits>& limits(int link) const { return limits_[static_cast<size_t>(link)]; }
  // -1 when absent.
  int findLink(std::string_view name) const;
  // The name of joint variable j: the joint's own name, or its link's when it has none.
  const std::string& jointName(int j) const { return jointNames_[static_cast<size_t>(j)]; }
  // The joint variable with this joint name; -1 when absent.
  int findJoint(std::string_view name) const;
  // The mimic that drives joint variable j, with Mimic::link replaced by the followed joint
  // variable's index; nullopt for an independent joint.
  const std::optional<Mimic>& mimic(int j) const { return mimics_[static_cast<size_t>(j)]; }
  // The joint variables that are not mimics, in order: what a user or an animation sets.
  std::span<const int> independentJoints() const { return independent_; }

 private:
  friend void forwardKinematics(const Figure& figure, const Eigen::Isometry3d& X_WR,
                                std::span<const double> q, std::span<Eigen::Isometry3d> X_WL);

  std::vector<std::string> names_;
  std::vector<int> parents_;
  std::vector<int> jointIndex_;
  std::vector<int> jointLink_;
  std::vector<Joint> joints_;
  std::vector<std::optional<JointLimits>> limits_;
  std::vector<std::string> jointNames_;        // per joint variable
  std::vector<std::optional<Mimic>> mimics_;   // per joint variable; link = the followed variable
  std::vector<int> independent_;
  detail::FkProgram program_;  // what forwardKinematics runs
  int dof_ = 0;
};

// Sets every mimic joint's variable from the variable it follows (Figure::mimic); the others are
// left as they are. q must hold figure.dof() values. Allocates nothing.
void applyMimics(const Figure& figure, std::span<double> q);

// The joint's motion M(q) for one joint variable value (q + offset is applied inside).
Eigen::Isometry3d jointMotion(const Joint& joint, double q);

// The link's pose in its parent's body frame, X_PL(q) = X_PJ * M(q) * X_JL (q + offset inside).
// A plain reference for tests and tools; forwardKinematics does not call it.
Eigen::Isometry3d linkPlacement(const Joint& joint, double q);

// Forward kinematics: the world pose of every link's body frame, X_WL[i] = X_WP * X_PL(q).
// X_WR is the base's placement in the world (the root link's pose for an identity mount, see
// Figure); q holds figure.dof() joint variables; X_WL must hold figure.linkCount() entries and is
// overwritten (X_WR may alias X_WL[0]). Allocates nothing.
// Throws std::invalid_argument when q or X_WL has the wrong size.
void forwardKinematics(const Figure& figure, const Eigen::Isometry3d& X_WR,
                       std::span<const double> q, std::span<Eigen::Isometry3d> X_WL);

}  // namespace articula::kinematics
