#pragma once
// A renderer set up to draw a stage: what `articula render`, the golden tests and the benchmark
// all draw with, so that the three cannot drift apart.
#include <vector>

#include "pipeline/stage.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// A renderer with the stage's meshes uploaded, its instances and its clip-wide bounds set, and,
// with settings.showFrames, the figure's joint axes. Throws EnvironmentError as render::Renderer.
render::Renderer makeRenderer(const scene::Scene& scene, const Stage& stage, const render::Settings& settings);

// One axis per moving joint, in the frame of the link it moves: the joint frame J seen from the
// link L (X_LJ = X_JL^-1) gives the point on the axis and its direction.
std::vector<render::JointAxis> jointAxes(const kinematics::Figure& figure);

}  // namespace articula::pipeline
