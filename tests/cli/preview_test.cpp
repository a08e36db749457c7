// `articula preview` end to end: the real executable on a small file of every mesh format the
// loader claims, and on corrupt files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/png.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace fs = std::filesystem;

namespace {

using articula::test::runShell;

std::string mesh(const char* name) { return (articula::test::sourcePath("tests/data/meshes") / name).string(); }

fs::path freshDir(const std::string& name) { return articula::test::freshDir("preview_test", name); }

// One small file per format the loader claims (.obj .stl ascii and binary .ply .gltf .glb .dae .fbx).
const std::vector<const char*> kEveryFormat = {"box_ascii.stl",     "box_no_normals.stl", "box_indexed_no_normals.ply",
                                               "box_y_up.gltf",     "box_y_up.glb",       "box_z_up.dae",
                                               "box_cm_y_up.fbx",   "two_materials.obj"};

std::string files(const std::vector<const char*>& names) {
  std::string s;
  for (const char* n : names) {
    s += ' ';
    s += mesh(n);
  }
  return s;
}

TEST(Preview, EveryFormatGivesASheetAndExitsZero) {
  const fs::path dir = freshDir("every_format");
  const fs::path sheet = dir / "sheet.png";
  std::string out;
  const int code = runShell(articula::test::articulaExe() + " preview" + files(kEveryFormat) + " -o " + sheet.string(), &out);
  EXPECT_EQ(code, 0) << out;
  EXPECT_EQ(out.find("cannot load"), std::string::npos) << out;
  ASSERT_TRUE(fs::exists(sheet)) << out;
  const articula::image::Image image = articula::io::readPng(sheet);
  // 8 cells of 3 x 256 px views, three to a row: 3 rows.
  EXPECT_GT(image.width, 3 * 3 * 256);
  EXPECT_GT(image.height, 3 * 256);
  EXPECT_NE(out.find("sheet.png"), std::string::npos) << out;
}

TEST(Preview, ACorruptFileGetsACellExitsOneAndIsNamed) {
  const fs::path dir = freshDir("corrupt");
  const fs::path sheet = dir / "sub" / "sheet.png";  // the folder is created
  std::string out;
  const int code = runShell(articula::test::articulaExe() + " preview" + files({"box_ascii.stl", "truncated.stl", "garbage.glb"}) +
                                " --views 2 --cell-size 128 -o " + sheet.string(),
                            &out);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("truncated.stl"), std::string::npos) << out;
  EXPECT_NE(out.find("garbage.glb"), std::string::npos) << out;
  EXPECT_EQ(out.find("box_ascii.stl"), std::string::npos) << "only the failing files are named:\n" << out;
  ASSERT_TRUE(fs::exists(sheet)) << out;
  const articula::image::Image image = articula::io::readPng(sheet);
  EXPECT_EQ(image.width, 2 * 20 + 3 * 2 * 128 + 2 * 16);  // margins, three cells of two views, gaps
}

TEST(Preview, AMissingFileIsAFailedCellToo) {
  const fs::path dir = freshDir("missing");
  std::string out;
  const int code = runShell(articula::test::articulaExe() + " preview " + mesh("box_ascii.stl") + " " + (dir / "nope.stl").string() +
                                " --cell-size 64 -o " + (dir / "sheet.png").string(),
                            &out);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("nope.stl"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "sheet.png"));
}

TEST(Preview, TurntableWritesAFrameSequencePerFile) {
  const fs::path dir = freshDir("turntable");
  std::string out;
  const int code = runShell(articula::test::articulaExe() + " preview" + files({"box_ascii.stl", "box_y_up.glb"}) +
                                " --turntable " + dir.string() + " --frames 4 --cell-size 64",
                            &out);
  ASSERT_EQ(code, 0) << out;
  for (const char* stem : {"box_ascii", "box_y_up"}) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir / stem)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"frame_0000.png", "frame_0001.png", "frame_0002.png", "frame_0003.png"}));
  }
  // The box turns: a quarter turn later the view differs.
  EXPECT_NE(articula::io::readPng(dir / "box_ascii" / "frame_0000.png"),
            articula::io::readPng(dir / "box_ascii" / "frame_0001.png"));
  EXPECT_FALSE(fs::exists(dir / "preview.png"));
}

TEST(Preview, AFeatureThatIsNotDrawnIsAWarningAndWithStrictAFailedCell) {
  const fs::path dir = freshDir("not_drawn");
  const std::string command = articula::test::articulaExe() + " preview" + files({"box_ascii.stl", "ignored_lines.obj"}) +
                              " --views 1 --cell-size 64 -o " + (dir / "sheet.png").string();
  std::string out;
  EXPECT_EQ(runShell(command, &out), 0) << out;
  EXPECT_NE(out.find(mesh("ignored_lines.obj") + ": warning: not drawn: lines and points (1 mesh)\n"), std::string::npos)
      << out;
  EXPECT_EQ(runShell(command + " --strict", &out), 1) << out;
  EXPECT_NE(out.find("cannot load '" + mesh("ignored_lines.obj") + "': not drawn: lines and points (1 mesh) (an error with --strict)"),
            std::string::npos)
      << out;
}

TEST(Preview, TurntableWithACorruptFileExitsOne) {
  const fs::path dir = freshDir("turntable_corrupt");
  std::string out;
  const int code = runShell(articula::test::articulaExe() + " preview" + files({"box_ascii.stl", "garbage.glb"}) + " --turntable " +
                                dir.string() + " --frames 2 --cell-size 64",
                            &out);
  EXPECT_EQ(code, 1) << out;
  EXPECT_NE(out.find("garbage.glb"), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "box_ascii" / "frame_0001.png"));
}

// A name too long for its cell is cut in the middle, so its end stays readable: two files whose
// names differ only just before the extension give two different sheets (cut at the end, both
// labels would read "a_long_mesh_fi…" and the sheets would be the same).
TEST(Preview, ALongNameKeepsItsEnd) {
  const fs::path dir = freshDir("long_names");
  std::vector<articula::image::Image> sheets;
  for (const char* name : {"a_long_mesh_file_name_number_1.stl", "a_long_mesh_file_name_number_2.stl"}) {
    fs::copy_file(mesh("box_ascii.stl"), dir / name);
    const fs::path sheet = dir / (std::string(name) + ".png");
    std::string out;
    ASSERT_EQ(runShell(articula::test::articulaExe() + " preview " + (dir / name).string() +
                           " --views 1 --cell-size 128 -o " + sheet.string(),
                       &out),
              0)
        << out;
    sheets.push_back(articula::io::readPng(sheet));
  }
  EXPECT_NE(sheets[0], sheets[1]);
}

// A folder stands for the mesh files under it, recursively, in path order, whatever the case of
// their extension; other files and hidden ones are left out. Files and folders mix, in the order
// given. (The turntable mode says one line per file, in the sheet's order.)
TEST(Preview, AFolderIsSearchedRecursivelyInPathOrder) {
  const fs::path dir = freshDir("folder");
  const fs::path assets = dir / "assets";
  fs::create_directories(assets / "arm" / "wrist");
  fs::create_directories(assets / "legs");
  fs::create_directories(assets / ".git");
  fs::copy_file(mesh("box_ascii.stl"), assets / "legs" / "shin.stl");
  fs::copy_file(mesh("box_indexed_no_normals.ply"), assets / "arm" / "upper.ply");
  fs::copy_file(mesh("box_no_normals.stl"), assets / "arm" / "wrist" / "Flange.STL");
  fs::copy_file(mesh("box_ascii.stl"), assets / ".git" / "hidden.stl");
  fs::copy_file(mesh("box_ascii.stl"), assets / ".hidden.stl");
  std::ofstream(assets / "arm" / "upper.mtl") << "newmtl a\n";
  std::ofstream(assets / "README.md") << "the meshes\n";
  std::string out;
  ASSERT_EQ(runShell(articula::test::articulaExe() + " preview " + mesh("box_y_up.glb") + " " + assets.string() +
                         " --turntable " + (dir / "turntables").string() + " --frames 1 --cell-size 32",
                     &out),
            0)
      << out;
  std::vector<std::string> order;
  for (std::size_t at = out.find("preview: "); at != std::string::npos; at = out.find("preview: ", at + 1))
    order.push_back(out.substr(at + 9, out.find(" -> ", at) - at - 9));
  EXPECT_EQ(order, (std::vector<std::string>{mesh("box_y_up.glb"), (assets / "arm" / "upper.ply").string(),
                                             (assets / "arm" / "wrist" / "Flange.STL").string(),
                                             (assets / "legs" / "shin.stl").string()}))
      << out;
}

TEST(Preview, TheProjectsAssetFolderGivesASheetLikeCiMakes) {
  const fs::path dir = freshDir("assets");
  std::string out;
  EXPECT_EQ(runShell(articula::test::articulaExe() + " preview " + articula::test::sourcePath("assets").string() + "/ --cell-size 64 --views 1 -o " +
                         (dir / "assets.png").string(),
                     &out),
            0)
      << out;
  EXPECT_NE(out.find(" files, 0 failed, "), std::string::npos) << out;
  EXPECT_TRUE(fs::exists(dir / "assets.png"));
}

}  // namespace
