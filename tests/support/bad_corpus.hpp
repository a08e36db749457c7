#pragma once
// The bad-input corpora, tests/data/scenes/bad/ and tests/data/urdf/bad/, as their two tests see them
// (tests/scene/bad_corpus_test.cpp in-process, tests/commands/reliability_test.cpp end to end):
// where it is, which files it holds, how an expected message is read and written back, and which
// cases only fail once meshes load.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "support/paths.hpp"

namespace articula::test {

// The repository, canonical, so that it matches the paths articula prints (written <source> in
// the expected messages).
inline std::filesystem::path source() { return testPaths().source; }

// The corpus folder, canonical, because the loader reports mesh paths and folders canonically
// (written <corpus> in the expected messages).
inline std::filesystem::path corpus() {
  static const std::filesystem::path dir =
      std::filesystem::canonical(sourcePath("tests/data/scenes/bad"));
  return dir;
}

// The URDF corpus folder, canonical (also written <corpus> in its expected messages).
inline std::filesystem::path urdfCorpus() {
  static const std::filesystem::path dir =
      std::filesystem::canonical(sourcePath("tests/data/urdf/bad"));
  return dir;
}

// The names NAME of the corpus files NAME`extension` (".yaml" for the scenes, ".args" for the
// command lines, ".urdf" in the URDF corpus), sorted.
inline std::vector<std::string> namesWithExtension(const std::string& extension,
                                                   const std::filesystem::path& folder = corpus()) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(folder))
    if (entry.path().extension() == extension) names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A whole file's bytes; empty if it cannot be read.
inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// `text` with every occurrence of `from` replaced by `to`, left to right, never rescanning a
// replacement.
inline std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  if (from.empty()) return text;
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

// ARTICULA_UPDATE_EXPECTED=1: the tests rewrite the .expected files from what articula says.
inline bool updating() {
  const char* v = std::getenv("ARTICULA_UPDATE_EXPECTED");
  return v != nullptr && std::string(v) == "1";
}

// Scenes whose text is valid: their error is in the mesh file, which the io module reads when a
// render starts, so their message is checked only through the executable (reliability_test); the
// scene test checks that their text loads.
inline const std::set<std::string> kFoundWhenMeshesLoad = {
    "mesh_empty_file",    "mesh_garbage_glb",    "mesh_nan_vertex", "mesh_no_triangles",
    "mesh_truncated_stl", "mesh_zero_triangles", "mesh_collada_array_without_count",
    "mesh_gltf_buffer_outside", "mesh_obj_mtllib_outside", "mesh_gltf_nested_too_deep"};
// The same in the URDF corpus.
inline const std::set<std::string> kUrdfFoundWhenMeshesLoad = {"mesh_cannot_be_loaded"};

}  // namespace articula::test
