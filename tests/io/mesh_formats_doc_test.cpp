// The mesh formats are one table (io::kMeshFormats): the CLI's documentation must name each one.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "io/mesh_loader.hpp"
#include "support/paths.hpp"

namespace articula::io {
namespace {

TEST(MeshFormats, TheCliDocsNameEveryFormat) {
  std::ifstream file(test::sourcePath("docs/cli.md"));
  ASSERT_TRUE(file) << "cannot read docs/cli.md";
  std::stringstream text;
  text << file.rdbuf();
  // `articula preview`'s section lists them in the table's order, as its --help does.
  std::string list = meshFormatList(" ");
  list.insert(list.begin(), '`');
  list.push_back('`');
  EXPECT_NE(text.str().find(list), std::string::npos) << "docs/cli.md does not list the mesh formats as " << list;
}

TEST(MeshFormats, AreFoundByExtensionWhateverTheCase) {
  for (const MeshFormat& format : kMeshFormats) {
    std::string name = "a/mesh";
    for (const char c : format.extension) name += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    EXPECT_EQ(meshFormatOf(name), &format) << name;
  }
  EXPECT_EQ(meshFormatOf("mesh.3ds"), nullptr);
  EXPECT_EQ(meshFormatOf("mesh"), nullptr);
}

}  // namespace
}  // namespace articula::io
