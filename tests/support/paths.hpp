#pragma once
// Where a test finds the repository, the build tree and the articula executable. CMake writes the
// three into test_paths.txt beside the test executables (tests/CMakeLists.txt) instead of
// compiling them in: a test's object file then does not depend on where the checkout is, so a
// compiler cache shares it between checkouts (CI builds a fresh clone every run).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace articula::test {

struct TestPaths {
  std::filesystem::path source;  // the repository, canonical (it matches the paths articula prints)
  std::filesystem::path binary;  // the build tree
  std::string articula;          // the executable, as a shell command's first word
};

inline const TestPaths& testPaths() {
  static const TestPaths paths = [] {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    const std::filesystem::path file = exe.parent_path() / "test_paths.txt";
    std::ifstream in(file);
    std::string source, binary, articula;
    if (ec || !std::getline(in, source) || !std::getline(in, binary) || !std::getline(in, articula)) {
      // Also reached while ctest lists the tests, so no GoogleTest failure can carry it.
      std::fprintf(stderr, "%s: error: cannot read the test paths (CMake writes this file)\n",
                   file.c_str());
      std::exit(2);
    }
    return TestPaths{std::filesystem::canonical(source), binary, articula};
  }();
  return paths;
}

// `relative` inside the repository: sourcePath("tests/data/meshes").
inline std::filesystem::path sourcePath(const std::filesystem::path& relative) {
  return testPaths().source / relative;
}

// `relative` inside the build tree.
inline std::filesystem::path binaryPath(const std::filesystem::path& relative) {
  return testPaths().binary / relative;
}

// The articula executable's path, for a command line.
inline const std::string& articulaExe() { return testPaths().articula; }

}  // namespace articula::test
