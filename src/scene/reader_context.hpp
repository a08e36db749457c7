#pragma once
// Internal to the scene module: what the section readers of one load share. loader.cpp reads the
// sections in order (units, figure, animation, meshes and camera) and stops after a section that
// recorded errors, so that no reader runs on half-built data; each reader records its errors
// through the one YamlReader, which gives them the file's locations and caps their number.
#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <filesystem>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/link_tree.hpp"
#include "scene/mesh_path.hpp"
#include "scene/scene.hpp"
#include "scene/yaml_reader.hpp"

namespace articula::scene::detail {

// How far a frame's written axes may be from orthonormal (the three axes of `axes:`); a joint axis
// is held to the kinematics core's own kinematics::kAxisUnitTolerance.
inline constexpr double kFrameTolerance = 1e-6;

struct Units {
  double length = 1.0;                      // metres per file unit
  double angle = std::numbers::pi / 180.0;  // radians per file unit
  std::string lengthName = "m";
  std::string angleName = "deg";
  // Whether the file says 'units.angle': a file with any angle must (angles are never assumed to
  // be degrees or radians); the first angle of a file that does not is the one error about it.
  bool angleStated = false;
  bool angleUnstatedReported = false;
};

// One link's nodes as declared, for the readers after the link tree (joints, meshes).
struct LinkNodes {
  std::string name;
  YAML::Node node;
  std::optional<YAML::Node> jointNode;
  std::optional<YAML::Node> meshesNode;
};

struct ReaderContext {
  ReaderContext(const std::filesystem::path& sceneFile, const LoadOptions& loadOptions)
      : yaml(sceneFile.string()), file(sceneFile), options(loadOptions), packages(loadOptions.packagePaths) {}

  YamlReader yaml;
  std::filesystem::path file;
  const LoadOptions& options;
  PackageFinder packages;  // for package:// paths, searched once per load
  Units units;
  Scene scene;                   // under construction
  std::vector<LinkNodes> links;  // in declaration order
  LinkTree tree;                 // declaration order <-> figure order
};

// A section reader's access to the context, under the names the readers use.
class SectionReader {
 protected:
  explicit SectionReader(ReaderContext& context)
      : context_(context), yaml_(context.yaml), units_(context.units), scene_(context.scene) {}

  // Whether node, an angle described by what ("'figure.root' rpy"), has a unit: records the one
  // "state the angle unit" error of the file at the first angle that has none.
  bool angleHasUnit(const YAML::Node& node, const std::string& what) {
    if (units_.angleStated) return true;
    if (!units_.angleUnstatedReported) {
      units_.angleUnstatedReported = true;
      yaml_.error(node, what + " is an angle, but the file does not say in which unit",
                  {"add 'units: {angle: deg}' (or rad) at the top of the file"});
    }
    return false;
  }

  ReaderContext& context_;
  YamlReader& yaml_;
  Units& units_;
  Scene& scene_;
};

// read_figure.cpp
void readUnits(ReaderContext& context, const YAML::Node& root);
void readFigure(ReaderContext& context, const YAML::Node& figure);
// A placement {origin, axes | rpy} in the file's units; nullopt after recording its errors.
std::optional<Eigen::Isometry3d> readFrame(ReaderContext& context, const YAML::Node& node,
                                           const std::string& what);

// read_animation.cpp (absent: a null node)
void readAnimation(ReaderContext& context, const YAML::Node& animation);

// Successive key times must differ by at least this (seconds): closer keys (1e-300 s apart) make
// a spline's slopes overflow to infinity, and no clip has frames that close.
inline constexpr double kMinKeySpacing = 1e-9;

// Why a key at time t cannot follow one at `previous` ("must increase: t = 1 repeats t = 1", "are
// closer than 1e-9 s: t = 1e-300 comes 1e-300 s after t = 0"), to follow "key times of NAME ";
// empty when it can.
std::string keyOrderProblem(double previous, double t);

// The reason in an animation core's std::invalid_argument, without its "animation::Channel: "
// prefix: for the located error of a channel the core refuses after the reader's checks passed.
std::string animationCoreReason(const std::invalid_argument& e);

// read_urdf_figure.cpp: a figure that has a 'urdf' key.
void readUrdfFigureSection(ReaderContext& context, const YAML::Node& figure);

// read_meshes.cpp
void readMeshes(ReaderContext& context);
// A colour ('#rrggbb' or [r, g, b], sRGB) as linear RGB; nullopt after recording its error.
std::optional<Eigen::Vector3f> readColor(ReaderContext& context, const YAML::Node& node, const std::string& what);
// A file the scene names (a mesh, a URDF, a trajectory: value, at node), resolved as
// mesh_path.hpp says (relative to the scene's folder, file://, package://) and confined to the
// scene's folder, the allowed paths and the package folders; nullopt after recording why not.
// `what` names it in messages ("mesh file", "trajectory file").
std::optional<std::filesystem::path> resolveInputFile(ReaderContext& context, const YAML::Node& node,
                                                      const std::string& value, const std::string& what);

// read_camera.cpp: the scene's 'camera' or 'cameras' (root: the whole file), after the animation
// (an orbit's range spans the clip) and the figure (a camera may ride on a link).
void readCameras(ReaderContext& context, const YAML::Node& root);

}  // namespace articula::scene::detail
