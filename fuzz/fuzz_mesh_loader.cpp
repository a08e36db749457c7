// libFuzzer target: any bytes as a mesh file. io::loadMesh reads files (assimp picks the importer
// from the extension and the content), so the bytes go to a temporary file whose extension comes
// from the first byte (modulo 7). loadMesh must return a mesh or throw InputError; anything else is
// a bug.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "common/error.hpp"
#include "io/mesh_loader.hpp"

namespace {

// A folder of this process's own, removed at exit. A plain char array: no destructor can run
// before the atexit handler that still needs it.
char gScratch[4096];

void removeScratch() {
  std::filesystem::remove_all(gScratch);
}

std::filesystem::path scratchFolder() {
  if (gScratch[0] == 0) {
    const std::string pattern =
        (std::filesystem::temp_directory_path() / "articula-fuzz-mesh-XXXXXX").string();
    if (pattern.size() >= sizeof gScratch) std::abort();
    pattern.copy(gScratch, pattern.size());
    if (::mkdtemp(gScratch) == nullptr) std::abort();
    std::atexit(removeScratch);
  }
  return gScratch;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The formats io::loadMesh accepts (any other extension is refused before assimp); the first
  // byte chooses, the rest is the file.
  static const char* const kExtensions[] = {".stl", ".obj", ".ply", ".gltf",
                                            ".glb", ".dae", ".fbx"};
  constexpr std::size_t kCount = sizeof kExtensions / sizeof kExtensions[0];
  // The order is scripts/fuzz's (its seeds' first bytes), so this is a list of its own; it must
  // still be io::kMeshFormats, in another order: a format added there and not here stops the run.
  static const bool kSameFormats = [] {
    for (const char* extension : kExtensions)
      if (articula::io::meshFormatOf(std::string("mesh") + extension) == nullptr) return false;
    return kCount == std::size(articula::io::kMeshFormats);
  }();
  if (!kSameFormats) __builtin_trap();
  if (size < 1) return 0;
  const std::filesystem::path file =
      scratchFolder() / (std::string("mesh") + kExtensions[data[0] % kCount]);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
  }
  try {
    const articula::geometry::Mesh mesh = articula::io::loadMesh(file);
    for (const auto& part : mesh.parts) {
      if (part.indices.empty() || part.indices.size() % 3 != 0) __builtin_trap();
      for (const std::uint32_t i : part.indices)
        if (i >= part.positions.size()) __builtin_trap();
      for (const auto& p : part.positions)
        if (!p.allFinite()) __builtin_trap();
      for (const auto& n : part.normals)
        if (!n.allFinite() || std::abs(n.norm() - 1.0f) > 1e-3f) __builtin_trap();
    }
  } catch (const articula::InputError&) {
    // The expected outcome for a bad file.
  }
  std::filesystem::remove(file);
  return 0;
}
