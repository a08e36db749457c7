#pragma once
// What the `pose` and `curves` commands read off a scene besides the link poses: the end
// effector's pose and state vector, and the root's rotation as the state vector's angles.
#include <Eigen/Geometry>
#include <span>

#include "kinematics/state_vector.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// X_WE: the tool frame on the end-effector link in the world, for the link poses X_WL (one per
// link, as poseAt gives them).
Eigen::Isometry3d endEffectorPose(const scene::Scene& scene, std::span<const Eigen::Isometry3d> X_WL);

// The end effector's state vector at those link poses: the position of X_WE and its angles
// psi_x, theta_y, phi_z (kinematics::stateVector).
kinematics::StateVector endEffectorState(const scene::Scene& scene, std::span<const Eigen::Isometry3d> X_WL);

// The root's animated rotation at time t as the state vector's angles psi_x, theta_y, phi_z
// (radians); zero when the scene has no root rotation track.
Eigen::Vector3d rootAnglesAt(const scene::Scene& scene, double t);

}  // namespace articula::pipeline
