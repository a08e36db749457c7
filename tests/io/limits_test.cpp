// Files that are not what they seem (#19 items 8 and 11): a frame cut short that still has its
// stamp, a FIFO or a device where a file should be, temporaries that a killed process left, a
// retry under the same PID.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/input_file.hpp"
#include "io/output_file.hpp"
#include "io/png.hpp"
#include "io/read_file.hpp"

namespace articula::io {
namespace {

namespace fs = std::filesystem;

class Limits : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("articula_io_limits_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A stamped 16x8 PNG frame, as render writes one.
  fs::path frame(const std::string& name) const {
    image::Image img(16, 8);
    for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<std::uint8_t>(i * 7);
    PngOptions options;
    options.text = {{"articula", "articula test render 0123456789abcdef"}};
    writePng(img, dir_ / name, options);
    return dir_ / name;
  }
  static std::vector<char> bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  static void write(const fs::path& file, const std::vector<char>& content) {
    std::ofstream(file, std::ios::binary).write(content.data(), static_cast<std::streamsize>(content.size()));
  }
  std::vector<std::string> names() const {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(dir_)) found.push_back(e.path().filename().string());
    std::sort(found.begin(), found.end());
    return found;
  }
  fs::path dir_;
};

TEST_F(Limits, AWholeFrameIsWholeAndEveryCutOfItIsNot) {
  const fs::path file = frame("f.png");
  ASSERT_TRUE(isWholePng(file));
  const std::vector<char> whole = bytes(file);
  // Every length short of the whole: the stamp survives most cuts, the check does not.
  for (std::size_t length = 0; length < whole.size(); ++length) {
    write(dir_ / "cut.png", std::vector<char>(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(length)));
    EXPECT_FALSE(isWholePng(dir_ / "cut.png")) << "cut to " << length << " of " << whole.size() << " bytes";
  }
  EXPECT_EQ(readPngText(dir_ / "cut.png", "articula"), "articula test render 0123456789abcdef")
      << "a frame cut in its last chunk keeps its stamp: the stamp alone cannot tell";
}

TEST_F(Limits, ACorruptChunkOrBytesAfterTheEndAreNotAWholePng) {
  const std::vector<char> whole = bytes(frame("f.png"));
  for (std::size_t at : {std::size_t{12}, whole.size() / 2, whole.size() - 5}) {
    std::vector<char> flipped = whole;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x20);
    write(dir_ / "flipped.png", flipped);
    EXPECT_FALSE(isWholePng(dir_ / "flipped.png")) << "byte " << at << " changed";
  }
  std::vector<char> longer = whole;
  longer.push_back('x');
  write(dir_ / "longer.png", longer);
  EXPECT_FALSE(isWholePng(dir_ / "longer.png"));
  EXPECT_FALSE(isWholePng(dir_ / "missing.png"));
}

// A FIFO with no writer would block an open for reading forever; a device would be read forever.
TEST_F(Limits, AFifoOrADeviceInAFilesPlaceIsRefusedWithoutBlockingOrReading) {
  const fs::path fifo = dir_ / "f.png";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_FALSE(isWholePng(fifo));
  EXPECT_EQ(readPngText(fifo, "articula"), std::nullopt);
  for (const auto& [path, kind] : {std::pair{fifo, "a FIFO"}, std::pair{fs::path("/dev/zero"), "a character device"},
                                   std::pair{dir_, "a folder"}}) {
    try {
      (void)readFileBytes(path, "PNG");
      FAIL() << "no FileError for " << path;
    } catch (const FileError& e) {
      EXPECT_EQ(std::string(e.what()), path.string() + ": cannot read PNG: it is " + kind + ", not a regular file");
    }
  }
}

// What a killed run leaves (".NAME.tmp-PID-N") is removed for the files about to be written, if
// its process is gone or had this process's PID; a running process's and other files' are kept.
TEST_F(Limits, StaleTemporariesOfTheFilesAboutToBeWrittenAreRemoved) {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);  // a PID that no process has now
  const std::string dead = std::to_string(child), own = std::to_string(::getpid()), alive = std::to_string(::getppid());
  for (const std::string& name : {".f_0001.png.tmp-" + dead + "-0", ".f_0002.png.tmp-" + own + "-3",
                                  ".f_0003.png.tmp-" + alive + "-0", ".f_0009.png.tmp-" + dead + "-0",
                                  ".f_0001.png.tmp-" + dead + "-x", std::string("f_0001.png")})
    write(dir_ / name, {'x'});
  EXPECT_EQ(removeStaleTemporaries(dir_, {"f_0001.png", "f_0002.png", "f_0003.png"}), 2u);
  EXPECT_EQ(names(), (std::vector<std::string>{".f_0001.png.tmp-" + dead + "-x", ".f_0003.png.tmp-" + alive + "-0",
                                               ".f_0009.png.tmp-" + dead + "-0", "f_0001.png"}));
}

// PID 1 in a container, killed and started again: the temporaries it left have the names this
// run's first writes would take. The write takes the next free name instead of "File exists".
TEST_F(Limits, AStaleTemporaryWithThisProcesssPidIsNotInTheWay) {
  const std::string own = std::to_string(::getpid());
  for (int n = 0; n < 10; ++n) write(dir_ / (".x.yaml.tmp-" + own + "-" + std::to_string(n)), {'o', 'l', 'd'});
  const std::string text = "articula: 1\n";
  ASSERT_NO_THROW(writeOutputFile(dir_ / "x.yaml", std::as_bytes(std::span(text))));
  EXPECT_EQ(bytes(dir_ / "x.yaml"), std::vector<char>(text.begin(), text.end()));
  EXPECT_EQ(names().size(), 11u) << "the stale ones are the resumed render's to remove, not the writer's";
}

TEST_F(Limits, InputFilesAreToldApartByInodeThroughLinksAndDotDot) {
  write(dir_ / "a.png", {'a'});
  fs::create_directories(dir_ / "sub");
  fs::create_symlink(dir_ / "a.png", dir_ / "link.png");
  InputFiles inputs;
  inputs.add(dir_ / "a.png");
  inputs.add(dir_ / "missing.png");  // not there: no input
  for (const fs::path& same : {dir_ / "a.png", dir_ / "link.png", dir_ / "sub" / ".." / "." / "a.png"}) {
    try {
      inputs.refuse(same, "--diff");
      FAIL() << "no InputError for " << same;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "--diff '" + same.string() + "' is the input '" + (dir_ / "a.png").string() +
                                           "': articula does not write over what it reads (name another file)");
    }
  }
  EXPECT_NO_THROW(inputs.refuse(dir_ / "missing.png", "--diff"));
  EXPECT_NO_THROW(inputs.refuse(dir_ / "b.png", "--diff"));
}

TEST(InputFileLimit, IsOneGibibyte) {
  EXPECT_EQ(kMaxInputFileBytes, 1073741824u);
}

}  // namespace
}  // namespace articula::io
