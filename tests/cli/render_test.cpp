// `articula render` end to end: the real executable, the real OSMesa context and assimp loader,
// on the example scenes of the repository.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "io/png.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace fs = std::filesystem;

namespace {

using articula::test::runShell;

std::string articula() { return articula::test::articulaExe() + " "; }
std::string scene(const char* name) { return (articula::test::sourcePath("scenes") / name).string(); }

fs::path freshDir(const std::string& name) { return articula::test::freshDir("render_test", name); }

// A scene in `dir` of one link carrying tests/data/meshes/ignored_texture.gltf, and the command
// line that renders its four frames into `out`.
std::string texturedScene(const fs::path& dir, const fs::path& out) {
  const fs::path meshes = articula::test::sourcePath("tests/data/meshes");
  std::ofstream(dir / "textured.yaml") << "articula: 1\nfigure:\n  links:\n    - name: box\n      meshes: [{file: "
                                       << (meshes / "ignored_texture.gltf").string() << "}]\n"
                                       << "animation: {fps: 30, duration: 0.1, channels: [{root: position.x, keys: [[0, 0], [0.1, 1]]}]}\n";
  return "render " + (dir / "textured.yaml").string() + " --allow-path " + meshes.string() +
         " --size 64x48 -o " + (out / "f_####.png").string();
}

std::string bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Every scene in scenes/ (found when the tests are listed), as a new user runs it: no flag, and
// no ARTICULA_ALLOW_PATH. Their meshes are in the asset library, outside their folder.
std::vector<std::string> exampleScenes() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(articula::test::sourcePath("scenes")))
    if (e.path().extension() == ".yaml") names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

class ExampleScene : public testing::TestWithParam<std::string> {};

TEST_P(ExampleScene, RendersAtASmallSizeWithNoFlag) {
  const fs::path dir = freshDir("example_" + GetParam());
  std::string out;
  const int code = runShell("env -u ARTICULA_ALLOW_PATH " + articula() + "render " + scene(GetParam().c_str()) +
                                " --size 160x120 --frames 0-2 -q -o " + (dir / "f_####.png").string(),
                            &out);
  ASSERT_EQ(code, 0) << out;
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"f_0000.png", "f_0001.png", "f_0002.png"}));
  EXPECT_GT(fs::file_size(dir / "f_0000.png"), 1000u);
}

INSTANTIATE_TEST_SUITE_P(Scenes, ExampleScene, testing::ValuesIn(exampleScenes()),
                         [](const testing::TestParamInfo<std::string>& p) {
                           std::string name = p.param.substr(0, p.param.find('.'));
                           std::replace(name.begin(), name.end(), '_', 'X');
                           return name;
                         });

TEST(ExampleScenes, AreAllThere) {
  // The list above is read from the folder: a lost folder must not pass as "no scenes".
  EXPECT_GE(exampleScenes().size(), 6u);
}

TEST(Render, AFrameIsTheSameFileAloneInARangeAndInAnotherRun) {
  const fs::path a = freshDir("alone"), b = freshDir("range");
  std::string out;
  ASSERT_EQ(runShell(articula() + "render " + scene("walker.yaml") + " --size 200x150 --frames 7 -q -o " +
                     (a / "f_####.png").string(), &out), 0) << out;
  ASSERT_EQ(runShell(articula() + "render " + scene("walker.yaml") + " --size 200x150 --frames 5-9 -q -o " +
                     (b / "f_####.png").string(), &out), 0) << out;
  EXPECT_EQ(bytes(a / "f_0007.png"), bytes(b / "f_0007.png"));
  ASSERT_EQ(runShell(articula() + "render " + scene("walker.yaml") + " --size 200x150 --frames 7 -q -o " +
                     (a / "g_####.png").string(), &out), 0) << out;
  EXPECT_EQ(bytes(a / "f_0007.png"), bytes(a / "g_0007.png"));
  // And a different frame is a different picture: the comparison above can fail.
  EXPECT_NE(bytes(b / "f_0006.png"), bytes(b / "f_0007.png"));
}

TEST(Render, SkipExistingKeepsOnlyFramesThisRenderWouldWrite) {
  const fs::path dir = freshDir("skip");
  const std::string render = articula() + "render " + scene("ur5.yaml") + " -o " + (dir / "f_####.png").string();
  std::string out;
  ASSERT_EQ(runShell(render + " --size 160x120 --frames 0-1 -q", &out), 0) << out;
  const std::string frame0 = bytes(dir / "f_0000.png");
  const auto frame0Time = fs::file_time_type::clock::now() - std::chrono::hours(1);
  fs::last_write_time(dir / "f_0000.png", frame0Time);
  std::ofstream(dir / "f_0001.png", std::ios::trunc) << "placeholder";  // not a frame of this render

  ASSERT_EQ(runShell(render + " --size 160x120 --frames 0-2 --skip-existing", &out), 0) << out;
  EXPECT_NE(out.find("skipping 1 frame already rendered"), std::string::npos) << out;
  EXPECT_NE(out.find("rendering 1 frame again that exist"), std::string::npos) << out;
  EXPECT_EQ(fs::last_write_time(dir / "f_0000.png"), frame0Time) << "frame 0 was written again";
  EXPECT_EQ(articula::io::readPng(dir / "f_0001.png").width, 160);
  EXPECT_TRUE(fs::exists(dir / "f_0002.png"));

  // Other settings: every frame is stale.
  ASSERT_EQ(runShell(render + " --size 200x150 --frames 0-2 --skip-existing", &out), 0) << out;
  EXPECT_NE(out.find("rendering 3 frames again"), std::string::npos) << out;
  EXPECT_EQ(articula::io::readPng(dir / "f_0000.png").width, 200);
  EXPECT_NE(bytes(dir / "f_0000.png"), frame0);
}

TEST(Render, AnUnwritableOutputFolderIsAnEnvironmentError) {
  const fs::path dir = freshDir("unwritable");
  std::ofstream(dir / "file") << "x";  // a file where the output folder should be
  std::string out;
  const int code = runShell(articula() + "render " + scene("ur5.yaml") + " --size 160x120 --frames 0 -o " +
                            (dir / "file" / "f_####.png").string(), &out);
  EXPECT_EQ(code, 3) << out;
  EXPECT_NE(out.find("output: cannot create the folder '" + (dir / "file").string() + "'"), std::string::npos) << out;
}

TEST(Render, ASignalStopsCleanlyAndARerunCompletesTheSameSequence) {
  const fs::path full = freshDir("signal_full"), cut = freshDir("signal_cut");
  std::string out;
  const std::string common = "render " + scene("walker.yaml") + " --size 320x240 --frames 0-39 -q -o ";
  ASSERT_EQ(runShell(articula() + common + (full / "f_####.png").string(), &out), 0) << out;

  const pid_t child = articula::test::startExecutable({"render", scene("walker.yaml"), "--size", "320x240", "--frames",
                                                        "0-39", "-q", "-o", (cut / "f_####.png").string()});
  ASSERT_GE(child, 0);
  // Wait until a few frames are written, then interrupt.
  for (int i = 0; i < 200 && std::distance(fs::directory_iterator(cut), fs::directory_iterator()) < 3; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(child, SIGTERM);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_NE(WEXITSTATUS(status), 0);
  for (const std::string& name : listing(cut)) EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
  const std::size_t written = listing(cut).size();
  EXPECT_LT(written, 40u) << "the signal came too late to interrupt anything";

  ASSERT_EQ(runShell(articula() + "render " + scene("walker.yaml") +
                     " --size 320x240 --frames 0-39 -q --skip-existing -o " + (cut / "f_####.png").string(), &out), 0) << out;
  ASSERT_EQ(listing(cut), listing(full));
  for (const std::string& name : listing(full)) EXPECT_EQ(bytes(full / name), bytes(cut / name)) << name;
}

TEST(Render, AMeshFeatureThatIsNotDrawnIsAWarningOnceAndAnErrorWithStrict) {
  const fs::path dir = freshDir("not_drawn");
  const std::string args = texturedScene(dir, dir);
  const std::string warning = (articula::test::sourcePath("tests/data/meshes") / "ignored_texture.gltf").string() +
                              ": warning: not drawn: texture '*0' (its meshes have no texture coordinates)\n";
  articula::test::ShellResult r = articula::test::capture(articula() + args + " 2>&1 >/dev/null");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  std::string out = r.output;
  EXPECT_EQ(out.find(warning), 0u) << "first, and once for four frames:\n" << out;
  EXPECT_EQ(out.find(warning, 1), std::string::npos) << out;
  r = articula::test::capture(articula() + args + " -q 2>&1 >/dev/null");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.output, "") << "--quiet hides warnings";
  fs::remove_all(dir / "strict");
  r = articula::test::capture(articula() + texturedScene(dir, dir / "strict") + " --strict 2>&1 >/dev/null");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(r.output, (articula::test::sourcePath("tests/data/meshes") / "ignored_texture.gltf").string() +
                     ": error: not drawn: texture '*0' (its meshes have no texture coordinates) (an error with --strict)\n");
  EXPECT_FALSE(fs::exists(dir / "strict")) << "nothing written";
}

}  // namespace
