// #19 items 1, 7, 10 and 11 end to end, through the real executable, in the cases that need no GL
// context: an output that is one of the command's inputs, an input that is not a regular file, a
// stdout that cannot take the results, a file-size limit. Whole messages and exit codes.
// tests/cli/limits_test.cpp has the renders.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) { return freshDir("limits_test", name); }

// Two different PNG frames of the goldens, copied into `dir` as a.png and b.png.
void twoImages(const fs::path& dir) {
  fs::copy_file(sourcePath("tests/golden/ur5_0.png"), dir / "a.png");
  fs::copy_file(sourcePath("tests/golden/ur5_40.png"), dir / "b.png");
}

std::string refusal(const std::string& option, const fs::path& output, const fs::path& input) {
  return "articula: error: " + option + " '" + output.string() + "' is the input '" + input.string() +
         "': articula does not write over what it reads (name another file)\n";
}

// ---- item 1: an output that is an input ----

TEST(OutputOntoInput, CompareDiffNamingAnInputDirectlyThroughDotsOrALinkIsRefused) {
  const fs::path dir = fresh("compare_diff");
  twoImages(dir);
  fs::create_directories(dir / "sub");
  fs::create_symlink(dir / "a.png", dir / "link.png");
  const std::string before = fileBytes(dir / "b.png");
  const std::string inputs = (dir / "a.png").string() + " " + (dir / "b.png").string();
  for (const auto& [diff, input] : {std::pair{dir / "b.png", dir / "b.png"}, std::pair{dir / "sub/../b.png", dir / "b.png"},
                                    std::pair{dir / "link.png", dir / "a.png"}, std::pair{dir / "./a.png", dir / "a.png"}}) {
    const Outcome o = runExecutable("compare " + inputs + " --diff " + diff.string());
    EXPECT_EQ(o.exitCode, 2) << diff;
    EXPECT_EQ(o.err, refusal("--diff", diff, input));
  }
  EXPECT_EQ(fileBytes(dir / "b.png"), before);
  EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
}

TEST(OutputOntoInput, CompareReportOntoAnInputAndDiffFoldersOntoAnInputFolderAreRefused) {
  const fs::path dir = fresh("compare_report");
  twoImages(dir);
  fs::create_symlink(dir / "a.png", dir / "report.json");
  Outcome o = runExecutable("compare " + (dir / "a.png").string() + " " + (dir / "b.png").string() + " --report " +
                            (dir / "report.json").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, refusal("--report", dir / "report.json", dir / "a.png"));
  fs::create_directories(dir / "ref");
  fs::create_directories(dir / "act");
  fs::copy_file(dir / "a.png", dir / "ref" / "f.png");
  fs::copy_file(dir / "b.png", dir / "act" / "f.png");
  o = runExecutable("compare " + (dir / "ref").string() + " " + (dir / "act").string() + " --diff " + (dir / "act").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, refusal("--diff", dir / "act", dir / "act"));
  EXPECT_EQ(listing(dir / "act"), std::vector<std::string>{"f.png"});
}

TEST(OutputOntoInput, CurvesImportAndVisualizeDoNotWriteOverTheirInput) {
  const fs::path dir = fresh("siblings");
  fs::copy_file(arm(), dir / "arm.yaml");
  fs::copy_file(sourcePath("tests/data/urdf/legged.urdf"), dir / "legged.urdf");
  fs::copy(sourcePath("tests/data/urdf/meshes"), dir / "meshes");
  twoImages(dir);
  const std::string scene = fileBytes(dir / "arm.yaml"), urdf = fileBytes(dir / "legged.urdf");
  Outcome o = runExecutable("curves " + (dir / "arm.yaml").string() + " -o " + (dir / "arm.yaml").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, refusal("-o", dir / "arm.yaml", dir / "arm.yaml"));
  o = runExecutable("import " + (dir / "legged.urdf").string() + " -o " + (dir / "legged.urdf").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, refusal("-o", dir / "legged.urdf", dir / "legged.urdf"));
  o = runExecutable("visualize " + (dir / "a.png").string() + " -o " + (dir / "a.png").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, refusal("-o", dir / "a.png", dir / "a.png"));
  EXPECT_EQ(fileBytes(dir / "arm.yaml"), scene);
  EXPECT_EQ(fileBytes(dir / "legged.urdf"), urdf);
}

// Refused before a GL context is made.
TEST(OutputOntoInput, PreviewDoesNotWriteItsSheetOverAMesh) {
  const fs::path dir = fresh("preview");
  fs::copy_file(sourcePath("tests/data/meshes/box_ascii.stl"), dir / "box.stl");
  const std::string mesh = fileBytes(dir / "box.stl");
  const Outcome o = runExecutable("preview " + (dir / "box.stl").string() + " -o " + (dir / "box.stl").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, refusal("-o", dir / "box.stl", dir / "box.stl"));
  EXPECT_EQ(fileBytes(dir / "box.stl"), mesh);
}

// ---- item 11: inputs that are not regular files ----

std::string notAFile(const fs::path& path, const std::string& what, const std::string& kind) {
  return path.string() + ": error: cannot read " + what + ": it is " + kind + ", not a regular file\n";
}

TEST(InputsThatAreNotFiles, ASceneOrAUrdfThatIsAFifoADeviceOrAFolderIsRefusedBeforeReading) {
  const fs::path dir = fresh("scene_kinds");
  ASSERT_EQ(::mkfifo((dir / "fifo.yaml").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir / "fifo.urdf").c_str(), 0600), 0);
  fs::create_directories(dir / "folder.yaml");
  const std::vector<std::tuple<fs::path, std::string, std::string>> cases = {
      {dir / "fifo.yaml", "the scene file", "a FIFO"},
      {"/dev/zero", "the scene file", "a character device"},
      {dir / "folder.yaml", "the scene file", "a folder"},
      {dir / "fifo.urdf", "the URDF file", "a FIFO"}};
  for (const auto& [path, what, kind] : cases)
    for (const std::string& command : {std::string("render"), std::string("pose"), std::string("curves")}) {
      const std::string output = command == "pose" ? "" : " -o " + (dir / "out" / "f_####.png").string();
      const Outcome o = runExecutable(command + " " + path.string() + output, "timeout 20");
      EXPECT_EQ(o.exitCode, 2) << command << " " << path;
      EXPECT_EQ(o.err.substr(0, o.err.find('\n') + 1), notAFile(path, what, kind)) << command;
    }
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(InputsThatAreNotFiles, CompareAndPreviewInputsThatAreFifosOrDevicesAreRefused) {
  const fs::path dir = fresh("image_kinds");
  twoImages(dir);
  ASSERT_EQ(::mkfifo((dir / "fifo.png").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir / "fifo.stl").c_str(), 0600), 0);
  Outcome o = runExecutable("compare " + (dir / "fifo.png").string() + " " + (dir / "b.png").string(), "timeout 20");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, notAFile(dir / "fifo.png", "PNG", "a FIFO"));
  o = runExecutable("compare " + (dir / "a.png").string() + " /dev/zero", "timeout 20");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, notAFile("/dev/zero", "PNG", "a character device"));
  o = runExecutable("preview " + (dir / "fifo.stl").string() + " -o " + (dir / "sheet.png").string(), "timeout 20");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, notAFile(dir / "fifo.stl", "the mesh file", "a FIFO"));
  EXPECT_FALSE(fs::exists(dir / "sheet.png"));
}

// The scene's own check of the files it names (mesh_path.cpp) says it first, at the line.
TEST(InputsThatAreNotFiles, ATrajectoryOrAFigureUrdfThatIsAFifoIsALocatedError) {
  const fs::path dir = fresh("scene_files");
  ASSERT_EQ(::mkfifo((dir / "t.csv").c_str(), 0600), 0);
  ASSERT_EQ(::mkfifo((dir / "robot.urdf").c_str(), 0600), 0);
  std::ofstream(dir / "traj.yaml") << "articula: 1\nfigure:\n  links:\n    - name: base\n    - name: arm\n"
                                      "      joint: {name: j, type: revolute, axis: [0, 0, 1]}\n"
                                      "animation:\n  trajectory: t.csv\n";
  std::ofstream(dir / "urdf.yaml") << "articula: 1\nfigure: {urdf: robot.urdf}\n";
  Outcome o = runExecutable("pose " + (dir / "traj.yaml").string(), "timeout 20");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, (dir / "traj.yaml").string() + ":8:15: error: trajectory file 't.csv' is not a regular file (looked for " +
                       (dir / "t.csv").string() + ")\n 8 |   trajectory: t.csv\n   |               ^\n");
  o = runExecutable("pose " + (dir / "urdf.yaml").string(), "timeout 20");
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, (dir / "urdf.yaml").string() + ":2:16: error: URDF file 'robot.urdf' is not a regular file (looked for " +
                       (dir / "robot.urdf").string() + ")\n 2 | figure: {urdf: robot.urdf}\n   |                ^\n");
}

// ---- item 10: stdout ----

// The executable with stdout on `target` (a file name for the shell), stderr captured.
Outcome withStdout(const std::string& args, const std::string& target) {
  const ShellResult r = capture(articulaExe() + " " + args + " 2>&1 >" + target);
  return {r.exitCode, "", r.output};
}

TEST(Stdout, AFullDiskOnStdoutIsAnEnvironmentErrorForEveryCommandThatPrints) {
  const fs::path dir = fresh("stdout_full");
  twoImages(dir);
  for (const std::string& args : {"pose " + arm().string(), "compare " + (dir / "a.png").string() + " " + (dir / "b.png").string(),
                                 "import " + sourcePath("tests/data/urdf/legged.urdf").string(), std::string("--help"),
                                 std::string("--version")}) {
    const Outcome o = withStdout(args, "/dev/full");
    EXPECT_EQ(o.exitCode, 3) << args;
    EXPECT_EQ(o.err, "articula: error: stdout: No space left on device\n") << args;
  }
}

// A reader that has gone: write() fails with EPIPE (SIGPIPE is ignored), and the run ends as the
// shell reports a process SIGPIPE would have killed, 141, without a message to nobody.
TEST(Stdout, AClosedPipeOnStdoutEndsWith141AndNoMessage) {
  int pipeFds[2], errFds[2];
  ASSERT_EQ(::pipe(pipeFds), 0);
  ASSERT_EQ(::pipe(errFds), 0);
  ::close(pipeFds[0]);  // no reader, before the run starts: every write fails
  const pid_t child = startExecutable({"pose", arm().string()}, pipeFds[1], errFds[1]);
  ::close(pipeFds[1]);
  ::close(errFds[1]);
  std::string err;
  char buffer[256];
  for (ssize_t n; (n = ::read(errFds[0], buffer, sizeof buffer)) > 0;) err.append(buffer, static_cast<std::size_t>(n));
  ::close(errFds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
  EXPECT_EQ(WEXITSTATUS(status), 141);
  EXPECT_EQ(err, "");
}

// ---- item 7 (b): ulimit -f ----

// Past the file-size limit the kernel sends SIGXFSZ, which killed articula and left the
// temporary. Ignored, the write fails with EFBIG: exit 3, the file named, nothing left.
TEST(Limits, AFileSizeLimitIsAnEnvironmentErrorThatLeavesNothing) {
  const fs::path dir = fresh("fsize");
  const Outcome o = runExecutable("curves " + arm().string() + " -o " + (dir / "curves.png").string(), "prlimit --fsize=4096");
  EXPECT_EQ(o.exitCode, 3);
  EXPECT_EQ(o.err, "articula: error: png: cannot write '" + (dir / "curves.png").string() + "': File too large\n");
  EXPECT_EQ(listing(dir), std::vector<std::string>{});
}

}  // namespace
}  // namespace articula::test
