// The video writer with the real ffmpeg, read back with the real ffprobe: each format's frame
// count, rate, size and duration, the first frame against the frame written (PSNR for the lossy
// formats, exact for APNG), odd sizes, a failing ffmpeg, an abandoned video, and finding ffmpeg.
#include "io/video_writer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "image/compare.hpp"
#include "io/frame_stream.hpp"
#include "support/bad_corpus.hpp"
#include "support/video.hpp"

namespace articula::io {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;

// A frame of a small synthetic clip, smooth as renders are: a vertical gradient, a disc with an
// anti-aliased edge that moves one step a frame, and a fixed bar; alpha varies across the frame
// when asked. (Hard edges between saturated colours would measure 4:2:0 chroma, not the encoder:
// even lossless H.264 in yuv420p gives them under 35 dB.)
image::Image clipFrame(int width, int height, int frame, bool varyAlpha = false) {
  image::Image img(width, height);
  const double cx = 20 + 3.0 * frame, cy = height / 2.0, r = height / 5.0;
  const auto mix = [](int a, int b, double t) { return static_cast<std::uint8_t>(std::lround(a + (b - a) * t)); };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      const double cover = std::clamp(r - std::hypot(x - cx, y - cy) + 0.5, 0.0, 1.0);
      const bool bar = x > width * 3 / 4 && x < width * 3 / 4 + 10;
      const int background[3] = {bar ? 70 : 60 + y / 2, bar ? 110 : 80 + y / 3, bar ? 90 : 120 + y / 4};
      const int disc[3] = {200, 140, 90};
      for (int c = 0; c < 3; ++c) p[c] = mix(background[c], disc[c], cover);
      p[3] = varyAlpha ? mix((x * 255) / std::max(1, width - 1), 255, cover) : 255;
    }
  return img;
}

std::string searchPath() {
  const char* path = std::getenv("PATH");
  return path ? path : "";
}

class VideoFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(test::haveFfmpeg());
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = test::freshDir("video_writer_test", info->name());
  }
  // Writes `frames` frames of clipFrame into dir_/name and returns its path.
  fs::path write(const std::string& name, VideoSettings settings, int frames) {
    settings.ffmpeg = findVideoEncoder(settings.format, searchPath());
    const fs::path path = dir_ / name;
    VideoWriter writer(path, settings);
    for (int f = 0; f < frames; ++f) writer.write(clipFrame(settings.width, settings.height, f, settings.alpha));
    writer.finish();
    return path;
  }
  static VideoSettings settings(VideoFormat format, int width = 160, int height = 120, double fps = 30) {
    VideoSettings s;
    s.format = format;
    s.width = width;
    s.height = height;
    s.fps = fps;
    return s;
  }
  fs::path dir_;
};

TEST_F(VideoFiles, Mp4IsH264At30FpsWithTheFramesWritten) {
  const fs::path path = write("clip.mp4", settings(VideoFormat::Mp4), 30);
  const test::VideoProbe p = test::probeVideo(path);
  EXPECT_EQ(p.summary(), "h264 yuv420p 160x120, 30 frames at 30/1 fps, 1.000 s");
  EXPECT_EQ(p.rFrameRate, "30/1");
  // At the default quality (crf 18), each frame as written within 35 dB.
  for (int f : {0, 29}) {
    const image::CompareResult c = image::compare(clipFrame(160, 120, f), test::decodeVideoFrame(path, f, dir_));
    EXPECT_TRUE(c.sameSize);
    EXPECT_GE(c.psnr, 35.0) << "frame " << f;
  }
  EXPECT_EQ(test::listing(dir_), (std::vector<std::string>{"clip.mp4", "decoded_0.png", "decoded_29.png"}))
      << "the temporary file is gone";
}

TEST_F(VideoFiles, WebmIsVp9) {
  const fs::path path = write("clip.webm", settings(VideoFormat::Webm), 15);
  EXPECT_EQ(test::probeVideo(path).summary(), "vp9 yuv420p 160x120, 15 frames at 30/1 fps, 0.500 s");
  EXPECT_GE(image::compare(clipFrame(160, 120, 0), test::decodeVideoFrame(path, 0, dir_)).psnr, 35.0);
}

TEST_F(VideoFiles, GifHasTheClipsFramesAndRate) {
  // 25 fps: GIF counts delays in hundredths of a second, so 25 fps is exact (30 is not).
  const fs::path path = write("clip.gif", settings(VideoFormat::Gif, 160, 120, 25), 30);
  EXPECT_EQ(test::probeVideo(path).summary(), "gif bgra 160x120, 30 frames at 25/1 fps, 1.200 s");
  // 256 colours from the whole clip, dithered: close, not exact.
  EXPECT_GE(image::compare(clipFrame(160, 120, 0), test::decodeVideoFrame(path, 0, dir_)).psnr, 30.0);
}

TEST_F(VideoFiles, ApngIsLossless) {
  const fs::path path = write("clip.apng", settings(VideoFormat::Apng), 12);
  const test::VideoProbe p = test::probeVideo(path);
  EXPECT_EQ(p.summary(), "apng rgb24 160x120, 12 frames at 30/1 fps, no duration");
  EXPECT_NEAR(p.lastFrameTime, 11 / 30.0, 1e-3);
  EXPECT_EQ(test::decodeVideoFrame(path, 0, dir_), clipFrame(160, 120, 0));
  EXPECT_EQ(test::decodeVideoFrame(path, 11, dir_), clipFrame(160, 120, 11));
}

// The colour of a pixel with alpha 0 is no colour: ffmpeg's APNG may drop it (it does for some
// frames); every other pixel must come back exactly.
image::Image withoutHiddenColour(image::Image img) {
  for (std::size_t i = 0; i < img.rgba.size(); i += 4)
    if (img.rgba[i + 3] == 0) img.rgba[i] = img.rgba[i + 1] = img.rgba[i + 2] = 0;
  return img;
}

TEST_F(VideoFiles, ApngKeepsTransparency) {
  VideoSettings s = settings(VideoFormat::Apng);
  s.alpha = true;
  const fs::path path = write("clip.apng", s, 3);
  EXPECT_EQ(test::probeVideo(path).pixFmt, "rgba");
  for (int f = 0; f < 3; ++f)
    EXPECT_EQ(withoutHiddenColour(test::decodeVideoFrame(path, f, dir_)), withoutHiddenColour(clipFrame(160, 120, f, true)))
        << "frame " << f;
}

TEST_F(VideoFiles, AnOddSizeIsPaddedByRepeatingTheLastColumnAndRowForYuv420) {
  EXPECT_EQ(videoSize(settings(VideoFormat::Mp4, 161, 121)), (std::array<int, 2>{162, 122}));
  EXPECT_EQ(videoSize(settings(VideoFormat::Webm, 160, 121)), (std::array<int, 2>{160, 122}));
  const fs::path path = write("odd.mp4", settings(VideoFormat::Mp4, 161, 121), 15);
  EXPECT_EQ(test::probeVideo(path).summary(), "h264 yuv420p 162x122, 15 frames at 30/1 fps, 0.500 s");
  const image::Image decoded = test::decodeVideoFrame(path, 0, dir_);
  ASSERT_EQ(decoded.width, 162);
  EXPECT_GE(image::compare(clipFrame(161, 121, 0), test::cropImage(decoded, 161, 121)).psnr, 35.0);
  // The added column is the last one again, not a black border.
  for (int y : {10, 60, 110}) EXPECT_NEAR(decoded.pixel(161, y)[0], decoded.pixel(160, y)[0], 6) << y;
}

TEST_F(VideoFiles, GifAndApngKeepAnOddSize) {
  for (const VideoFormat format : {VideoFormat::Gif, VideoFormat::Apng}) {
    const std::string name = "odd." + std::string(formatInfo(format).name);
    const test::VideoProbe p = test::probeVideo(write(name, settings(format, 161, 121), 3));
    EXPECT_EQ(std::to_string(p.width) + "x" + std::to_string(p.height) + ", " + std::to_string(p.frames), "161x121, 3")
        << name;
  }
}

TEST_F(VideoFiles, AFractionalFrameRateIsKept) {
  const test::VideoProbe p = test::probeVideo(write("ntsc.mp4", settings(VideoFormat::Mp4, 64, 48, 29.97), 30));
  EXPECT_EQ(p.avgFrameRate, "2997/100");
  EXPECT_NEAR(p.duration, 30 / 29.97, 1e-3);
}

TEST_F(VideoFiles, AnAbandonedVideoLeavesNothing) {
  VideoSettings s = settings(VideoFormat::Mp4);
  s.ffmpeg = findVideoEncoder(s.format, searchPath());
  {
    VideoWriter writer(dir_ / "clip.mp4", s);
    for (int f = 0; f < 5; ++f) writer.write(clipFrame(160, 120, f));
    EXPECT_EQ(writer.temporaryPath().filename().string(), ".clip.mp4.partial-" + std::to_string(::getpid()));
  }  // destroyed without finish(): an error or a signal stopped the render
  EXPECT_EQ(test::listing(dir_), std::vector<std::string>{});
}

TEST_F(VideoFiles, AFailingFfmpegIsAnEnvironmentErrorWithItsMessageAndLeavesNothing) {
  VideoSettings s = settings(VideoFormat::Mp4);
  s.ffmpeg = findVideoEncoder(s.format, searchPath());
  const fs::path path = dir_ / "missing" / "clip.mp4";  // ffmpeg cannot create its file there
  try {
    VideoWriter writer(path, s);
    for (int f = 0; f < 30; ++f) writer.write(clipFrame(160, 120, f));
    writer.finish();
    FAIL() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_THAT(e.what(), StartsWith("video: ffmpeg failed (exit status "));
    EXPECT_THAT(e.what(), HasSubstr(" writing '" + path.string() + "': "));
    EXPECT_THAT(e.what(), HasSubstr("No such file or directory"));
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
  EXPECT_EQ(test::listing(dir_), std::vector<std::string>{});
}

TEST_F(VideoFiles, SettingsTheFormatCannotTakeArePreconditions) {
  VideoSettings s = settings(VideoFormat::Mp4);
  s.alpha = true;  // H.264 has no alpha: the command line refuses it before
  EXPECT_THROW(VideoWriter(dir_ / "a.mp4", s), std::invalid_argument);
  s = settings(VideoFormat::Gif);
  s.crf = 20;
  EXPECT_THROW(VideoWriter(dir_ / "a.gif", s), std::invalid_argument);
  s = settings(VideoFormat::Mp4);
  s.crf = 52;
  EXPECT_THROW(VideoWriter(dir_ / "a.mp4", s), std::invalid_argument);
  EXPECT_EQ(test::listing(dir_), std::vector<std::string>{});
}

TEST(VideoFormats, ExtensionsNameTheFormatsInAnyCase) {
  EXPECT_EQ(videoFormatForExtension(".mp4"), VideoFormat::Mp4);
  EXPECT_EQ(videoFormatForExtension(".MP4"), VideoFormat::Mp4);
  EXPECT_EQ(videoFormatForExtension(".webm"), VideoFormat::Webm);
  EXPECT_EQ(videoFormatForExtension(".gif"), VideoFormat::Gif);
  EXPECT_EQ(videoFormatForExtension(".apng"), VideoFormat::Apng);
  EXPECT_EQ(videoFormatForExtension(".png"), std::nullopt);
  EXPECT_EQ(videoFormatForExtension("mp4"), std::nullopt);
  EXPECT_EQ(videoFormatForExtension(""), std::nullopt);
  for (const VideoFormatInfo& info : kVideoFormats) EXPECT_EQ(&formatInfo(info.format), &info);
}

TEST(VideoFormats, TheCliDocsNameEveryFormatItsEncoderAndEveryStreamFormat) {
  const std::string text = test::readText(test::sourcePath("docs/cli.md"));
  ASSERT_FALSE(text.empty()) << "cannot read docs/cli.md";
  for (const VideoFormatInfo& info : kVideoFormats) {
    EXPECT_NE(text.find("| `clip." + std::string(info.name) + "`"), std::string::npos) << info.name;
    EXPECT_NE(text.find("`" + std::string(info.encoder) + "`"), std::string::npos) << info.encoder;
  }
  for (const StreamFormatInfo& info : kStreamFormats)
    EXPECT_NE(text.find("| `" + std::string(info.name) + "`"), std::string::npos) << "--stream-format " << info.name;
}

TEST(FindVideoEncoder, ThisMachinesFfmpegHasEveryFormatsEncoder) {
  ASSERT_TRUE(test::haveFfmpeg());
  const test::ShellResult listing = test::capture("ffmpeg -hide_banner -encoders 2>/dev/null");
  const std::vector<std::string> encoders = parseFfmpegEncoders(listing.output);
  EXPECT_THAT(encoders, ::testing::IsSupersetOf({"libx264", "libvpx-vp9", "gif", "apng", "png"}));
  EXPECT_THAT(encoders, ::testing::Not(::testing::Contains(::testing::HasSubstr("="))))
      << "the legend is not an encoder";
  for (const VideoFormatInfo& info : kVideoFormats)
    EXPECT_EQ(findVideoEncoder(info.format, searchPath()).filename(), "ffmpeg");
}

TEST(FindVideoEncoder, NoFfmpegOnThePathNamesWhatToInstall) {
  try {
    findVideoEncoder(VideoFormat::Webm, "/nonexistent:/also/not/here");
    FAIL() << "no error";
  } catch (const EnvironmentError& e) {
    EXPECT_STREQ(e.what(),
                 "video: writing .webm needs the ffmpeg program, which is not on PATH (Debian: apt-get install ffmpeg)");
  }
}

}  // namespace
}  // namespace articula::io
