#pragma once
// The lecture's end-effector state vector s = (px, py, pz, psi_x, theta_y, phi_z), where
//   X = T(p) Rz(phi_z) Ry(theta_y) Rx(psi_x).
#include <Eigen/Geometry>
#include <array>

namespace articula::kinematics {

struct StateVector {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  double psi_x = 0.0;    // about x, rad
  double theta_y = 0.0;  // about y, rad, in [-pi/2, pi/2]
  double phi_z = 0.0;    // about z, rad
};

// Extracts the state vector with atan2 (never a bare arctan of a ratio). At gimbal lock
// (|theta_y| = pi/2, where only phi_z -+ psi_x is defined) psi_x is set to 0 and phi_z carries the
// whole rotation about the vertical, so rpyRotation(s) still reproduces the matrix.
StateVector stateVector(const Eigen::Isometry3d& X);

// Rz(phi_z) Ry(theta_y) Rx(psi_x).
Eigen::Matrix3d rpyRotation(double psi_x, double theta_y, double phi_z);
Eigen::Isometry3d fromStateVector(const StateVector& s);

}  // namespace articula::kinematics
