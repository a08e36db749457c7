#pragma once
// Internal to the scene module: a URDF robot description read into the scene's figure and meshes,
// for a `.urdf` given as the scene (loadUrdf) and for `figure: {urdf: FILE}` in a YAML scene
// (readUrdfFigure). XML by tinyxml2, which keeps each element's line; the URDF meaning is ours, so
// that every error is located (file:line:column of the element or attribute, and the link or
// joint it belongs to). Metres and radians, as URDF is.
//
// Read: links, joints (revolute, continuous = revolute without limits, prismatic, fixed) with
// origin xyz/rpy, axis, limits and mimic; each link's <visual> (or, with UrdfGeometry::Collision,
// <collision>) elements: mesh (with scale), box, cylinder, sphere, their origins, and colours from
// inline or robot-level named materials. Ignored: inertial, dynamics, safety controllers,
// calibration, transmissions, gazebo extensions, textures, a colour's alpha.
#include <filesystem>
#include <string_view>
#include <vector>

#include "scene/diagnostics.hpp"
#include "scene/mesh_path.hpp"
#include "scene/scene.hpp"

namespace articula::scene::detail {

// Reads the URDF `text` (the file `file`) into scene.figure, scene.jointUnitScale,
// scene.continuousJoint, scene.endEffectorLink and scene.meshes (appended). Errors are appended
// to `diagnostics`, each located in the URDF; returns false after any (then scene is half-built).
// A file it uses xacro in, a floating or planar joint, an unknown link: see the file comment.
bool readUrdfFigure(const std::filesystem::path& file, std::string_view text, const LoadOptions& options,
                    PackageFinder& packages, Scene& scene, std::vector<Diagnostic>& diagnostics);

// The clip of a scene that has none of its own (a URDF alone): the joint sweep (joint_sweep.hpp).
void makeDefaultClip(Scene& scene);

// A whole scene from a URDF file: its figure and meshes, the automatic camera, the default clip
// (the joint sweep), named after the file's stem. Throws SceneError as loadScene does.
Scene loadUrdf(const std::filesystem::path& file, const LoadOptions& options);

// The error for a `.xacro` file named as a scene or a figure: it must be expanded first.
std::string xacroAdvice(const std::filesystem::path& file);

}  // namespace articula::scene::detail
