// Depth as EXR: read back with OpenEXR's own reader (not articula's), the channel, its type,
// the values to the bit, the line order and the header's attributes; written atomically.
#include "io/exr.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfStringAttribute.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace articula::io {
namespace {

class ExrFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("articula_io_exr_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

// Depths with fractions no 16-bit scale holds, zeros for nothing drawn, and a marked corner.
image::DepthImage testDepth(int width, int height) {
  image::DepthImage depth(width, height, 1);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) depth.pixel(x, y)[0] = (x + y) % 5 == 0 ? 0.0f : 0.5f + 0.123457f * static_cast<float>(x) + 1e-3f * static_cast<float>(y);
  depth.pixel(0, 0)[0] = 3.14159f;
  return depth;
}

TEST_F(ExrFiles, OpenExrReadsBackTheFloatZChannelTopDownWithTheAttributes) {
  const image::DepthImage depth = testDepth(37, 23);
  ExrOptions options;
  options.attributes = {{"articula", "articula 0.1.0 render 0123456789abcdef"}, {"depth_kind", "planar"}};
  const std::filesystem::path path = dir_ / "frame_0001.depth.exr";
  writeExrDepth(depth, path, options);

  Imf::InputFile file(path.c_str());
  const Imf::Header& header = file.header();
  const Imath::Box2i window = header.dataWindow();
  EXPECT_EQ(window.min.x, 0);
  EXPECT_EQ(window.min.y, 0);
  ASSERT_EQ(window.max.x, 36);
  ASSERT_EQ(window.max.y, 22);
  EXPECT_EQ(header.lineOrder(), Imf::INCREASING_Y);
  const Imf::Channel* z = header.channels().findChannel("Z");
  ASSERT_NE(z, nullptr);
  EXPECT_EQ(z->type, Imf::FLOAT);
  int channels = 0;
  for (auto it = header.channels().begin(); it != header.channels().end(); ++it) ++channels;
  EXPECT_EQ(channels, 1);
  const auto* stamp = header.findTypedAttribute<Imf::StringAttribute>("articula");
  ASSERT_NE(stamp, nullptr);
  EXPECT_EQ(stamp->value(), "articula 0.1.0 render 0123456789abcdef");
  const auto* kind = header.findTypedAttribute<Imf::StringAttribute>("depth_kind");
  ASSERT_NE(kind, nullptr);
  EXPECT_EQ(kind->value(), "planar");

  std::vector<float> read(37 * 23, -1.0f);
  Imf::FrameBuffer frame;
  frame.insert("Z", Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(read.data()), sizeof(float), sizeof(float) * 37));
  file.setFrameBuffer(frame);
  file.readPixels(0, 22);
  EXPECT_EQ(read, depth.samples);  // bit for bit: ZIP is lossless
  EXPECT_EQ(read[0], 3.14159f);   // the first row is the top row

  EXPECT_EQ(readExrDepth(path), depth);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir_)) names.push_back(entry.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"frame_0001.depth.exr"});
}

TEST_F(ExrFiles, WritingWhereTheFolderCannotBeMadeIsAnEnvironmentErrorAndLeavesNothing) {
  std::ofstream(dir_ / "not-a-folder") << "x";  // a file where the frame's folder would go
  const std::filesystem::path path = dir_ / "not-a-folder" / "frame.depth.exr";
  try {
    writeExrDepth(testDepth(4, 4), path);
    FAIL() << "no EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("output: cannot create the folder '", 0), 0u) << e.what();
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir_), std::filesystem::directory_iterator()), 1);
}

TEST_F(ExrFiles, WritingIntoAMissingFolderCreatesIt) {
  writeExrDepth(testDepth(4, 4), dir_ / "missing" / "frame.depth.exr");
  EXPECT_TRUE(std::filesystem::exists(dir_ / "missing" / "frame.depth.exr"));
}

TEST_F(ExrFiles, ReadingSomethingElseIsInputErrorNamingTheFile) {
  std::ofstream(dir_ / "garbage.exr") << "not an EXR file";
  try {
    readExrDepth(dir_ / "garbage.exr");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind((dir_ / "garbage.exr").string() + ": not a valid EXR depth file: ", 0), 0u)
        << e.what();
  }
}

TEST(EncodeExr, RefusesEmptyAndMultiChannelImages) {
  EXPECT_THROW(encodeExrDepth(image::DepthImage()), std::invalid_argument);
  EXPECT_THROW(encodeExrDepth(image::DepthImage(2, 2, 3)), std::invalid_argument);
}

}  // namespace
}  // namespace articula::io
