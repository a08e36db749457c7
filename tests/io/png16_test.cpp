// 16-bit PNGs, as the depth, ids and normals passes are written: samples round-trip exactly in
// both byte orders' worth of values, grey and RGB, with their text chunks; anything else is
// refused with a message naming the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/png.hpp"

namespace articula::io {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// Every sample different, high and low bytes both used, and an asymmetric corner that shows a
// flipped row order or swapped bytes.
image::Image16 testImage16(int width, int height, int channels) {
  image::Image16 img(width, height, channels);
  for (std::size_t i = 0; i < img.samples.size(); ++i)
    img.samples[i] = static_cast<std::uint16_t>((i * 2654435761u) >> 16);
  img.pixel(0, 0)[0] = 0x0102;
  return img;
}

class Png16Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("articula_io_png16_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST(EncodePng16, GreyAndRgbRoundTripExactly) {
  for (const int channels : {1, 3}) {
    SCOPED_TRACE(std::to_string(channels) + " channels");
    const image::Image16 img = testImage16(37, 23, channels);
    const std::vector<std::uint8_t> bytes = encodePng16(img);
    EXPECT_EQ(bytes[24], 16);                     // IHDR bit depth
    EXPECT_EQ(bytes[25], channels == 1 ? 0 : 2);  // IHDR colour type: grey, RGB
    // PNG stores 16-bit samples big-endian: the first pixel's first sample is 01 02.
    EXPECT_EQ(decodePng16(bytes, "memory.png"), img);
  }
}

TEST(EncodePng16, EveryFilterAndLevelRoundTrips) {
  const image::Image16 img = testImage16(19, 11, 3);
  for (PngFilter filter : {PngFilter::None, PngFilter::Sub, PngFilter::Paeth, PngFilter::Adaptive})
    for (int level : {0, 1, 9}) {
      PngOptions options;
      options.filter = filter;
      options.level = level;
      EXPECT_EQ(decodePng16(encodePng16(img, options), "memory.png"), img);
    }
}

TEST(EncodePng16, RefusesOtherChannelCountsAndEmptyImages) {
  EXPECT_THROW(encodePng16(image::Image16()), std::invalid_argument);
  EXPECT_THROW(encodePng16(image::Image16(4, 4, 2)), std::invalid_argument);
  EXPECT_THROW(encodePng16(image::Image16(4, 4, 4)), std::invalid_argument);
}

TEST_F(Png16Files, AWrittenFileCarriesItsTextAndNoTemporaryIsLeft) {
  PngOptions options;
  options.text = {{"articula", "articula 0.1.0 render 0123456789abcdef"}, {"depth_kind", "planar"}};
  const image::Image16 img = testImage16(40, 30, 1);
  writePng16(img, dir_ / "frame_0001.depth.png", options);
  EXPECT_EQ(readPng16(dir_ / "frame_0001.depth.png"), img);
  EXPECT_EQ(readPngText(dir_ / "frame_0001.depth.png", "articula"), "articula 0.1.0 render 0123456789abcdef");
  EXPECT_EQ(readPngText(dir_ / "frame_0001.depth.png", "depth_kind"), "planar");
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) names.push_back(entry.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"frame_0001.depth.png"});
}

TEST_F(Png16Files, AFullDiskLeavesNothing) {
  PngOptions options;
  options.failAfterBytesForTesting = 10;
  EXPECT_THROW(writePng16(testImage16(40, 30, 1), dir_ / "frame.ids.png", options), EnvironmentError);
  EXPECT_TRUE(std::filesystem::is_empty(dir_));
}

TEST_F(Png16Files, ReadingAnEightBitPngIsInputErrorNamingTheFileAndWhatItIs) {
  image::Image rgb(4, 4);
  writePng(rgb, dir_ / "colour.png");
  try {
    readPng16(dir_ / "colour.png");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir_ / "colour.png").string() +
                                         ": not a 16-bit grey or RGB PNG (bit depth 8, colour type 2)");
  }
}

TEST_F(Png16Files, ReadingATruncatedOrMissingFileIsInputError) {
  const std::vector<std::uint8_t> bytes = encodePng16(testImage16(40, 30, 3));
  for (const std::size_t keep : {bytes.size() / 2, std::size_t{40}, std::size_t{8}, std::size_t{3}}) {
    SCOPED_TRACE("kept " + std::to_string(keep) + " bytes");
    try {
      decodePng16(std::span(bytes).first(keep), "cut.png");
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), StartsWith("cut.png: not a valid PNG: "));
    }
  }
  EXPECT_THROW(readPng16(dir_ / "missing.png"), InputError);
}

}  // namespace
}  // namespace articula::io
