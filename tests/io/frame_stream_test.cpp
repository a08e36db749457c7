// Frames streamed to a pipe, as `articula render -o -` streams them to stdout: the exact bytes of
// each format, and a reader that goes away.
#include "io/frame_stream.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <string>
#include <thread>
#include <vector>

#include "common/error.hpp"

namespace articula::io {
namespace {

image::Image frame(int width, int height, int seed) {
  image::Image img(width, height);
  for (std::size_t i = 0; i < img.rgba.size(); ++i) img.rgba[i] = static_cast<std::uint8_t>(i * 7 + static_cast<std::size_t>(seed) * 13);
  return img;
}

// Everything written by `writes` into a pipe, as its reader sees it.
std::vector<std::uint8_t> streamed(StreamFormat format, const std::vector<image::Image>& frames, PngOptions png = {}) {
  int fds[2];
  EXPECT_EQ(::pipe(fds), 0);
  std::vector<std::uint8_t> bytes;
  std::thread reader([&] {
    std::uint8_t buffer[4096];
    ssize_t n = 0;
    while ((n = ::read(fds[0], buffer, sizeof buffer)) > 0) bytes.insert(bytes.end(), buffer, buffer + n);
  });
  {
    FrameStream stream(fds[1], "the pipe", format, png);
    for (const image::Image& f : frames) stream.write(f);
    stream.finish();
  }
  ::close(fds[1]);
  reader.join();
  ::close(fds[0]);
  return bytes;
}

TEST(FrameStream, RgbaIsThePixelsOneFrameAfterAnother) {
  const std::vector<image::Image> frames = {frame(5, 3, 1), frame(5, 3, 2)};
  std::vector<std::uint8_t> expected = frames[0].rgba;
  expected.insert(expected.end(), frames[1].rgba.begin(), frames[1].rgba.end());
  EXPECT_EQ(streamed(StreamFormat::Rgba, frames), expected);
}

TEST(FrameStream, RgbDropsAlpha) {
  const image::Image f = frame(4, 2, 3);
  std::vector<std::uint8_t> expected;
  for (std::size_t i = 0; i < f.rgba.size(); i += 4) expected.insert(expected.end(), &f.rgba[i], &f.rgba[i + 3]);
  EXPECT_EQ(streamed(StreamFormat::Rgb, {f}), expected);
}

TEST(FrameStream, PngIsWholePngFilesBackToBack) {
  PngOptions png;
  png.alpha = true;
  const std::vector<image::Image> frames = {frame(6, 4, 1), frame(6, 4, 2)};
  const std::vector<std::uint8_t> first = encodePng(frames[0], png), second = encodePng(frames[1], png);
  std::vector<std::uint8_t> expected = first;
  expected.insert(expected.end(), second.begin(), second.end());
  const std::vector<std::uint8_t> bytes = streamed(StreamFormat::Png, frames, png);
  EXPECT_EQ(bytes, expected);
  EXPECT_EQ(decodePng(std::span(bytes).first(first.size()), "first"), frames[0]);
}

TEST(FrameStream, AClosedReaderIsOutputClosedAndNoSignal) {
  struct sigaction standard {}, previous {};
  standard.sa_handler = SIG_DFL;  // SIGPIPE would end this test program
  sigaction(SIGPIPE, &standard, &previous);
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  FrameStream stream(fds[1], "stdout", StreamFormat::Rgba);
  try {
    stream.write(frame(8, 8, 0));
    FAIL() << "no error";
  } catch (const OutputClosed& e) {
    EXPECT_STREQ(e.what(), "stdout was closed by its reader");
  }
  ::close(fds[1]);
  sigaction(SIGPIPE, &previous, nullptr);
}

TEST(FrameStream, FormatsByName) {
  EXPECT_EQ(streamFormatNamed("rgba"), StreamFormat::Rgba);
  EXPECT_EQ(streamFormatNamed("rgb"), StreamFormat::Rgb);
  EXPECT_EQ(streamFormatNamed("png"), StreamFormat::Png);
  EXPECT_EQ(streamFormatNamed("RGB"), std::nullopt);
}

}  // namespace
}  // namespace articula::io
