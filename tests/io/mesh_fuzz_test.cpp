// A small, deterministic sample of the fuzzing that found assimp 5.2.5's hangs (see
// src/io/assimp_guard.hpp): every test mesh and asset, truncated and mutated. Each damaged file
// must load or throw InputError: never crash, hang or throw anything else. Run under ASan+UBSan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/mesh_loader.hpp"
#include "support/paths.hpp"

// assimp 5.2.5 leaks on some of its error paths (FBX, glTF, PLY, STL readers); that is not ours to
// fix, and it must not fail the sanitizer run. Only used when LeakSanitizer is linked in.
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libassimp.so\n";
}

namespace articula::io {
namespace {

std::vector<std::uint8_t> readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::filesystem::path> inputs() {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"tests/data/meshes", "assets"})
    for (const auto& entry :
         std::filesystem::directory_iterator(test::sourcePath(folder))) {
      const std::string ext = entry.path().extension().string();
      if (ext == ".stl" || ext == ".obj" || ext == ".ply" || ext == ".gltf" || ext == ".glb" ||
          ext == ".dae" || ext == ".fbx")
        if (std::filesystem::file_size(entry.path()) > 0) files.push_back(entry.path());
    }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(MeshFuzz, DamagedFilesLoadOrThrowInputError) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("articula_io_fuzz_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::mt19937 rng(20240101);
  const auto started = std::chrono::steady_clock::now();
  int cases = 0, loaded = 0;
  for (const std::filesystem::path& source : inputs()) {
    const std::vector<std::uint8_t> bytes = readBytes(source);
    const auto pick = [&](std::size_t n) {
      return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng);
    };
    for (int k = 0; k < 8; ++k) {
      std::vector<std::uint8_t> damaged = bytes;
      if (k < 4) {
        damaged.resize(pick(bytes.size()));  // truncated
      } else {
        for (int flips = 0; flips < 1 + k;
             ++flips) {  // bytes replaced: random, or look-alike characters
          const char* lookAlike = "x.-e,;/ \n9{}<>\"";
          damaged[pick(damaged.size())] = k % 2 ? static_cast<std::uint8_t>(pick(256))
                                                : static_cast<std::uint8_t>(lookAlike[pick(15)]);
        }
      }
      const std::filesystem::path file =
          dir / ("case" + std::to_string(cases) + source.extension().string());
      std::ofstream(file, std::ios::binary | std::ios::trunc)
          .write(reinterpret_cast<const char*>(damaged.data()),
                 static_cast<std::streamsize>(damaged.size()));
      // An .mtl next to a damaged .obj is not needed: a missing material library is not an error.
      SCOPED_TRACE(source.filename().string() + " case " + std::to_string(k));
      try {
        (void)loadMesh(file);
        ++loaded;
      } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind(file.string() + ": ", 0), 0u) << e.what();
      } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
      }
      ++cases;
    }
  }
  std::filesystem::remove_all(dir);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  RecordProperty("cases", cases);
  RecordProperty("loaded", loaded);
  EXPECT_GT(cases, 200);
  EXPECT_LT(seconds, 120.0) << "a damaged file took assimp very long";
}

}  // namespace
}  // namespace articula::io
