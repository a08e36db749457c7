#include "scene/mesh_path.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <set>

#include "common/path_inside.hpp"
#include "scene/diagnostics.hpp"

namespace articula::scene::detail {
namespace {

namespace fs = std::filesystem;

// The <name> of a package.xml; nullopt when the file is not one.
std::optional<std::string> packageName(const fs::path& manifest) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(manifest.string().c_str()) != tinyxml2::XML_SUCCESS) return std::nullopt;
  const tinyxml2::XMLElement* package = doc.FirstChildElement("package");
  const tinyxml2::XMLElement* name = package ? package->FirstChildElement("name") : nullptr;
  if (!name || !name->GetText()) return std::nullopt;
  std::string text = name->GetText();
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return std::nullopt;
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

bool inside(const fs::path& p, const fs::path& root) { return isInsideFolder(p, fs::weakly_canonical(root)); }

}  // namespace

void PackageFinder::scan() {
  scanned_ = true;
  std::set<fs::path> visited;  // canonical: a symbolic link back up the tree is searched once
  std::error_code ec;
  // Depth first, folders in name order, so that which package of a duplicated name wins does not
  // depend on the file system's listing order.
  auto visit = [&](auto& self, const fs::path& dir) -> void {
    const fs::path canonical = fs::canonical(dir, ec);
    if (ec || !visited.insert(canonical).second) return;
    if (fs::is_regular_file(dir / "package.xml", ec)) {
      if (const auto name = packageName(dir / "package.xml")) packages_.try_emplace(*name, canonical);
      return;
    }
    if (fs::exists(dir / "CATKIN_IGNORE", ec) || fs::exists(dir / "COLCON_IGNORE", ec)) return;
    std::vector<fs::path> children;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string leaf = it->path().filename().string();
      if (!leaf.empty() && leaf[0] != '.' && it->is_directory(ec)) children.push_back(it->path());
    }
    std::sort(children.begin(), children.end());
    for (const fs::path& child : children) self(self, child);
  };
  for (const fs::path& root : roots_) visit(visit, root);
}

std::optional<fs::path> PackageFinder::find(std::string_view name) {
  if (!scanned_) scan();
  const auto it = packages_.find(name);
  if (it == packages_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> PackageFinder::names() {
  if (!scanned_) scan();
  std::vector<std::string> result;
  for (const auto& [name, folder] : packages_) result.push_back(name);
  return result;
}

std::vector<fs::path> readableFolders(const fs::path& file, const std::vector<fs::path>& allowedPaths,
                                     const std::vector<fs::path>& packagePaths) {
  std::vector<fs::path> folders{fs::absolute(file).parent_path()};
  for (const fs::path& folder : allowedPaths) folders.push_back(fs::absolute(folder));
  for (const fs::path& folder : packagePaths) folders.push_back(fs::absolute(folder));
  return folders;
}

std::variant<fs::path, PathProblem> resolveFileReference(const std::string& reference, std::string_view what,
                                                         const PathRules& rules) {
  const std::string named = std::string(what) + " " + quote(reference);
  fs::path given(reference);
  constexpr std::string_view kPackage = "package://", kFile = "file://";
  if (reference.starts_with(kPackage)) {
    const std::string rest = reference.substr(kPackage.size());
    const std::string name = rest.substr(0, rest.find('/'));
    const std::optional<fs::path> folder = name.empty() ? std::nullopt : rules.packages.find(name);
    if (!folder) {
      PathProblem problem{"unknown package " + quote(name) + " in " + named, {}};
      if (rules.packages.roots().empty()) {
        problem.notes.push_back(
            "no package folders to search: pass --package-path DIR (or set ROS_PACKAGE_PATH) with a folder that holds "
            "the package");
      } else {
        std::string searched;
        for (const fs::path& root : rules.packages.roots())
          searched += (searched.empty() ? "" : ", ") + root.string();
        problem.notes.push_back("looked for a package.xml whose <name> is " + quote(name) + " under " + searched +
                                didYouMean(name, rules.packages.names()));
      }
      return problem;
    }
    given = *folder / (rest.size() > name.size() ? rest.substr(name.size() + 1) : std::string());
  } else if (reference.starts_with(kFile)) {
    given = reference.substr(kFile.size());
  }
  // A path through a loop of symbolic links (or one of the allowed folders through one) cannot be
  // resolved: that is this reference's error, not an internal one.
  fs::path resolved;
  bool allowed = false;
  try {
    resolved = fs::weakly_canonical(given.is_absolute() ? given : rules.folder / given);
    allowed = inside(resolved, rules.folder);
    for (const fs::path& extra : rules.allowedPaths) allowed = allowed || inside(resolved, fs::absolute(extra));
    for (const fs::path& root : rules.packages.roots()) allowed = allowed || inside(resolved, fs::absolute(root));
  } catch (const fs::filesystem_error& e) {
    return PathProblem{named + " cannot be resolved: " + e.path1().string() + ": " + e.code().message(), {}};
  }
  if (!allowed)
    return PathProblem{named + " is outside " + std::string(rules.folderName) + " " + quote(rules.folder.string()),
                       {std::string(rules.rule) + "; to allow another, pass --allow-path " +
                        resolved.parent_path().string()}};
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec))
    return PathProblem{named + (fs::exists(resolved, ec) ? " is not a regular file" : " does not exist") +
                           " (looked for " + resolved.string() + ")",
                       {}};
  return resolved;
}

}  // namespace articula::scene::detail
