#pragma once
// The lecture's end-effector state vector s = (px, py, pz, psi_x, theta_y, phi_z), where
//   X = T(p) Rz(phi_z) Ry(theta_y) Rx(psi_x).
// The lecture calls psi "yaw", theta "pitch" and phi "roll" (the reverse of the aerospace habit),
// hence names by symbol and axis.
#include <Eigen/Geometry>
#include <array>

namespace articula::kinematics {

struct StateVector {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();  // metres, in the frame X is expressed in
  double psi_x = 0.0;                           // about x, rad, in [-pi, pi]; 0 at gimbal lock
  double theta_y = 0.0;                         // about y, rad, in [-pi/2, pi/2]
  double phi_z = 0.0;                           // about z, rad, in [-pi, pi]
};

// Gimbal lock test: cos(theta_y), measured as sqrt(m11^2 + m21^2), at or below this counts as
// |theta_y| = pi/2. Small enough that treating such a matrix as exactly locked moves no entry by
// more than about this much, large enough to catch the rounding noise of a chain of products.
inline constexpr double kGimbalLockCosine = 1e-14;

// Extracts the state vector with atan2 (never a bare arctan of a ratio). X's rotation must be
// orthonormal with det +1.
// Away from gimbal lock, psi_x = atan2(m32, m33); phi_z and theta_y come from R Rx(psi_x)^T =
// Rz(phi_z) Ry(theta_y), whose entries stay well conditioned near gimbal lock (theta_y is the
// lecture's atan2(-m31, m32 sin psi + m33 cos psi)), so fromStateVector(stateVector(X))
// reproduces X to rounding for every rotation, near-degenerate ones included.
// At gimbal lock (|theta_y| = pi/2, where only phi_z -+ psi_x is defined) psi_x is set to 0 and
// phi_z carries the whole rotation about the vertical, so rpyRotation(s) still reproduces the
// matrix.
StateVector stateVector(const Eigen::Isometry3d& X);

// Rz(phi_z) Ry(theta_y) Rx(psi_x), written out as the lecture's product matrix.
Eigen::Matrix3d rpyRotation(double psi_x, double theta_y, double phi_z);
// T(s.p) Rz(s.phi_z) Ry(s.theta_y) Rx(s.psi_x).
Eigen::Isometry3d fromStateVector(const StateVector& s);

}  // namespace articula::kinematics
