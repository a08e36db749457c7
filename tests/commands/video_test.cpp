// Video and stream outputs that fail before any frame is drawn (issue 15): no ffmpeg on the PATH
// is an environment error naming what to install, found before a GL context is made or a folder
// made; raw frames are not written to a terminal.
// The bad-input cases of video and stream options are in the bad corpus (video_*.args,
// stream_*.args, crf_*.args).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/bad_corpus.hpp"
#include "support/run_support.hpp"

namespace articula::test {
namespace {

TEST(Video, NoFfmpegOnThePathIsAnEnvironmentErrorBeforeAnyFrame) {
  const std::filesystem::path dir = freshDir("commands_video_test", "no_ffmpeg");
  for (const char* name : {"clip.mp4", "clip.webm", "clip.gif", "clip.apng", "clip.png"}) {
    const Outcome o = runExecutable(renderArgs(dir / "sub" / name, "0-9"), "PATH=/nonexistent");
    EXPECT_EQ(o.exitCode, 3) << name;
    EXPECT_EQ(o.err, "articula: error: video: writing '" + std::string(name) +
                         "' needs the ffmpeg program, which is not on PATH (Debian: apt-get install ffmpeg)\n");
  }
  EXPECT_EQ(listing(dir), std::vector<std::string>{}) << "not even the output folder";
}

TEST(Stream, ATerminalOnStdoutIsRefused) {
  // Raw frames would garble the terminal: exit 2 before anything is rendered.
  int terminal = -1, device = -1;
  ASSERT_EQ(::openpty(&terminal, &device, nullptr, nullptr, nullptr), 0);
  const std::filesystem::path errFile = freshDir("commands_video_test", "tty") / "stderr.txt";
  const int err = ::open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  ASSERT_GE(err, 0);
  const std::string exe = articulaExe(), scene = arm().string();  // before the fork: the child only execs
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    ::dup2(device, STDOUT_FILENO);
    ::dup2(err, STDERR_FILENO);
    ::execl(exe.c_str(), exe.c_str(), "render", scene.c_str(), "--frames", "0", "-o", "-", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  ::close(err);
  ::close(device);
  ::close(terminal);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2);
  EXPECT_EQ(readText(errFile),
            "articula: error: -o -: stdout is a terminal; pipe the frames into a program (| ffplay ..., | python3 ...) "
            "or redirect them to a file\n");
}

}  // namespace
}  // namespace articula::test
