#include "cli/scene_input.hpp"

#include <CLI/CLI.hpp>
#include <string>

namespace articula::cli {

void addSceneInputOptions(CLI::App& command, SceneInput& input) {
  command.add_option("--allow-path", input.allowedPaths, "also allow mesh files under DIR (repeatable)");
  command.add_option("--package-path", input.packagePaths,
                     "find ROS packages (package://NAME/...) under DIR (repeatable; then ROS_PACKAGE_PATH)");
  command.add_flag("--collision", input.collision, "draw a URDF's collision geometry instead of its visual one");
}

scene::LoadOptions loadOptions(const SceneInput& input, const Environment& environment) {
  scene::LoadOptions options;
  options.allowedPaths = input.allowedPaths;
  options.packagePaths = input.packagePaths;
  if (const char* rosPath = environment("ROS_PACKAGE_PATH")) {
    const std::string folders = rosPath;
    for (std::size_t start = 0; start <= folders.size();) {
      const std::size_t end = std::min(folders.find(':', start), folders.size());
      if (end > start) options.packagePaths.emplace_back(folders.substr(start, end - start));
      start = end + 1;
    }
  }
  options.geometry = input.collision ? scene::UrdfGeometry::Collision : scene::UrdfGeometry::Visual;
  return options;
}

}  // namespace articula::cli
