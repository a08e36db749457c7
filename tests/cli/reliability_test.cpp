// Reliability, end to end, where a GL context is made (issue 7): every environment failure (an
// output folder that cannot be created or written, a disk that fills up mid-sequence) exits 3 with
// a message naming the path, leaves no partial PNG and keeps the frames already written intact; a
// signal stops a render cleanly. The render makes its context before its output folder, so even
// the folder cases need one. The cases without a context are in tests/commands/reliability_test.cpp.
//
// The full-disk and read-only cases mount a small tmpfs (root only; skipped where mounting is not
// permitted) and always unmount it.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "io/png.hpp"
#include "support/bad_corpus.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula::cli {
namespace {

namespace fs = std::filesystem;

using test::arm;
using test::listing;
using test::Outcome;
using test::readText;
using test::renderArgs;
using test::runExecutable;

// A fresh, empty folder in the build tree.
fs::path freshDir(const std::string& name) { return test::freshDir("reliability_test", name); }

// ---- Environment failures: exit 3, nothing partial
// -----------------------------------------------

bool isPng(const fs::path& p) {
  try {
    const image::Image image = io::readPng(p);
    return image.width == 160 && image.height == 120;
  } catch (const std::exception&) {
    return false;
  }
}

TEST(Reliability, AnOutputFolderThatCannotBeCreatedExitsThree) {
  const fs::path dir = freshDir("cannot_create");
  std::ofstream(dir / "file") << "x";  // a file where the folder should be
  const Outcome o = runExecutable(renderArgs(dir / "file" / "sub" / "f_####.png", "0"));
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, "articula: error: output: cannot create the folder '" +
                       (dir / "file" / "sub").string() + "': Not a directory\n");
  EXPECT_EQ(listing(dir), std::vector<std::string>{"file"});
}

// A tmpfs mounted for one test, unmounted by the destructor whatever happens in between.
class Tmpfs {
 public:
  Tmpfs(const fs::path& dir, const std::string& options, unsigned long flags = 0) : dir_(dir) {
    ::umount2(dir_.c_str(), MNT_DETACH);  // left over from a run that was killed
    fs::create_directories(dir_);
    if (::mount("tmpfs", dir_.c_str(), "tmpfs", flags, options.c_str()) == 0)
      mounted_ = true;
    else
      error_ = std::strerror(errno);
  }
  ~Tmpfs() {
    if (mounted_ && ::umount2(dir_.c_str(), 0) != 0) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  Tmpfs(const Tmpfs&) = delete;
  Tmpfs& operator=(const Tmpfs&) = delete;
  bool mounted() const { return mounted_; }
  const std::string& error() const { return error_; }
  bool remount(const std::string& options) {
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT, options.c_str()) == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
  std::string error_;
};

bool isMountPoint(const fs::path& dir) {
  const std::string mounts = readText("/proc/self/mounts");
  return mounts.find(" " + dir.string() + " ") != std::string::npos;
}

TEST(Reliability, AFullDiskStopsWithExitThreeAndKeepsTheFramesAlreadyWritten) {
  const fs::path reference = freshDir("full_disk_reference");
  const fs::path disk = freshDir("full_disk") / "mnt";
  ASSERT_EQ(runExecutable(renderArgs(reference / "f_####.png", "0-9")).exitCode, 0);
  {
    // 64 KiB: room for about four 160x120 frames of ~14 KB each.
    Tmpfs tmpfs(disk, "size=64k,mode=0755");
    if (!tmpfs.mounted())
      GTEST_SKIP() << "cannot mount a tmpfs here (" << tmpfs.error() << "); run as root";
    const Outcome o = runExecutable(renderArgs(disk / "f_####.png", "0-9"));
    EXPECT_EQ(o.exitCode, 3) << o.err;
    const std::string prefix = "articula: error: png: cannot write '" + disk.string() + "/f_00";
    EXPECT_EQ(o.err.rfind(prefix, 0), 0u) << o.err;
    EXPECT_NE(o.err.find(".png': No space left on device\n"), std::string::npos) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << "one message:\n" << o.err;

    const std::vector<std::string> written = listing(disk);
    EXPECT_GE(written.size(), 1u) << "the disk should have held a few frames";
    EXPECT_LT(written.size(), 10u) << "the disk should have filled up";
    for (const std::string& name : written) {
      EXPECT_EQ(name.find(".tmp"), std::string::npos) << "a partial file is left: " << name;
      EXPECT_TRUE(isPng(disk / name)) << name;
      EXPECT_EQ(readText(disk / name), readText(reference / name))
          << name << " differs from the reference";
    }
    // With room again, --skip-existing completes the very same sequence.
    ASSERT_TRUE(tmpfs.remount("size=1m"));
    const Outcome rerun = runExecutable(renderArgs(disk / "f_####.png", "0-9", "--skip-existing"));
    EXPECT_EQ(rerun.exitCode, 0) << rerun.err;
    EXPECT_EQ(listing(disk), listing(reference));
    for (const std::string& name : listing(reference))
      EXPECT_EQ(readText(disk / name), readText(reference / name)) << name;
  }
  EXPECT_FALSE(isMountPoint(disk)) << "the tmpfs is still mounted";
}

TEST(Reliability, AReadOnlyOutputFolderExitsThree) {
  const fs::path disk = freshDir("read_only") / "mnt";
  {
    Tmpfs tmpfs(disk, "size=64k", MS_RDONLY);
    if (!tmpfs.mounted())
      GTEST_SKIP() << "cannot mount a tmpfs here (" << tmpfs.error() << "); run as root";
    // Root may write into any folder whatever its mode; a read-only file system stops even root.
    const Outcome o = runExecutable(renderArgs(disk / "f_####.png", "0-2"));
    EXPECT_EQ(o.exitCode, 3) << o.err;
    EXPECT_EQ(o.err,
              "articula: error: output: cannot write into the folder '" + disk.string() + "'\n");
    EXPECT_EQ(listing(disk), std::vector<std::string>{});
  }
  EXPECT_FALSE(isMountPoint(disk));
}

TEST(Reliability, SigintStopsBetweenFramesAndKeepsEveryWrittenFrameWhole) {
  const fs::path cut = freshDir("sigint");
  const std::string scene = arm().string();
  const pid_t child = test::startExecutable(
      {"render", scene, "--size", "320x240", "--frames", "0-59", "-q", "-o", (cut / "f_####.png").string()});
  ASSERT_GE(child, 0);
  for (int i = 0; i < 400 && listing(cut).size() < 2; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  const std::vector<std::string> written = listing(cut);
  ASSERT_GE(written.size(), 1u);
  EXPECT_LT(written.size(), 60u) << "the signal came too late to interrupt anything";
  // Every file there is a whole frame, the same as an uninterrupted render of that frame.
  const fs::path reference = freshDir("sigint_reference");
  std::string frames;
  for (const std::string& name : written) {
    ASSERT_EQ(name.find(".tmp"), std::string::npos) << "a partial file is left: " << name;
    frames += (frames.empty() ? "" : ",") + std::to_string(std::stoi(name.substr(2, 4)));
  }
  ASSERT_EQ(runExecutable("render " + scene + " --size 320x240 -q --frames " + frames + " -o " +
                          (reference / "f_####.png").string())
                .exitCode,
            0);
  for (const std::string& name : written)
    EXPECT_EQ(readText(cut / name), readText(reference / name)) << name;
}

}  // namespace
}  // namespace articula::cli
