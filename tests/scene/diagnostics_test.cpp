// Diagnostics name their own file: one in the file being parsed quotes the text in memory, one in
// another file quotes that file from disk, and one in a file that cannot be read prints its first
// line alone. Suggestions and lists of names have one wording.
#include <gtest/gtest.h>

#include <filesystem>
#include <algorithm>
#include <fstream>
#include <random>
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

// The full table, as closestMatch computed it before its work was bounded (issue 19 item 9).
std::size_t fullEditDistance(std::string_view a, std::string_view b) {
  std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
  for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i)
    for (std::size_t j = 1; j <= b.size(); ++j)
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1,
                          d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0u : 1u)});
  return d[a.size()][b.size()];
}

std::string fullClosestMatch(std::string_view word, const std::vector<std::string_view>& names) {
  std::string_view best;
  std::size_t bestDistance = std::string::npos;
  for (const std::string_view c : names) {
    const std::size_t d = fullEditDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return bestDistance <= std::max<std::size_t>(1, (word.size() + 2) / 3) ? std::string(best) : "";
}

TEST(Diagnostics, TheBandedSuggestionIsTheFullTablesSuggestion) {
  // Seeded words over a three-letter alphabet, so that many are within reach of each other and
  // ties and near misses are common; lengths 0 to 12.
  std::mt19937 random(19);
  auto word = [&] {
    std::string w(random() % 13, 'a');
    for (char& c : w) c = static_cast<char>('a' + random() % 3);
    return w;
  };
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::string> names(1 + random() % 8);
    for (std::string& n : names) n = word();
    const std::vector<std::string_view> views(names.begin(), names.end());
    const std::string w = word();
    ASSERT_EQ(closestMatch(w, views), fullClosestMatch(w, views)) << "word '" << w << "'";
  }
}

TEST(Diagnostics, ASuggestionsWorkIsBoundedWhateverTheNames) {
  // A 200 000-letter name with one letter changed: the full table has 4e10 entries (88 s, issue
  // 19); the comparison would take more than kSuggestionCells, so it is not made.
  const std::string name(200000, 'a');
  std::string typo = name;
  typo.back() = 'b';
  EXPECT_EQ(didYouMean(typo, std::vector<std::string>{name}), "");
  // Names within the budget are still compared after one that is not.
  EXPECT_EQ(didYouMean("forarm", std::vector<std::string>{name, "forearm"}),
            " (did you mean 'forearm'?)");
  // A million short names: the length window skips those that cannot be near without counting
  // them, and the first within reach is found.
  std::vector<std::string> many(1000000, "a_much_longer_name_than_the_word");
  many.push_back("forearm");
  EXPECT_EQ(didYouMean("forarm", many), " (did you mean 'forearm'?)");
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
