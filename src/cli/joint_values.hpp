#pragma once
// --joints, as `pose` and `render` take it.
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace articula::cli {

// The joint variables --joints gives, over q (the animation's at --time, radians and metres):
// either 'name=value,...' (the joints not named keep the animation's values) or one value per
// independent joint in order. Values are in the scene's units, within the joints' limits (else
// InputError); mimics are set later (pipeline::poseWithJoints).
void applyJointValues(const std::string& text, const scene::Scene& s, std::vector<double>& q);

}  // namespace articula::cli
