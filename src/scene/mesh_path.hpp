#pragma once
// Internal to the scene module: where a file that a scene or a URDF names really is. Both readers
// resolve mesh references the same way: a path relative to the naming file's folder, an absolute
// path, `file:///absolute/path`, or `package://NAME/path` inside the ROS package NAME, found by
// the <name> in its package.xml under LoadOptions::packagePaths (as ROS tools find packages, not by
// folder name). A file must lie under the naming file's folder, an --allow-path folder or a
// package folder.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace articula::scene::detail {

// The packages under a list of folders, found on the first lookup and kept for the load.
class PackageFinder {
 public:
  explicit PackageFinder(std::vector<std::filesystem::path> roots) : roots_(std::move(roots)) {}

  // The folder of the package with this name; nullopt when no package.xml under the roots names
  // it. Each root is searched recursively: a folder with a package.xml is a package and is not
  // searched further; hidden folders and folders marked CATKIN_IGNORE or COLCON_IGNORE are
  // skipped. The first package of a name (roots in order, folders in name order) wins.
  std::optional<std::filesystem::path> find(std::string_view name);
  const std::vector<std::filesystem::path>& roots() const { return roots_; }
  // Every package name found, for suggestions.
  std::vector<std::string> names();

 private:
  void scan();
  std::vector<std::filesystem::path> roots_;
  bool scanned_ = false;
  std::map<std::string, std::filesystem::path, std::less<>> packages_;
};

// Why a reference does not resolve, worded for a located diagnostic.
struct PathProblem {
  std::string message;
  std::vector<std::string> notes;
};

// What a reference is resolved against, and how messages name that.
struct PathRules {
  std::filesystem::path folder;        // the naming file's folder
  std::string_view folderName;         // "the scene's folder"
  std::string_view rule;               // "scenes may read files only under their own folder"
  const std::vector<std::filesystem::path>& allowedPaths;
  PackageFinder& packages;
};

// What Scene::readableFolders holds for a scene or URDF file loaded with these options.
std::vector<std::filesystem::path> readableFolders(const std::filesystem::path& file,
                                                   const std::vector<std::filesystem::path>& allowedPaths,
                                                   const std::vector<std::filesystem::path>& packagePaths);

// The reference resolved to an existing regular file inside the allowed folders (canonical), or
// why not. `what` names the reference in messages ("mesh file").
std::variant<std::filesystem::path, PathProblem> resolveFileReference(const std::string& reference,
                                                                      std::string_view what,
                                                                      const PathRules& rules);

}  // namespace articula::scene::detail
