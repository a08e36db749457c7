#pragma once
// What every command that loads a scene takes besides the scene: the folders mesh files may come
// from (--allow-path), the folders ROS packages are found under (--package-path, then
// ROS_PACKAGE_PATH) and which geometry a URDF draws (--collision).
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
  std::vector<std::filesystem::path> allowedPaths;
  std::vector<std::filesystem::path> packagePaths;  // --package-path, in order
  bool collision = false;
};

// Adds --allow-path, --package-path and --collision to a command.
void addSceneInputOptions(CLI::App& command, SceneInput& input);

// The loader's options: the --package-path folders first, then ROS_PACKAGE_PATH's
// (colon-separated, empty entries skipped) from `environment`.
scene::LoadOptions loadOptions(const SceneInput& input, const Environment& environment = processEnvironment);

}  // namespace articula::cli
