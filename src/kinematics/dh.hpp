#pragma once
// Denavit-Hartenberg rows and paired joint coordinates, converted into the canonical joint form of
// figure.hpp. Lengths in metres, angles in radians. The row's theta (revolute) or d (prismatic) is
// the constant part of the joint coordinate: the joint variable q is added to it, and so is offset.
//
// Helical joints are accepted: a screw about z is a DH row whose theta and d both follow the joint
// variable, theta_i += q + offset and d_i += pitch * (q + offset) (pitch in metres per radian).
// Rz and Tz commute with the screw, so the row stays one canonical joint about z of J; a refusal
// (as for Fixed) would only push the same arithmetic into every reader. Fixed rows are refused:
// a DH row describes a joint that moves.
//
// Frames: in both DH conventions the link's body frame is the DH frame i of the convention, and
// the parent's body frame is frame i-1, so a chain of rows composes as the textbook product
// 0T_N = 0T_1 1T_2 ... (N-1)T_N. The two conventions attach frame i to different joints (modified:
// on joint i's axis; standard: on joint i+1's axis), so the same robot's link frames differ
// between them; only frames that are physically the same (such as a flange) can be compared.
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
// with row = (a_{i-1}, alpha_{i-1}, d_i, theta_i), and theta_i += q + offset (revolute) or
// d_i += q + offset (prismatic) or both as above (helical). The result moves about / along z of J:
// revolute X_PJ = Rx Tx Tz(d), X_JL = I, offset' = theta + offset; prismatic
// X_PJ = Rx Tx Rz(theta), X_JL = I, offset' = d + offset (Tz and Rz commute); helical as revolute
// with Tz(d - pitch * theta), since the screw by theta + q + offset already moves pitch * theta.
// pitch is stored as given: Figure rejects a non-zero pitch on a joint that is not helical.
// Throws std::invalid_argument unless type is Revolute, Prismatic or Helical.
Joint modifiedDh(const DhRow& row, JointType type, double offset = 0.0, double pitch = 0.0);

// The standard (distal) convention of Universal Robots and Spong:
//   X_PL(q) = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)
// with row = (a_i, alpha_i, d_i, theta_i), and q + offset added as above. Revolute: X_PJ = I,
// X_JL = Tz(d) Tx Rx, offset' = theta + offset; prismatic: X_PJ = Rz(theta), X_JL = Tx Rx,
// offset' = d + offset; helical: as revolute with Tz(d - pitch * theta).
// Throws std::invalid_argument unless type is Revolute, Prismatic or Helical.
Joint standardDh(const DhRow& row, JointType type, double offset = 0.0, double pitch = 0.0);

// The lecture's paired joint coordinates:
//   X_PL(q) = [BF_p T OF_p] [OF_p T IF_c](q) inverse([BF_c T IF_c])
// X_PO: the parent's outer frame in the parent's body frame; X_CI: the child's inner frame in the
// child's body frame; axis: the joint axis u, in the outer frame (unit: Figure checks it). The
// joint motion is R(q + offset, u) (revolute), T((q + offset) u) (prismatic) or the screw of both
// with T(pitch (q + offset) u) (helical); a Fixed type gives X_PO * inverse(X_CI). So X_PJ = X_PO,
// J is the outer frame, and X_JL = inverse(X_CI).
Joint pairedJoint(const Eigen::Isometry3d& X_PO, const Eigen::Isometry3d& X_CI,
                  const Eigen::Vector3d& axis, JointType type, double offset = 0.0,
                  double pitch = 0.0);

}  // namespace articula::kinematics
