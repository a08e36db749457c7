#pragma once
// What every command that loads a scene takes besides the scene: the folders mesh files may come
// from (--allow-path, then ARTICULA_ALLOW_PATH, then articula's own asset library), the folders ROS
// packages are found under (--package-path, then ROS_PACKAGE_PATH) and which geometry a URDF draws
// (--collision). A scene itself never widens what it may read: only the user's command line and
// environment do.
#include <filesystem>
#include <vector>

#include "cli/gl_choice.hpp"
#include "scene/scene.hpp"

// CLI11 costs about 7 s of compile time per file that includes it: only the files that add options
// do (run.cpp, scene_input.cpp, gl_choice.cpp).
namespace CLI {
class App;
}

namespace articula::cli {

struct SceneInput {
  std::vector<std::filesystem::path> allowedPaths;  // --allow-path, in order
  std::vector<std::filesystem::path> packagePaths;  // --package-path, in order
  bool collision = false;
};

// Adds --allow-path, --package-path and --collision to a command.
void addSceneInputOptions(CLI::App& command, SceneInput& input);

// articula's shipped asset library: the repository's top-level assets/ folder, as the build was
// configured (always readable, like a system data folder; the example scenes' meshes are there).
std::filesystem::path assetLibrary();

// The loader's options. Allowed folders: the --allow-path folders, then ARTICULA_ALLOW_PATH's
// (colon-separated, empty entries skipped) from `environment`, then assetLibrary(). Package
// folders: the --package-path folders, then ROS_PACKAGE_PATH's (read the same way).
scene::LoadOptions loadOptions(const SceneInput& input, const Environment& environment = processEnvironment);

}  // namespace articula::cli
