#pragma once
// The one test of path confinement, shared by the scene module (which mesh files a scene may name)
// and io (which files a mesh may open).
#include <filesystem>

namespace articula {

// Whether path lies in folder or below it, component by component (so /a/bc is not inside /a/b).
// Both must already be absolute and canonical: `..` and symbolic links are the caller's to resolve.
inline bool isInsideFolder(const std::filesystem::path& path, const std::filesystem::path& folder) {
  auto pi = path.begin();
  for (auto fi = folder.begin(); fi != folder.end(); ++fi, ++pi) {
    if (fi->empty()) continue;  // a trailing separator
    if (pi == path.end() || *pi != *fi) return false;
  }
  return true;
}

}  // namespace articula
