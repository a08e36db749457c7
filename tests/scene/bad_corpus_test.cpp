// The bad-input corpus, tests/data/scenes/bad/: one error per file, named after it. Each scene
// NAME.yaml sits next to NAME.expected, the loader's whole message (locations, source lines,
// carets and notes) with the corpus folder's absolute path written as <corpus> and the
// repository's as <source>. This test loads
// every scene in-process and compares the full text; tests/commands/reliability_test.cpp runs the same
// files through `articula render` and also checks the exit code and that nothing was written.
//
// ARTICULA_UPDATE_EXPECTED=1 rewrites the .expected files from what the loader says: for a new
// file or an improved message; review the diff before keeping it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "scene/scene.hpp"
#include "support/bad_corpus.hpp"

namespace articula::scene {
namespace {

namespace fs = std::filesystem;

using test::corpus;
using test::kFoundWhenMeshesLoad;
using test::readText;
using test::replaceAll;
using test::source;
using test::updating;

// Files about how errors combine: several errors, or too many of them.
const std::set<std::string> kManyErrors = {"too_many_errors",
                                           "joint_keyed_twice_after_a_failed_channel"};

TEST(BadCorpus, EveryFileHasItsExpectationAndNothingElseIsThere) {
  std::set<std::string> scenes, expectations, cliCases;
  for (const auto& entry : fs::directory_iterator(corpus())) {
    const std::string file = entry.path().filename().string();
    const std::string ext = entry.path().extension().string();
    const std::string stem = entry.path().stem().string();
    if (entry.is_directory()) {
      EXPECT_TRUE(file == "meshes" || file == "trajectories") << "unexpected folder in the corpus: " << file;
    } else if (ext == ".yaml") {
      scenes.insert(stem);
    } else if (ext == ".args") {
      cliCases.insert(stem);
    } else if (ext == ".expected") {
      expectations.insert(stem);
    } else {
      EXPECT_EQ(file, "README.md")
          << "unexpected file in the corpus (a scene is NAME.yaml, a command line NAME.args, "
             "each with NAME.expected; meshes go in meshes/): "
          << file;
    }
  }
  for (const std::string& s : scenes)
    EXPECT_TRUE(expectations.count(s)) << s << ".yaml has no " << s << ".expected";
  for (const std::string& s : cliCases)
    EXPECT_TRUE(expectations.count(s)) << s << ".args has no " << s << ".expected";
  for (const std::string& s : scenes)
    EXPECT_FALSE(cliCases.count(s)) << s << " is both a scene and a command line";
  for (const std::string& e : expectations)
    EXPECT_TRUE(scenes.count(e) || cliCases.count(e))
        << e << ".expected belongs to no NAME.yaml or NAME.args";
  for (const std::string& m : kFoundWhenMeshesLoad)
    EXPECT_TRUE(scenes.count(m)) << m << " is listed but not in the corpus";
  EXPECT_GE(scenes.size() + cliCases.size(), 50u);
}

// Loads every NAME`extension` in `folder` and compares the whole message with NAME.expected;
// the cases in `foundWhenMeshesLoad` must load (their message is checked end to end).
void expectEveryMessage(const fs::path& folder, const std::string& extension,
                        const std::set<std::string>& foundWhenMeshesLoad) {
  for (const std::string& name : test::namesWithExtension(extension, folder)) {
    SCOPED_TRACE("file: " + (folder / (name + extension)).string());
    const fs::path expectedFile = folder / (name + ".expected");
    std::string actual = "(the scene loaded without an error)\n";
    try {
      loadScene(folder / (name + extension));
    } catch (const SceneError& e) {
      actual = replaceAll(replaceAll(e.what(), folder.string(), "<corpus>"), source().string(),
                          "<source>");
    }
    if (foundWhenMeshesLoad.count(name)) {
      // The scene itself is fine; the message is checked end to end (reliability_test.cpp).
      EXPECT_EQ(actual, "(the scene loaded without an error)\n");
      EXPECT_NE(readText(expectedFile).find(": error: cannot load mesh: "), std::string::npos)
          << expectedFile;
      continue;
    }
    if (updating()) std::ofstream(expectedFile, std::ios::binary | std::ios::trunc) << actual;
    if (!fs::exists(expectedFile)) {
      ADD_FAILURE() << "missing expectation " << expectedFile
                    << " (ARTICULA_UPDATE_EXPECTED=1 writes it; review it)";
      continue;
    }
    EXPECT_EQ(actual, readText(expectedFile));
    // One error per file: the corpus names the error each file makes.
    std::size_t errors = 0;
    for (std::size_t at = actual.find(": error: "); at != std::string::npos;
         at = actual.find(": error: ", at + 1))
      ++errors;
    if (!kManyErrors.count(name)) {
      EXPECT_EQ(errors, 1u) << "a corpus file should make exactly one error:\n" << actual;
    }
  }
}

// One test for the whole corpus (one process under CTest, however many files there are); each
// failure names its file.
TEST(BadCorpus, EveryScenesMessageIsExactlyTheExpectedOne) {
  expectEveryMessage(corpus(), ".yaml", kFoundWhenMeshesLoad);
}

// tests/data/urdf/bad/: NAME.urdf with NAME.expected, in the same form (meshes in meshes/).
TEST(BadCorpus, EveryUrdfsMessageIsExactlyTheExpectedOne) {
  std::set<std::string> urdfs, expectations;
  for (const auto& entry : fs::directory_iterator(test::urdfCorpus())) {
    const std::string ext = entry.path().extension().string();
    if (ext == ".urdf") urdfs.insert(entry.path().stem().string());
    else if (ext == ".expected") expectations.insert(entry.path().stem().string());
    else EXPECT_TRUE(entry.is_directory() || entry.path().filename() == "README.md") << entry.path();
  }
  EXPECT_EQ(urdfs, expectations) << "each NAME.urdf has its NAME.expected, and only those";
  EXPECT_GE(urdfs.size(), 20u);
  expectEveryMessage(test::urdfCorpus(), ".urdf", test::kUrdfFoundWhenMeshesLoad);
}

}  // namespace
}  // namespace articula::scene
