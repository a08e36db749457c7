#include "pipeline/readings.hpp"

namespace articula::pipeline {

Eigen::Isometry3d endEffectorPose(const scene::Scene& scene, std::span<const Eigen::Isometry3d> X_WL) {
  return X_WL[static_cast<std::size_t>(scene.endEffectorLink)] * scene.X_LT;
}

kinematics::StateVector endEffectorState(const scene::Scene& scene, std::span<const Eigen::Isometry3d> X_WL) {
  return kinematics::stateVector(endEffectorPose(scene, X_WL));
}

Eigen::Vector3d rootAnglesAt(const scene::Scene& scene, double t) {
  if (!scene.rootRotation) return Eigen::Vector3d::Zero();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = scene.rootRotation->sample(t).toRotationMatrix();
  const kinematics::StateVector sv = kinematics::stateVector(X);
  return {sv.psi_x, sv.theta_y, sv.phi_z};
}

}  // namespace articula::pipeline
