#pragma once
// A loaded scene written back as an editable YAML scene (`articula import robot.urdf`): the figure
// in paired joint coordinates, its meshes, the end effector and the clip's channels, in metres
// and radians, with numbers that read back as the same doubles, so that the written scene poses
// bit for bit as the one it was written from.
#include <filesystem>
#include <string>

#include "scene/scene.hpp"

namespace articula::scene {

// The YAML text of `scene`, to be saved as `outputFile` (its folder is where relative mesh paths
// start; the file need not exist). For a scene whose figure came from a URDF (loadScene of a
// `.urdf`): every joint is written as `outer_frame` (X_PJ) and `axis`, with its name, type
// (continuous where Scene::continuousJoint says so), limits and mimic; every number in the
// shortest form that reads back as the same double; a rotation as `rpy` when
// kinematics::rpyRotation of those angles gives the matrix bit for bit, else as `axes` (exact).
// Mesh files are named as the source scene named them when that was a package:// or file://
// reference, else by a path relative to outputFile's folder. The clip (a URDF's joint sweep) is
// written as channels, so that the written scene animates as the source does.
// Throws InputError for what a YAML scene cannot say: a mirrored mesh (a negative scale), a root
// rotation keyed as one track, a clip that does not start at 0.
std::string sceneYaml(const Scene& scene, const std::filesystem::path& outputFile);

}  // namespace articula::scene
