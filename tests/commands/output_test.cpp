// The commands that write a file without drawing (curves, compare --diff, import), end to end:
// each creates its output's folder and writes through the one atomic writer, so a folder that
// cannot be created is the same exit 3 and message from each; and what `curves` says about the
// clip it plots. (render and preview are in tests/cli; import's folder in import_test.cpp.)
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/bad_corpus.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula::cli {
namespace {

namespace fs = std::filesystem;

// stdout, and the exit code; stderr is appended when asked.
test::ShellResult run(const std::string& args, bool withStderr = false) {
  return test::capture(test::articulaExe() + " " + args + (withStderr ? " 2>&1" : " 2>/dev/null"));
}

TEST(Curves, CreatesItsFolderAndLeavesOnlyThePng) {
  const fs::path dir = test::freshDir("output_test", "curves");
  const fs::path png = dir / "curves" / "arm" / "arm.png";
  const test::ShellResult r = run("curves " + test::arm().string() + " --size 640x360 -o " + png.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.rfind("articula: wrote " + png.string() + " (", 0), 0u) << r.output;
  EXPECT_EQ(test::listing(png.parent_path()), std::vector<std::string>{"arm.png"});
}

// The header names the clip's frames as render numbers them: 2 s at 30 fps has frames 0-60, and
// looping, 0-59 (frame 60 would be frame 0 again).
TEST(Curves, TheHeaderGivesTheFramesTheClipHas) {
  const fs::path dir = test::freshDir("output_test", "curves_header");
  const test::ShellResult once = run("curves " + test::arm().string() + " --size 640x360 -o " + (dir / "a.png").string());
  ASSERT_EQ(once.exitCode, 0) << once.output;
  EXPECT_EQ(once.output, "articula: wrote " + (dir / "a.png").string() +
                             " (2 curves; 0\u20132 s  \u00b7  30 fps  \u00b7  frames 0\u201360)\n");
  const fs::path looping = dir / "looping.yaml";
  std::ofstream(looping) << test::replaceAll(test::readText(test::arm()), "  duration: 2\n", "  duration: 2\n  loop: true\n");
  const test::ShellResult loop = run("curves " + looping.string() + " --size 640x360 -o " + (dir / "b.png").string());
  ASSERT_EQ(loop.exitCode, 0) << loop.output;
  EXPECT_EQ(loop.output, "articula: wrote " + (dir / "b.png").string() +
                             " (2 curves; 0\u20132 s  \u00b7  30 fps  \u00b7  frames 0\u201359)\n");
}

TEST(Compare, TheDiffImageGoesIntoANewFolder) {
  const fs::path dir = test::freshDir("output_test", "compare");
  const fs::path diff = dir / "diffs" / "ur5" / "diff.png";
  const std::string golden = (test::source() / "tests/golden").string();
  const test::ShellResult r = run("compare " + golden + "/ur5_0.png " + golden + "/ur5_40.png --diff " + diff.string());
  EXPECT_EQ(r.exitCode, 1) << r.output;  // two frames of a moving arm differ
  EXPECT_EQ(test::listing(diff.parent_path()), std::vector<std::string>{"diff.png"});
}

// A file where the folder should be: every writer refuses with the same message and exit code.
TEST(Output, AFolderThatCannotBeCreatedIsExitThreeFromEveryWriter) {
  const fs::path dir = test::freshDir("output_test", "cannot_create");
  std::ofstream(dir / "file") << "x";
  const fs::path blocked = dir / "file" / "sub";
  const std::string golden = (test::source() / "tests/golden").string();
  const std::vector<std::string> commands = {
      "curves " + test::arm().string() + " --size 320x180 -o " + (blocked / "c.png").string(),
      "compare " + golden + "/ur5_0.png " + golden + "/ur5_40.png --diff " + (blocked / "d.png").string(),
      "import " + (test::source() / "tests/data/urdf/legged.urdf").string() + " -o " + (blocked / "r.yaml").string(),
  };
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    const test::Outcome o = test::runExecutable(command);
    EXPECT_EQ(o.exitCode, 3) << o.err;
    EXPECT_EQ(o.err, "articula: error: output: cannot create the folder '" + blocked.string() + "': Not a directory\n");
  }
  EXPECT_EQ(test::listing(dir), std::vector<std::string>{"file"});
}

}  // namespace
}  // namespace articula::cli
