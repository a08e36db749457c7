#pragma once
// Denavit-Hartenberg rows and paired joint coordinates, converted into the canonical joint form of
// figure.hpp. Lengths in metres, angles in radians. The row's theta (revolute) or d (prismatic) is
// the constant part of the joint coordinate: the joint variable q is added to it, and so is offset.
#include "kinematics/figure.hpp"

namespace articula::kinematics {

struct DhRow {
  double a = 0.0;
  double alpha = 0.0;
  double d = 0.0;
  double theta = 0.0;
};

// Craig's modified (proximal) convention, as in the lecture:
//   X_PL(q) = Rx(alpha_{i-1}) Tx(a_{i-1}) Tz(d_i) Rz(theta_i)
// with row = (a_{i-1}, alpha_{i-1}, d_i, theta_i). type must be Revolute or Prismatic.
JointPlacement modifiedDh(const DhRow& row, JointType type, double offset = 0.0);

// The standard (distal) convention of Universal Robots and Spong:
//   X_PL(q) = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
JointPlacement standardDh(const DhRow& row, JointType type, double offset = 0.0);

// The lecture's paired joint coordinates:
//   X_PL(q) = [BF_p T OF_p] [OF_p T IF_c](q) inverse([BF_c T IF_c])
// X_PO: the parent's outer frame in the parent's body frame; X_CI: the child's inner frame in the
// child's body frame; axis: the unit joint axis u, in the outer frame.
JointPlacement pairedJoint(const Eigen::Isometry3d& X_PO, const Eigen::Isometry3d& X_CI,
                           const Eigen::Vector3d& axis, JointType type, double offset = 0.0);

}  // namespace articula::kinematics
