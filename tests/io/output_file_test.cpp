// The one output writer (io/output_file.hpp) for what is not a PNG (tests/io/png_test.cpp has the
// PNG writer's failures: unwritable folders, a full disk, a folder in the file's place).
#include "io/output_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <span>
#include <sstream>
#include <string>
#include <utility>

#include "common/error.hpp"

namespace articula::io {
namespace {

namespace fs = std::filesystem;

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class OutputFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("articula-output-file-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFile, TextGoesIntoANewFolderAndReplacesTheOldFileWhole) {
  const fs::path path = dir_ / "a" / "b" / "robot.yaml";
  const std::string first = "articula: 1\n", second = "articula: 1\nfigure: {}\n";
  writeOutputFile(path, std::as_bytes(std::span(first)));
  EXPECT_EQ(readText(path), first);
  writeOutputFile(path, std::as_bytes(std::span(second)));
  EXPECT_EQ(readText(path), second);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(path.parent_path())) ++files;
  EXPECT_EQ(files, 1u) << "no temporary is left";
}

TEST_F(OutputFile, AFullDiskSaysTheSubsystemAndLeavesNothing) {
  const std::string text(1000, 'x');
  try {
    writeOutputFile(dir_ / "big.yaml", std::as_bytes(std::span(text)), {.failAfterBytesForTesting = 10});
    FAIL() << "no EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()), "output: cannot write '" + (dir_ / "big.yaml").string() + "': No space left on device");
  }
  EXPECT_TRUE(fs::is_empty(dir_));
}

// A device or a FIFO is never replaced by the rename (#19 item 1: `-o /dev/null` as root).
TEST_F(OutputFile, ADeviceOrAFifoIsRefusedAndLeftAsItIs) {
  const std::string text = "x";
  const fs::path fifo = dir_ / "pipe.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const auto& [path, kind] : {std::pair{fifo, "a FIFO"}, std::pair{fs::path("/dev/null"), "a character device"}}) {
    try {
      writeOutputFile(path, std::as_bytes(std::span(text)));
      FAIL() << "no InputError for " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "output: '" + path.string() + "' is " + kind +
                                           ", not a file articula writes: refusing to replace it (name a new or a regular file)");
    }
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++files;
  EXPECT_EQ(files, 1u) << "no temporary is left";
}

TEST(OutputFileTemporaries, AreRecognisedByNameAndProcess) {
  const std::string pid = std::to_string(::getpid());
  EXPECT_TRUE(isOwnTemporary("out/.frame_0001.png.tmp-" + pid + "-0"));
  EXPECT_TRUE(isOwnTemporary(".robot.yaml.tmp-" + pid + "-12"));
  EXPECT_FALSE(isOwnTemporary("out/frame_0001.png"));
  EXPECT_FALSE(isOwnTemporary(".frame_0001.png.tmp-" + pid + "-"));    // no counter
  EXPECT_FALSE(isOwnTemporary(".frame_0001.png.tmp-" + pid + "-1x"));  // not a counter
  EXPECT_FALSE(isOwnTemporary(".frame_0001.png.tmp-" + std::to_string(::getpid() + 1) + "-0"));  // another process's
  EXPECT_FALSE(isOwnTemporary("frame_0001.png.tmp-" + pid + "-0"));  // not hidden: not one of ours
}

}  // namespace
}  // namespace articula::io
