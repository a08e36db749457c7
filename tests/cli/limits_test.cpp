// #19 items 7, 8, 10 and 11 in renders, through the real executable: an address-space cap and a
// file-size limit (setrlimit in the child, through prlimit), a resumed render after a kill, a FIFO
// in a frame's place, stderr and stdout into a pipe nobody reads, outputs onto inputs.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "io/png.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula::test {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) { return freshDir("cli_limits_test", name); }

// Every name in `dir` that is a temporary of the writer (".NAME.tmp-PID-N").
std::vector<std::string> temporaries(const fs::path& dir) {
  std::vector<std::string> found;
  for (const std::string& name : listing(dir))
    if (name.find(".tmp-") != std::string::npos) found.push_back(name);
  return found;
}

// Exit 3 with one line "articula: error: ...", the way every environment failure ends: no
// "terminate called", no signal.
void expectCleanEnvironmentError(const Outcome& o) {
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err.rfind("articula: error: ", 0), 0u) << o.err;
  EXPECT_EQ(o.err.find("terminate"), std::string::npos) << o.err;
}

// An address-space cap (ulimit -v): llvmpipe crashed on a failed allocation (caps of 250, 400 and
// 550 MiB) and the encoder's constructor called std::terminate (500 MiB). Below 1 GiB no context
// is asked for: exit 3 with one line saying so, and nothing written; 1.5 GiB renders.
TEST(Limits, AnAddressSpaceCapIsExitThreeWithAMessageNeverACrash) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: it cannot start under a cap";
#endif
  for (const int mib : {256, 400, 500, 550, 900}) {
    const fs::path dir = fresh("address_space_" + std::to_string(mib));
    const Outcome o = runExecutable(renderArgs(dir / "out" / "f_####.png", "0-2"), "prlimit --as=" + std::to_string(mib << 20));
    EXPECT_EQ(o.exitCode, 3) << mib;
    EXPECT_EQ(o.err, "articula: error: GL: the address space is limited to " + std::to_string(mib) +
                         " MiB (ulimit -v), less than the 1024 MiB a GL context needs here: Mesa's software "
                         "rasteriser crashes when an allocation fails; raise the limit or remove it\n");
    EXPECT_EQ(listing(dir), std::vector<std::string>{});
  }
  const fs::path dir = fresh("address_space_enough");
  const Outcome o = runExecutable(renderArgs(dir / "f_####.png", "0-2"), "prlimit --as=" + std::to_string(1536 << 20));
  EXPECT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(listing(dir).size(), 3u);
}

// The meshes load on a thread of their own while the GL context is made: when both fail, the
// mesh's error is the one reported (exit 2, as when the two ran in turn), not the machine's.
TEST(Limits, ABadMeshIsReportedBeforeAnAddressSpaceCapThatStopsTheContext) {
#ifdef __SANITIZE_ADDRESS__
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: it cannot start under a cap";
#endif
  const fs::path dir = fresh("bad_mesh_under_a_cap");
  const fs::path scene = sourcePath("tests/data/scenes/bad/mesh_truncated_stl.yaml");
  const Outcome o = runExecutable("render " + scene.string() + " --size 160x120 -q -o " +
                                      (dir / "out" / "f_####.png").string(),
                                  "prlimit --as=" + std::to_string(400 << 20));
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_NE(o.err.find("cannot load mesh"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("address space"), std::string::npos) << o.err;
  EXPECT_EQ(listing(dir), std::vector<std::string>{});
}

// ulimit -f: SIGXFSZ used to kill the render and leave the temporary. Now the write fails with
// EFBIG: exit 3 naming the frame, no temporary, the frames before it whole.
TEST(Limits, AFileSizeLimitStopsTheRenderCleanlyAndKeepsWholeFrames) {
  const fs::path dir = fresh("file_size");
  const Outcome o = runExecutable(renderArgs(dir / "f_####.png", "0-9", "--png-level 0"), "prlimit --fsize=40000");
  expectCleanEnvironmentError(o);
  EXPECT_NE(o.err.find("': File too large\n"), std::string::npos) << o.err;
  EXPECT_EQ(temporaries(dir), std::vector<std::string>{});
  for (const std::string& name : listing(dir)) EXPECT_TRUE(io::isWholePng(dir / name)) << name;
}

// A resumed render ends with only whole, current frames: a frame cut short (its stamp intact), a
// temporary a killed run left and one with a PID this run may have, then --skip-existing, gives
// the bytes of a clean render and nothing else.
TEST(Resume, SkipExistingRedoesACutFrameAndRemovesStaleTemporaries) {
  const fs::path clean = fresh("resume_clean"), resumed = fresh("resume");
  ASSERT_EQ(runExecutable(renderArgs(clean / "f_####.png", "0-5")).exitCode, 0);
  for (const std::string& name : listing(clean)) fs::copy_file(clean / name, resumed / name);
  const std::string cut = fileBytes(clean / "f_0003.png");
  fs::remove(resumed / "f_0003.png");
  std::ofstream(resumed / "f_0003.png", std::ios::binary) << cut.substr(0, cut.size() - 40);
  ASSERT_TRUE(io::readPngText(resumed / "f_0003.png", "articula")) << "the stamp survives the cut";
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  std::ofstream(resumed / (".f_0004.png.tmp-" + std::to_string(child) + "-0")) << "partial";
  fs::remove(resumed / "f_0004.png");
  const Outcome o = runExecutable(renderArgs(resumed / "f_####.png", "0-5", "--skip-existing"));
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(listing(resumed), listing(clean));
  for (const std::string& name : listing(clean)) EXPECT_EQ(fileBytes(resumed / name), fileBytes(clean / name)) << name;
}

// kill -9 in the middle of a render, then --skip-existing: the same frames as a clean render.
TEST(Resume, AfterKillNineSkipExistingEndsWithTheFramesOfACleanRender) {
  const fs::path clean = fresh("kill_clean"), killed = fresh("kill");
  ASSERT_EQ(runExecutable(renderArgs(clean / "f_####.png", "0-30")).exitCode, 0);
  const pid_t pid = startExecutable({"render", arm().string(), "--size", "160x120", "-q", "--frames", "0-30", "-o",
                                     (killed / "f_####.png").string()});
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(killed / "f_0005.png") && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  ::kill(pid, SIGKILL);
  ::waitpid(pid, nullptr, 0);
  const Outcome o = runExecutable(renderArgs(killed / "f_####.png", "0-30", "--skip-existing"));
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(listing(killed), listing(clean));
  for (const std::string& name : listing(clean)) EXPECT_EQ(fileBytes(killed / name), fileBytes(clean / name)) << name;
}

// readPngText opened the frame with a blocking open: a FIFO there hung the render forever.
TEST(Resume, AFifoInAFramesPlaceIsRefusedInsteadOfHanging) {
  const fs::path dir = fresh("fifo_frame");
  ASSERT_EQ(::mkfifo((dir / "f_0001.png").c_str(), 0600), 0);
  const Outcome o = runExecutable(renderArgs(dir / "f_####.png", "0-2", "--skip-existing"), "timeout 60");
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_EQ(o.err, "articula: error: png: '" + (dir / "f_0001.png").string() +
                       "' is a FIFO, not a file articula writes: refusing to replace it (name a new or a regular file)\n");
  EXPECT_TRUE(fs::is_fifo(dir / "f_0001.png"));
}

// A render's outputs never replace its inputs: a sidecar name that is the scene, a frame that is
// a reference of --reference (only --update-reference writes references).
TEST(OutputOntoInput, ARenderDoesNotWriteOverItsSceneOrItsReferences) {
  const fs::path dir = fresh("render_inputs");
  fs::copy_file(arm(), dir / "arm.yaml");
  fs::create_symlink(dir / "arm.yaml", dir / "s_0000.json");
  Outcome o = runExecutable("render " + (dir / "arm.yaml").string() + " --size 160x120 -q --frames 0 --sidecar -o " +
                            (dir / "f_####.png").string() + " --pass-output sidecar=" + (dir / "s_####.json").string());
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, "articula: error: --pass-output '" + (dir / "s_0000.json").string() + "' is the input '" +
                       (dir / "arm.yaml").string() + "': articula does not write over what it reads (name another file)\n");
  EXPECT_EQ(fileBytes(dir / "arm.yaml"), fileBytes(arm()));
  ASSERT_EQ(runExecutable(renderArgs(dir / "ref" / "f_####.png", "0-1", "--reference " + (dir / "ref").string() +
                                                                       " --update-reference")).exitCode, 0);
  o = runExecutable(renderArgs(dir / "ref" / "f_####.png", "0-1", "--reference " + (dir / "ref").string()));
  EXPECT_EQ(o.exitCode, 2);
  EXPECT_EQ(o.err, "articula: error: -o '" + (dir / "ref" / "f_0000.png").string() + "' is the input '" +
                       (dir / "ref" / "f_0000.png").string() +
                       "': articula does not write over what it reads (name another file)\n");
}

// The executable with stdout and stderr on pipes whose reading ends are closed before it starts
// (`render ... 2>&1 | head -1` once head has gone): returns how it ended.
int withClosedPipes(const std::vector<std::string>& args) {
  int out[2], err[2];
  if (::pipe(out) != 0 || ::pipe(err) != 0) return -1;
  ::close(out[0]);
  ::close(err[0]);
  const pid_t child = startExecutable(args, out[1], err[1]);
  ::close(out[1]);
  ::close(err[1]);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// SIGPIPE killed a render whose stderr went into `head`. The messages are best effort; the
// frames are the render's work and are all written.
TEST(Stdout, ARenderWhoseStderrReaderHasGoneFinishesItsFrames) {
  const fs::path dir = fresh("stderr_pipe");
  EXPECT_EQ(withClosedPipes({"render", arm().string(), "--size", "160x120", "--frames", "0-3", "-o",
                             (dir / "f_####.png").string()}),
            0);
  EXPECT_EQ(listing(dir), (std::vector<std::string>{"f_0000.png", "f_0001.png", "f_0002.png", "f_0003.png"}));
}

TEST(Stdout, GlInfoOnAFullDiskIsAnEnvironmentError) {
  const ShellResult r = capture("env -u ARTICULA_GL " + articulaExe() + " gl-info 2>&1 >/dev/full");
  EXPECT_EQ(r.exitCode, 3);
  EXPECT_EQ(r.output, "articula: error: stdout: No space left on device\n");
}

// The overrides Mesa survives are not refused: a GLSL version of 3.30 or more, an extension
// turned off that OpenGL 3.3 does not include.
TEST(Limits, MesaOverridesThatMesaSurvivesStillRender) {
  for (const std::string env : {"MESA_GLSL_VERSION_OVERRIDE=330", "MESA_EXTENSION_OVERRIDE=-GL_EXT_texture_filter_anisotropic"}) {
    const fs::path dir = fresh("harmless_override");
    const Outcome o = runExecutable(renderArgs(dir / "f_####.png", "0"), "env -u ARTICULA_GL " + env);
    EXPECT_EQ(o.exitCode, 0) << env << "\n" << o.err;
    EXPECT_EQ(listing(dir), std::vector<std::string>{"f_0000.png"});
  }
}

}  // namespace
}  // namespace articula::test
