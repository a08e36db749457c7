// Diagnostics name their own file: one in the file being parsed quotes the text in memory, one in
// another file quotes that file from disk, and one in a file that cannot be read prints its first
// line alone. Suggestions and lists of names have one wording.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "scene/diagnostics.hpp"
#include "support/paths.hpp"

namespace articula::scene {
namespace {

namespace fs = std::filesystem;

// Built field by field: g++ 12 wrongly warns (maybe-uninitialized) about nested braces here.
std::vector<Diagnostic> one(std::string file, int line, int column, std::string message,
                            std::vector<std::string> notes = {}) {
  Diagnostic d;
  d.where.file = std::move(file);
  d.where.line = line;
  d.where.column = column;
  d.message = std::move(message);
  d.notes = std::move(notes);
  return {d};
}

TEST(Diagnostics, QuoteTheTextInMemoryForTheFileBeingParsed) {
  const std::vector<Diagnostic> d = one("scene.yaml", 2, 3, "bad value", {"a note"});
  EXPECT_EQ(formatDiagnostics(d, SourceText{"scene.yaml", "a: 1\nb: 2\n"}),
            "scene.yaml:2:3: error: bad value\n"
            " 2 | b: 2\n"
            "   |   ^\n"
            "scene.yaml: note: a note\n");
}

TEST(Diagnostics, QuoteAnotherFileFromDisk) {
  const fs::path file = test::binaryPath("diagnostics_test_other.yaml");
  std::ofstream(file, std::ios::binary | std::ios::trunc) << "first\n  second line\n";
  const std::vector<Diagnostic> d = one(file.string(), 2, 3, "cannot load mesh: broken");
  EXPECT_EQ(formatDiagnostics(d, SourceText{"scene.yaml", "unrelated\nlines\n"}),
            file.string() +
                ":2:3: error: cannot load mesh: broken\n"
                " 2 |   second line\n"
                "   |   ^\n");
  fs::remove(file);
}

TEST(Diagnostics, AFileThatCannotBeReadGetsItsFirstLineOnly) {
  const std::vector<Diagnostic> d =
      one("/no/such/folder/scene.yaml", 4, 1, "gone", {"still noted"});
  EXPECT_EQ(formatDiagnostics(d),
            "/no/such/folder/scene.yaml:4:1: error: gone\n"
            "/no/such/folder/scene.yaml: note: still noted\n");
}

TEST(Diagnostics, AWholeFileDiagnosticHasNoLineAndColumn) {
  const std::vector<Diagnostic> d = one("missing.yaml", 0, 0, "no such scene file");
  EXPECT_EQ(formatDiagnostics(d), "missing.yaml: error: no such scene file\n");
  EXPECT_STREQ(SceneError(d).what(), "missing.yaml: error: no such scene file\n");
}

TEST(Diagnostics, SuggestALikelyTypoOnly) {
  const std::vector<std::string_view> names{"step", "linear", "catmull-rom"};
  EXPECT_EQ(didYouMean("catmul-rom", names), " (did you mean 'catmull-rom'?)");
  EXPECT_EQ(didYouMean("cubic", names), "");
  EXPECT_EQ(didYouMean("forarm", std::vector<std::string>{"base", "forearm"}),
            " (did you mean 'forearm'?)");
}

TEST(Diagnostics, ListNamesAsMessagesDo) {
  const std::vector<std::string_view> three{"m", "cm", "mm"};
  EXPECT_EQ(nameList(three), "m, cm or mm");
  EXPECT_EQ(nameList(three, ", "), "m, cm, mm");
  const std::vector<std::string_view> one{"deg"};
  EXPECT_EQ(nameList(one), "deg");
}

}  // namespace
}  // namespace articula::scene
