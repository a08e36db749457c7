#pragma once
// A renderer set up to draw a stage: what `articula render`, the golden tests and the benchmark
// all draw with, so that the three cannot drift apart.
#include <vector>

#include "pipeline/stage.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// A renderer with the stage's meshes uploaded, its instances and its clip-wide bounds set, and,
// with settings.showFrames, the figure's joint axes and frame lengths. Throws EnvironmentError as
// render::Renderer.
render::Renderer makeRenderer(const scene::Scene& scene, const Stage& stage, const render::Settings& settings);

// What makeRenderer does after it has made the renderer: for one made before the stage was built.
void setUpForStage(render::Renderer& renderer, const scene::Scene& scene, const Stage& stage);

// One axis per moving joint, in the frame of the link it moves: the joint frame J seen from the
// link L (X_LJ = X_JL^-1) gives the point on the axis and its direction.
std::vector<render::JointAxis> jointAxes(const kinematics::Figure& figure);

// The fraction of a link's size that its frame triad is long.
inline constexpr double kFrameFraction = 0.3;

// How long each link's frame triad is drawn (render::Renderer::setFrameLengths), metres, by link:
// kFrameFraction of the link's size, which is the larger of the distance from its origin to its
// farthest child's (at q = 0) and the largest side of the box around its meshes (in its own
// frame), so a 31-link robot's triads are as small as its links and do not cross. A link of size
// 0 (a bare tool frame) takes its parent's length. None is longer than a fifth of the stage's
// radius (half its diagonal), the length every triad had before; 0 (the renderer's default) for a
// root of size 0.
std::vector<double> frameLengths(const kinematics::Figure& figure, const Stage& stage);

}  // namespace articula::pipeline
