#include "cli/scene_input.hpp"

#include <CLI/CLI.hpp>
#include <string>
#include <string_view>
#include <utility>

#include "common/error.hpp"

namespace articula::cli {
namespace {

// The folders of a colon-separated list (PATH style); empty entries are skipped.
void appendFolders(std::vector<std::filesystem::path>& folders, const char* list) {
  if (list == nullptr) return;
  const std::string_view text = list;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(':', start), text.size());
    if (end > start) folders.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
}

}  // namespace

void addSceneInputOptions(CLI::App& command, SceneInput& input) {
  command.add_option("--allow-path", input.allowedPaths,
                     "also allow mesh files under DIR (repeatable; then ARTICULA_ALLOW_PATH)");
  command.add_option("--package-path", input.packagePaths,
                     "find ROS packages (package://NAME/...) under DIR (repeatable; then ROS_PACKAGE_PATH)");
  command.add_flag("--collision", input.collision, "draw a URDF's collision geometry instead of its visual one");
}

std::filesystem::path assetLibrary() {
  // Defined for this file alone (src/cli/CMakeLists.txt), so that no other object holds the path.
  return ARTICULA_ASSET_DIR;
}

scene::LoadOptions loadOptions(const SceneInput& input, const Environment& environment) {
  // An empty name is no folder (and no folder is "allow everything"); in the variables, empty
  // entries are skipped as in PATH.
  for (const auto& [option, folders] : {std::pair{"--allow-path", &input.allowedPaths},
                                        std::pair{"--package-path", &input.packagePaths}})
    for (const std::filesystem::path& folder : *folders)
      if (folder.empty()) throw InputError(std::string(option) + " '': an empty folder name (give a folder, such as " + option + " .)");
  scene::LoadOptions options;
  options.allowedPaths = input.allowedPaths;
  appendFolders(options.allowedPaths, environment("ARTICULA_ALLOW_PATH"));
  options.allowedPaths.push_back(assetLibrary());
  options.packagePaths = input.packagePaths;
  appendFolders(options.packagePaths, environment("ROS_PACKAGE_PATH"));
  options.geometry = input.collision ? scene::UrdfGeometry::Collision : scene::UrdfGeometry::Visual;
  return options;
}

}  // namespace articula::cli
