#pragma once
// The clip of a robot that comes without one (a URDF alone): every joint a user can set swept in
// turn through its range, from the rest pose, so that one render shows what each joint does: the
// asset preview of a robot in CI.
#include "scene/scene.hpp"

namespace articula::scene {

// Each sweep takes this long; a figure of n sweeping joints gets a clip of n times this.
inline constexpr double kSweepSecondsPerJoint = 2.0;

// Replaces the scene's clip, channels and timing (30 fps, looping) with the sweep. Joint j's rest
// value is 0 clamped into its limits. In its turn, a joint with limits goes rest -> upper ->
// lower -> rest (monotone cubic: smooth, never past a limit); a revolute joint without limits
// turns once (rest to rest + 2 pi); a prismatic joint without limits does not sweep, nor does one
// whose limits are a single value (it holds that value). Mimic joints follow their joint (Scene::sample). Joints hold
// their rest value before their turn and their final value after it. Each joint's turn after the
// first starts a shot (Scene::shotStarts): the automatic camera frames every turn on its own.
void setJointSweep(Scene& scene);

}  // namespace articula::scene
