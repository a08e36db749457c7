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

// read_urdf_figure.cpp: a figure that has a 'urdf' key.
void readUrdfFigureSection(ReaderContext& context, const YAML::Node& figure);

// read_meshes.cpp
void readMeshes(ReaderContext& context);
// A colour ('#rrggbb' or [r, g, b], sRGB) as linear RGB; nullopt after recording its error.
std::optional<Eigen::Vector3f> readColor(ReaderContext& context, const YAML::Node& node, const std::string& what);
// A file the scene names (a mesh, a URDF), resolved as mesh_path.hpp says; nullopt after
// recording why it cannot be used at `node`. `what` names it in messages ("mesh file").
std::optional<std::filesystem::path> resolveScenePath(ReaderContext& context, const YAML::Node& node,
                                                      const std::string& value, std::string_view what);
void readCamera(ReaderContext& context, const YAML::Node& camera);

}  // namespace articula::scene::detail
