#include "kinematics/state_vector.hpp"

#include <cmath>

namespace articula::kinematics {

StateVector stateVector(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& m = X.linear();
  StateVector s;
  s.p = X.translation();

  // cos(theta_y) is the length of the first column's xy part. Below the threshold the matrix is
  // Rz(phi) Ry(+-pi/2) Rx(psi) up to rounding, where only phi -+ psi is defined: take psi = 0.
  const double cosTheta = std::hypot(m(0, 0), m(1, 0));
  s.psi_x = cosTheta > kGimbalLockCosine ? std::atan2(m(2, 1), m(2, 2)) : 0.0;

  // Both other angles come from the residual R Rx(psi)^T = Rz(phi) Ry(theta), whose middle column
  // is (-sin phi, cos phi, 0) and bottom row (-sin theta, 0, cos theta): entries of size one,
  // however small cos(theta_y) is. Reading phi from m21/m11 instead (both of size cos theta)
  // would lose all accuracy near gimbal lock.
  const double c = std::cos(s.psi_x);
  const double sn = std::sin(s.psi_x);
  const double r12 = c * m(0, 1) - sn * m(0, 2);
  const double r22 = c * m(1, 1) - sn * m(1, 2);
  const double r33 = sn * m(2, 1) + c * m(2, 2);  // the ERRATA's m32 sin(psi) + m33 cos(psi)
  s.phi_z = std::atan2(-r12, r22);
  // r33 is cos(theta_y) >= 0 up to rounding; the absolute value keeps theta_y in [-pi/2, pi/2]
  // when, at gimbal lock, rounding makes it a tiny negative number.
  s.theta_y = std::atan2(-m(2, 0), std::abs(r33));
  return s;
}

Eigen::Matrix3d rpyRotation(double psi_x, double theta_y, double phi_z) {
  const double cPsi = std::cos(psi_x), sPsi = std::sin(psi_x);
  const double cTheta = std::cos(theta_y), sTheta = std::sin(theta_y);
  const double cPhi = std::cos(phi_z), sPhi = std::sin(phi_z);
  Eigen::Matrix3d R;
  R << cPhi * cTheta, cPhi * sTheta * sPsi - sPhi * cPsi, cPhi * sTheta * cPsi + sPhi * sPsi,  //
      sPhi * cTheta, sPhi * sTheta * sPsi + cPhi * cPsi, sPhi * sTheta * cPsi - cPhi * sPsi,   //
      -sTheta, cTheta * sPsi, cTheta * cPsi;
  return R;
}

Eigen::Isometry3d fromStateVector(const StateVector& s) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = rpyRotation(s.psi_x, s.theta_y, s.phi_z);
  X.translation() = s.p;
  return X;
}

}  // namespace articula::kinematics
