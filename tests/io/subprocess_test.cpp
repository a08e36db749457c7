// Running a child process (the video writer's ffmpeg) with real programs: finding it on a PATH,
// its exit status and output, a child that stops reading, and a program that cannot start.
#include "io/subprocess.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "support/run_support.hpp"

namespace articula::io {
namespace {

namespace fs = std::filesystem;

TEST(FindProgram, TakesTheFirstFolderOnThePathThatHasIt) {
  const fs::path dir = test::freshDir("subprocess_test", "path");
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  for (const char* folder : {"a", "b"}) {
    std::ofstream(dir / folder / "tool") << "#!/bin/sh\n";
    fs::permissions(dir / folder / "tool", fs::perms::owner_all);
  }
  std::ofstream(dir / "plain") << "not executable\n";
  EXPECT_EQ(findProgram("tool", (dir / "missing").string() + ":" + (dir / "b").string() + ":" + (dir / "a").string()),
            dir / "b" / "tool");
  EXPECT_EQ(findProgram("plain", dir.string()), std::nullopt) << "not executable";
  EXPECT_EQ(findProgram("a", dir.string()), std::nullopt) << "a folder is no program";
  EXPECT_EQ(findProgram("tool", ""), std::nullopt);
  EXPECT_EQ(findProgram((dir / "a" / "tool").string(), ""), dir / "a" / "tool") << "a path is taken as it is";
  EXPECT_EQ(findProgram("sh", "/nonexistent:/bin"), fs::path("/bin/sh"));
}

TEST(ChildProcess, GivesItsExitStatusAndWhatItPrinted) {
  ChildProcess child("/bin/sh", {"sh", "-c", "wc -c; echo problem >&2; exit 3"}, "test");
  const std::string input = "twelve bytes";
  ASSERT_TRUE(child.write(std::span(reinterpret_cast<const std::uint8_t*>(input.data()), input.size())));
  const ChildProcess::Status status = child.wait();
  EXPECT_TRUE(status.exited);
  EXPECT_EQ(status.code, 3);
  EXPECT_FALSE(status.success());
  EXPECT_EQ(status.text(), "exit status 3");
  EXPECT_EQ(child.output(), "12\n");
  EXPECT_EQ(child.errorOutput(), "problem\n");
  EXPECT_EQ(child.errorOutput(4), "lem\n") << "the last bytes";
}

TEST(ChildProcess, AChildThatStopsReadingMakesWriteReturnFalseWithoutSigpipe) {
  // SIGPIPE at its default disposition would kill this test program: writeAll must not raise it.
  struct sigaction standard {}, previous {};
  standard.sa_handler = SIG_DFL;
  sigaction(SIGPIPE, &standard, &previous);
  ChildProcess child("/bin/sh", {"sh", "-c", "exit 0"}, "test");
  const std::vector<std::uint8_t> block(1 << 16, 7);
  bool accepted = true;
  for (int i = 0; i < 1000 && accepted; ++i) accepted = child.write(block);  // 64 MB: more than any pipe holds
  EXPECT_FALSE(accepted);
  EXPECT_TRUE(child.wait().success());
  sigset_t pending;
  sigpending(&pending);
  EXPECT_FALSE(sigismember(&pending, SIGPIPE)) << "no SIGPIPE left pending";
  sigaction(SIGPIPE, &previous, nullptr);
}

TEST(ChildProcess, KillEndsIt) {
  ChildProcess child("/bin/sleep", {"sleep", "600"}, "test");
  child.kill();
  const ChildProcess::Status status = child.wait();
  EXPECT_FALSE(status.exited);
  EXPECT_EQ(status.signal, SIGKILL);
  EXPECT_EQ(status.text(), "killed by signal 9");
}

TEST(ChildProcess, AProgramThatCannotBeExecutedIsAnEnvironmentError) {
  const fs::path dir = test::freshDir("subprocess_test", "cannot_exec");
  std::ofstream(dir / "not_a_program") << "data\n";
  try {
    ChildProcess child(dir / "not_a_program", {"x"}, "video");
    FAIL() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()), "video: cannot start '" + (dir / "not_a_program").string() + "': Permission denied");
  }
}

}  // namespace
}  // namespace articula::io
