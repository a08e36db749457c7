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
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "kinematics/joint_type.hpp"

namespace articula::kinematics {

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

// How far from 1 the norm of a Revolute or Prismatic joint's axis may be before Figure rejects it
// (an axis typed with 7 digits passes; Figure renormalises what it accepts). The scene loader
// should reject with a located diagnostic first, with this same tolerance.
inline constexpr double kAxisUnitTolerance = 1e-6;

namespace detail {
// forwardKinematics' compiled form of one link, built once by the Figure constructor; not an
// interface. Every joint is rewritten to move about or along a coordinate axis of its joint frame:
// an axis +-x, +-y or +-z is kept (a minus sign flips the motion), any other axis u becomes z of
// the frame X_PJ * R_u, with R_u z = u and X_JL replaced by R_u^T * X_JL. Fixed joints are folded
// into X_PJ, and each fixed placement records its Shape (identity, pure translation, rotation about
// a coordinate axis) so that the loop can skip work.
struct FkStep {
  enum class Motion : std::uint8_t { None, Rotate, Translate };
  // Of a fixed placement [R | p]: R = I and p = 0; R = I; R a rotation about x, y or z (exactly:
  // the axis' row and column of R are those of I, and the other two columns are (c, s) and
  // (-s, c)); anything else.
  enum class Shape : std::uint8_t { Identity, Translation, AboutX, AboutY, AboutZ, General };
  // Revolute links of these shapes have their own code in the loop (standard DH rows with and
  // without a twist, modified DH rows, paired joints about a coordinate axis); Other is the
  // general path, stage by stage.
  enum class Kind : std::uint8_t {
    Other,
    RotateZ_Translation,  // X_PJ Identity, about z, X_JL Translation
    RotateZ_AboutX,  // X_PJ Identity, about z, X_JL AboutX
    AboutX_RotateZ,  // X_PJ AboutX, about z, X_JL Identity
    Translation_RotateX_Translation,  // X_PJ and X_JL Translation, about x, y or z
    Translation_RotateY_Translation,
    Translation_RotateZ_Translation,
  };
  double sign = 1.0;  // the motion is by sign * (q + offset)
  double offset = 0.0;
  int parent = -1;
  int q = -1;  // index into the joint variables, -1 for Motion::None
  // Where X_PJ and X_JL start in the figure's FkPacket pool, in the layout figure.cpp's
  // packPlacement writes for their shape (nothing for the identity).
  std::uint32_t X_PJ = 0;
  std::uint32_t X_JL = 0;
  Motion motion = Motion::None;
  std::uint8_t axis = 2;  // 0, 1, 2: about / along x, y, z of J
  Shape shapePJ = Shape::Identity;
  Shape shapeJL = Shape::Identity;
  Kind kind = Kind::Other;
};

// Two doubles that the loop reads with one aligned 16-byte load.
struct FkPacket {
  alignas(16) std::array<double, 2> lanes{};
};

// Two revolute joints' angles, sign * (q[joint] + offset) lane by lane (FkStep's sign, offset and
// q), whose sines and cosines forwardKinematics evaluates together, ahead of the links that use
// them. A figure's revolute joints are paired in link order; an odd one out is paired with a dummy
// (sign 0, offset 0, joint 0).
struct FkAnglePair {
  FkPacket sign;
  FkPacket offset;
  std::array<int, 2> joint{};
};
}  // namespace detail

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
  // parent in [0, i), unique names, unit axes on Revolute and Prismatic joints (within
  // kAxisUnitTolerance; the stored axis is renormalised), finite placements, axes and offsets,
  // limits with lower <= upper.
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
  friend void forwardKinematics(const Figure& figure, const Eigen::Isometry3d& X_WR,
                                std::span<const double> q, std::span<Eigen::Isometry3d> X_WL);

  std::vector<std::string> names_;
  std::vector<int> parents_;
  std::vector<int> jointIndex_;
  std::vector<int> jointLink_;
  std::vector<JointPlacement> joints_;
  std::vector<std::optional<JointLimits>> limits_;
  std::vector<detail::FkStep> steps_;  // what forwardKinematics runs
  std::vector<detail::FkPacket> packets_;  // the steps' placements
  std::vector<detail::FkAnglePair> anglePairs_;  // the angles it takes sin and cos of
  int dof_ = 0;
};

// The joint's motion M(q) for one joint variable value (q + offset is applied inside).
Eigen::Isometry3d jointMotion(const JointPlacement& joint, double q);

// The link's pose in its parent's body frame, X_PL(q) = X_PJ * M(q) * X_JL (q + offset inside).
// A plain reference for tests and tools; forwardKinematics does not call it.
Eigen::Isometry3d linkPlacement(const JointPlacement& joint, double q);

// Forward kinematics: the world pose of every link's body frame, X_WL[i] = X_WP * X_PL(q).
// X_WR is the base's placement in the world (the root link's pose for an identity mount, see
// Figure); q holds figure.dof() joint variables; X_WL must hold figure.linkCount() entries and is
// overwritten (X_WR may alias X_WL[0]). Allocates nothing.
// Throws std::invalid_argument when q or X_WL has the wrong size.
void forwardKinematics(const Figure& figure, const Eigen::Isometry3d& X_WR,
                       std::span<const double> q, std::span<Eigen::Isometry3d> X_WL);

}  // namespace articula::kinematics
