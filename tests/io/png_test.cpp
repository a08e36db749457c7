#include "io/png.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "support/paths.hpp"

namespace articula::io {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A small picture with something in every channel, including varied alpha when asked.
image::Image testImage(int width, int height, bool varyAlpha, unsigned seed = 7) {
  image::Image img(width, height);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> noise(0, 7);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      p[0] = static_cast<std::uint8_t>((x * 255) / std::max(1, width - 1));
      p[1] = static_cast<std::uint8_t>((y * 255) / std::max(1, height - 1));
      p[2] = static_cast<std::uint8_t>(((x / 4 + y / 4) % 2) * 200 + noise(rng));
      p[3] = static_cast<std::uint8_t>(varyAlpha ? (x + 3 * y) % 256 : 255);
    }
  // An asymmetric marker in the top-left corner: catches a flipped row order.
  img.pixel(0, 0)[0] = 1;
  img.pixel(1, 0)[1] = 2;
  return img;
}

std::vector<std::uint8_t> readBytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> listFolder(const std::filesystem::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Each test writes into its own folder under the system's temporary folder.
class PngFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("articula_io_png_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    std::filesystem::permissions(dir_, std::filesystem::perms::owner_all, ec);
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path dir_;
};

TEST(EncodePng, RoundTripsRgbaExactly) {
  const image::Image img = testImage(37, 23, true);
  PngOptions options;
  options.alpha = true;
  const std::vector<std::uint8_t> bytes = encodePng(img, options);
  ASSERT_GT(bytes.size(), 33u);
  EXPECT_EQ(bytes[25], 6);  // IHDR colour type: RGBA
  EXPECT_EQ(decodePng(bytes, "memory.png"), img);
}

TEST(EncodePng, RgbDropsAlphaAndKeepsColour) {
  image::Image img = testImage(37, 23, true);
  const std::vector<std::uint8_t> bytes = encodePng(img, {});  // default: RGB
  EXPECT_EQ(bytes[25], 2);                                     // IHDR colour type: RGB
  for (std::size_t i = 3; i < img.rgba.size(); i += 4) img.rgba[i] = 255;
  EXPECT_EQ(decodePng(bytes, "memory.png"), img);
}

TEST(EncodePng, EveryFilterAndLevelRoundTrips) {
  const image::Image img = testImage(19, 11, true);
  for (PngFilter filter : {PngFilter::None, PngFilter::Sub, PngFilter::Up, PngFilter::Average,
                           PngFilter::Paeth, PngFilter::Adaptive})
    for (int level : {0, 1, 3, 6, 9}) {
      SCOPED_TRACE("filter " + std::to_string(static_cast<int>(filter)) + " level " +
                   std::to_string(level));
      PngOptions options;
      options.filter = filter;
      options.level = level;
      options.alpha = true;
      EXPECT_EQ(decodePng(encodePng(img, options), "memory.png"), img);
    }
}

TEST(EncodePng, IsDeterministic) {
  const image::Image img = testImage(64, 48, false);
  EXPECT_EQ(encodePng(img), encodePng(img));
}

TEST(EncodePng, OnePixel) {
  image::Image img(1, 1);
  img.rgba = {10, 20, 30, 40};
  PngOptions options;
  options.alpha = true;
  EXPECT_EQ(decodePng(encodePng(img, options), "memory.png"), img);
}

TEST(EncodePng, RejectsWhatTheCallerGotWrong) {
  EXPECT_THROW(encodePng(image::Image()), std::invalid_argument);
  PngOptions options;
  options.level = 10;
  EXPECT_THROW(encodePng(testImage(4, 4, false), options), std::invalid_argument);
  image::Image bad = testImage(4, 4, false);
  bad.rgba.pop_back();
  EXPECT_THROW(encodePng(bad), std::invalid_argument);
}

TEST_F(PngFiles, WriteThenReadGivesIdenticalPixels) {
  const image::Image img = testImage(50, 30, true);
  PngOptions options;
  options.alpha = true;
  writePng(img, dir_ / "frame_0001.png", options);
  EXPECT_EQ(readPng(dir_ / "frame_0001.png"), img);
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"frame_0001.png"});  // no temporary left
}

TEST_F(PngFiles, TextChunksAreWrittenAndReadBackWithoutTheImage) {
  PngOptions options;
  options.text = {{"articula", "articula 1.2.3 render 00ff"}, {"Comment", "second"}};
  const image::Image img = testImage(12, 9, false);
  writePng(img, dir_ / "stamped.png", options);
  EXPECT_EQ(readPngText(dir_ / "stamped.png", "articula"), "articula 1.2.3 render 00ff");
  EXPECT_EQ(readPngText(dir_ / "stamped.png", "Comment"), "second");
  EXPECT_EQ(readPngText(dir_ / "stamped.png", "Title"), std::nullopt);
  EXPECT_EQ(readPng(dir_ / "stamped.png"), img);  // the pixels are unchanged

  writePng(img, dir_ / "plain.png");
  EXPECT_EQ(readPngText(dir_ / "plain.png", "articula"), std::nullopt);
  std::ofstream(dir_ / "not.png", std::ios::binary) << "\x89PNG\r\n";  // cut inside the signature
  EXPECT_EQ(readPngText(dir_ / "not.png", "articula"), std::nullopt);
  EXPECT_EQ(readPngText(dir_ / "missing.png", "articula"), std::nullopt);
}

TEST(EncodePng, RefusesATextKeywordPngCannotHold) {
  PngOptions options;
  options.text = {{"", "x"}};
  EXPECT_THROW(encodePng(testImage(2, 2, false), options), std::invalid_argument);
  options.text = {{std::string(80, 'k'), "x"}};
  EXPECT_THROW(encodePng(testImage(2, 2, false), options), std::invalid_argument);
}

TEST_F(PngFiles, SyncedWriteWorksToo) {
  const image::Image img = testImage(20, 10, false);
  PngOptions options;
  options.sync = true;
  writePng(img, dir_ / "frame.png", options);
  EXPECT_EQ(readPng(dir_ / "frame.png"), img);
}

TEST_F(PngFiles, WriteReplacesAnExistingFile) {
  writePng(testImage(8, 8, false, 1), dir_ / "frame.png");
  const image::Image second = testImage(9, 7, false, 2);
  writePng(second, dir_ / "frame.png");
  EXPECT_EQ(readPng(dir_ / "frame.png"), second);
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"frame.png"});
}

TEST_F(PngFiles, WriteIntoAMissingFolderCreatesIt) {
  const std::filesystem::path path = dir_ / "no" / "such" / "frame.png";
  const image::Image img = testImage(8, 8, false);
  writePng(img, path);
  EXPECT_EQ(readPng(path), img);
  EXPECT_EQ(listFolder(dir_ / "no" / "such"), std::vector<std::string>{"frame.png"});
}

TEST_F(PngFiles, AFolderThatCannotBeCreatedIsEnvironmentErrorNamingIt) {
  std::ofstream(dir_ / "file") << "x";  // a file where the folder should be
  try {
    writePng(testImage(8, 8, false), dir_ / "file" / "sub" / "frame.png");
    FAIL() << "no EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()),
              "output: cannot create the folder '" + (dir_ / "file" / "sub").string() + "': Not a directory");
  }
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"file"});
}

TEST_F(PngFiles, WriteIntoAnUnwritableFolderIsEnvironmentError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes into read-only folders";
  std::filesystem::permissions(
      dir_, std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  const std::filesystem::path path = dir_ / "frame.png";
  try {
    writePng(testImage(8, 8, false), path);
    FAIL() << "no EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()),
              "png: cannot write '" + path.string() + "': Permission denied");
  }
  std::filesystem::permissions(dir_, std::filesystem::perms::owner_all);
  EXPECT_TRUE(listFolder(dir_).empty());
}

TEST_F(PngFiles, WriteOntoAFolderFailsAtTheRenameAndRemovesTheTemporary) {
  std::filesystem::create_directory(dir_ / "frame.png");
  try {
    writePng(testImage(8, 8, false), dir_ / "frame.png");
    FAIL() << "no EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_THAT(e.what(),
                StartsWith("png: cannot write '" + (dir_ / "frame.png").string() + "': "));
  }
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"frame.png"});
  EXPECT_TRUE(std::filesystem::is_directory(dir_ / "frame.png"));
}

TEST_F(PngFiles, FullDiskMidWriteLeavesTheOldFileAndNoTemporary) {
  const image::Image old = testImage(40, 30, false, 1);
  writePng(old, dir_ / "frame.png");
  const std::vector<std::uint8_t> oldBytes = readBytes(dir_ / "frame.png");

  PngOptions options;
  options.failAfterBytesForTesting = 100;
  const std::filesystem::path path = dir_ / "frame.png";
  try {
    writePng(testImage(40, 30, false, 2), path, options);
    FAIL() << "no EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()),
              "png: cannot write '" + path.string() + "': No space left on device");
  }
  EXPECT_EQ(readBytes(path), oldBytes);  // the rename never happened
  EXPECT_EQ(listFolder(dir_), std::vector<std::string>{"frame.png"});
}

TEST_F(PngFiles, FullDiskOnANewFileLeavesNothing) {
  PngOptions options;
  options.failAfterBytesForTesting = 0;
  EXPECT_THROW(writePng(testImage(40, 30, false), dir_ / "frame.png", options), EnvironmentError);
  EXPECT_TRUE(listFolder(dir_).empty());
}

TEST_F(PngFiles, FaultInjectionBoundaryIsTheFileSize) {
  const image::Image img = testImage(40, 30, false);
  const std::size_t size = encodePng(img).size();
  PngOptions options;
  options.failAfterBytesForTesting = size - 1;
  EXPECT_THROW(writePng(img, dir_ / "frame.png", options), EnvironmentError);
  EXPECT_TRUE(listFolder(dir_).empty());
  options.failAfterBytesForTesting = size;
  writePng(img, dir_ / "frame.png", options);
  EXPECT_EQ(readPng(dir_ / "frame.png"), img);
}

TEST_F(PngFiles, ReadingATruncatedPngIsInputErrorNamingTheFile) {
  writePng(testImage(40, 30, false), dir_ / "whole.png");
  std::vector<std::uint8_t> bytes = readBytes(dir_ / "whole.png");
  for (std::size_t keep : {bytes.size() / 2, std::size_t{40}, std::size_t{8}, std::size_t{3}}) {
    SCOPED_TRACE("kept " + std::to_string(keep) + " bytes");
    const std::filesystem::path cut = dir_ / "truncated.png";
    std::ofstream(cut, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(keep));
    try {
      readPng(cut);
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), StartsWith(cut.string() + ": not a valid PNG: "));
    }
  }
}

TEST_F(PngFiles, ReadingGarbageIsInputError) {
  std::ofstream(dir_ / "garbage.png", std::ios::binary)
      << "this is not a PNG file at all, just text";
  try {
    readPng(dir_ / "garbage.png");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith((dir_ / "garbage.png").string() + ": not a valid PNG: "));
  }
}

TEST_F(PngFiles, ReadingACorruptedPngIsInputError) {
  writePng(testImage(40, 30, false), dir_ / "frame.png");
  std::vector<std::uint8_t> bytes = readBytes(dir_ / "frame.png");
  bytes[bytes.size() / 2] ^= 0x5a;  // inside IDAT: the CRC no longer matches
  EXPECT_THROW(decodePng(bytes, "frame.png"), InputError);
}

TEST_F(PngFiles, ReadingAMissingFileIsInputErrorNamingTheFile) {
  const std::filesystem::path path = dir_ / "missing.png";
  try {
    readPng(path);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              path.string() + ": cannot read PNG: No such file or directory");
  }
}

TEST_F(PngFiles, ReadingAFolderIsInputError) {
  EXPECT_THROW(readPng(dir_), InputError);
}

// The image limit (io/image_limits.hpp) is checked from the header, before any allocation: a
// 69-byte file declaring 10000x10000 pixels (400 MB as RGBA) is refused by its size alone, and
// so is one wider than 32768 (tests/data/images/README.md says how they were made).
TEST(PngLimits, AHeaderOverTheLimitIsRefusedBeforeThePixels) {
  for (const auto& [file, expected] :
       {std::pair{"declares_10000x10000.png", "PNG is too large (10000x10000, 100000000 pixels): the limit is 67108864 "
                                              "pixels and 32768 on a side (ARTICULA_MAX_IMAGE_PIXELS raises the first, "
                                              "up to 1073741824)"},
        std::pair{"declares_40000x16.png", "PNG is too large (40000x16, 640000 pixels): the limit is 67108864 pixels "
                                           "and 32768 on a side (ARTICULA_MAX_IMAGE_PIXELS raises the first, up to "
                                           "1073741824)"}}) {
    const std::filesystem::path path = test::sourcePath("tests/data/images") / file;
    try {
      readPng(path);
      FAIL() << "no FileError for " << file;
    } catch (const FileError& e) {
      EXPECT_EQ(e.path(), path);
      EXPECT_EQ(e.reason(), expected);
    }
  }
}

// Sets an environment variable for one scope.
class ScopedVariable {
 public:
  ScopedVariable(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
  ~ScopedVariable() { ::unsetenv(name_); }
  ScopedVariable(const ScopedVariable&) = delete;
  ScopedVariable& operator=(const ScopedVariable&) = delete;

 private:
  const char* name_;
};

TEST(PngLimits, TheVariableSetsTheLimitAndABadValueIsAnInputError) {
  const std::vector<std::uint8_t> png = encodePng(testImage(16, 16, true));
  {
    const ScopedVariable limit("ARTICULA_MAX_IMAGE_PIXELS", "255");
    try {
      decodePng(png, "small.png");
      FAIL() << "no FileError";
    } catch (const FileError& e) {
      EXPECT_EQ(e.reason(), "PNG is too large (16x16, 256 pixels): the limit is 255 pixels and 32768 on a side "
                            "(ARTICULA_MAX_IMAGE_PIXELS raises the first, up to 1073741824)");
    }
    EXPECT_THROW(decodePng16(encodePng16(image::Image16(16, 16, 1)), "small16.png"), FileError);
  }
  {
    const ScopedVariable limit("ARTICULA_MAX_IMAGE_PIXELS", "256");
    EXPECT_EQ(decodePng(png, "small.png").width, 16);
  }
  for (const char* bad : {"", "0", "-5", "1e6", "12 ", "1073741825", "99999999999999999999999"}) {
    const ScopedVariable limit("ARTICULA_MAX_IMAGE_PIXELS", bad);
    try {
      decodePng(png, "small.png");
      FAIL() << "no InputError for '" << bad << "'";
    } catch (const FileError&) {
      FAIL() << "a FileError for '" << bad << "': the variable is not the file's fault";
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "ARTICULA_MAX_IMAGE_PIXELS='" + std::string(bad) +
                                           "' is not a number of pixels from 1 to 1073741824");
    }
  }
}

}  // namespace
}  // namespace articula::io
