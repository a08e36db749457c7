// docs/scene-format.md documents every name a scene file may choose: each table the reader takes
// its names from (units, DH conventions, joint types, shapes, projections, interpolations,
// extrapolations) is checked against the page, so a name added to a table without its docs fails.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <string_view>

#include "scene/names.hpp"
#include "support/paths.hpp"

namespace articula::scene {
namespace {

std::string sceneFormatPage() {
  std::ifstream in(test::sourcePath("docs/scene-format.md"), std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Whether word appears in text as a whole name: not inside a longer name ("linear" inside
// "nonlinear", "m" inside "mm").
bool mentions(std::string_view text, std::string_view word) {
  auto isNameCharacter = [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '-';
  };
  for (std::size_t at = text.find(word); at != std::string_view::npos;
       at = text.find(word, at + 1)) {
    const bool startsName = at == 0 || !isNameCharacter(text[at - 1]);
    const std::size_t end = at + word.size();
    const bool endsName = end == text.size() || !isNameCharacter(text[end]);
    if (startsName && endsName) return true;
  }
  return false;
}

template <class Names>
void expectDocumented(const std::string& page, std::string_view table, const Names& names) {
  for (const std::string_view name : names)
    EXPECT_TRUE(mentions(page, name))
        << "docs/scene-format.md does not name the " << table << " '" << name << "'";
}

TEST(SceneFormatDocs, NamesEveryNameOfEveryTable) {
  const std::string page = sceneFormatPage();
  ASSERT_FALSE(page.empty()) << "cannot read docs/scene-format.md";
  expectDocumented(page, "length unit", namesOf(kLengthUnits));
  expectDocumented(page, "angle unit", namesOf(kAngleUnits));
  expectDocumented(page, "DH convention", namesOf(kDhConventions));
  expectDocumented(page, "joint type", kJointTypeNames);
  expectDocumented(page, "shape", namesOf(kShapes));
  expectDocumented(page, "projection", namesOf(kProjections));
  expectDocumented(page, "interpolation", interpolationNames());
  expectDocumented(page, "extrapolation", extrapolationNames());
}

TEST(SceneFormatDocs, TheCheckTellsANameFromAPartOfOne) {
  EXPECT_TRUE(mentions("length m|cm|mm", "m"));
  EXPECT_FALSE(mentions("length cm|mm", "m"));
  EXPECT_FALSE(mentions("a nonlinear curve", "linear"));
  EXPECT_FALSE(mentions("`cycle-offset`", "cycle"));
}

}  // namespace
}  // namespace articula::scene
