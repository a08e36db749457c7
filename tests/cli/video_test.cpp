// `articula render` to video files and to stdout (issue 15), end to end: the real executable and
// GL, the real ffmpeg, read back with the real ffprobe. Each video's frame count, rate, size and
// duration; its first frame against the PNG render of that frame; odd sizes; one frame as .png; the
// stream's bytes; a reader that goes away; an interrupted video; the shards-then-ffmpeg recipe of
// docs/distributed.md. Renders are small (160x120, the reliability scene's 30 fps).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "image/compare.hpp"
#include "io/png.hpp"
#include "support/bad_corpus.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"
#include "support/video.hpp"

namespace articula::test {
namespace {

namespace fs = std::filesystem;

fs::path freshVideoDir(const std::string& name) {
  EXPECT_TRUE(haveFfmpeg());
  return freshDir("video_test", name);
}

// The PNG frames of the same render, the reference for a video's frames.
image::Image pngFrame(const fs::path& dir, int frame) {
  const fs::path pattern = dir / "png" / "f_####.png";
  const Outcome o = runExecutable(renderArgs(pattern, std::to_string(frame)));
  EXPECT_EQ(o.exitCode, 0) << o.err;
  const fs::path file = dir / "png" / ("f_" + std::string(4 - std::to_string(frame).size(), '0') + std::to_string(frame) + ".png");
  return io::readPng(file);
}

TEST(Video, Mp4HasTheClipsFramesRateAndSizeAndItsFramesMatchThePngs) {
  const fs::path dir = freshVideoDir("mp4");
  const Outcome o = runExecutable(renderArgs(dir / "clip.mp4", "0-29"));
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err, "");
  EXPECT_EQ(listing(dir), std::vector<std::string>{"clip.mp4"});
  const VideoProbe p = probeVideo(dir / "clip.mp4");
  EXPECT_EQ(p.summary(), "h264 yuv420p 160x120, 30 frames at 30/1 fps, 1.000 s");
  // The default quality (crf 18): the issue asks for more than 35 dB.
  for (int f : {0, 29}) {
    const image::CompareResult c = image::compare(pngFrame(dir, f), decodeVideoFrame(dir / "clip.mp4", f, dir));
    EXPECT_GE(c.psnr, 35.0) << "frame " << f;
  }
}

TEST(Video, WebmGifAndApngToo) {
  const fs::path dir = freshVideoDir("webm_gif_apng");
  const image::Image first = pngFrame(dir, 0);
  struct Case {
    const char* name;
    const char* summary;
    double psnr;  // at least; infinity: lossless
  };
  for (const Case& c : {Case{"clip.webm", "vp9 yuv420p 160x120, 15 frames at 30/1 fps, 0.500 s", 35},
                        Case{"clip.apng", "apng rgb24 160x120, 15 frames at 30/1 fps, no duration", INFINITY},
                        Case{"clip.png", "apng rgb24 160x120, 15 frames at 30/1 fps, no duration", INFINITY},
                        // GIF's delays are in hundredths of a second: 30 fps is 3 or 4 of them.
                        Case{"clip.gif", "gif bgra 160x120, 15 frames", 30}}) {
    SCOPED_TRACE(c.name);
    const Outcome o = runExecutable(renderArgs(dir / c.name, "0-14"));
    ASSERT_EQ(o.exitCode, 0) << o.err;
    const VideoProbe p = probeVideo(dir / c.name);
    EXPECT_EQ(p.summary().substr(0, std::string(c.summary).size()), c.summary);
    if (p.codec == "gif") {
      EXPECT_NEAR(p.duration, 0.5, 0.02);
    }
    EXPECT_GE(image::compare(first, decodeVideoFrame(dir / c.name, 0, dir)).psnr, c.psnr);
  }
}

// `articula render` of arm() at 161x121, quiet, into `output`.
std::string oddArgs(const fs::path& output, const std::string& frames) {
  return "render " + arm().string() + " --size 161x121 -q --frames " + frames + " -o " + output.string();
}

TEST(Video, AnOddSizeWorks) {
  const fs::path dir = freshVideoDir("odd");
  ASSERT_EQ(runExecutable(oddArgs(dir / "odd.mp4", "0-4")).exitCode, 0);
  ASSERT_EQ(runExecutable(oddArgs(dir / "odd.gif", "0-4")).exitCode, 0);
  EXPECT_EQ(probeVideo(dir / "odd.mp4").summary(), "h264 yuv420p 162x122, 5 frames at 30/1 fps, 0.167 s");
  EXPECT_EQ(probeVideo(dir / "odd.gif").width, 161);
  const image::Image decoded = decodeVideoFrame(dir / "odd.mp4", 0, dir);
  ASSERT_EQ(decoded.width, 162);
  ASSERT_EQ(runExecutable(oddArgs(dir / "f_####.png", "0")).exitCode, 0);
  EXPECT_GE(image::compare(io::readPng(dir / "f_0000.png"), cropImage(decoded, 161, 121)).psnr, 35.0);
}

TEST(Video, OneFrameToAPngNameIsAPngOfThatFrame) {
  // An animated PNG of one frame: any PNG reader (libpng here) sees the frame.
  const fs::path dir = freshVideoDir("one_png");
  ASSERT_EQ(runExecutable(renderArgs(dir / "still.png", "7")).exitCode, 0);
  ASSERT_EQ(runExecutable(renderArgs(dir / "f_####.png", "7")).exitCode, 0);
  EXPECT_EQ(io::readPng(dir / "still.png"), io::readPng(dir / "f_0007.png"));
}

TEST(Video, TheCrfOptionChangesTheQuality) {
  const fs::path dir = freshVideoDir("crf");
  ASSERT_EQ(runExecutable(renderArgs(dir / "fine.mp4", "0-9", "--crf 10")).exitCode, 0);
  ASSERT_EQ(runExecutable(renderArgs(dir / "coarse.mp4", "0-9", "--crf 40")).exitCode, 0);
  EXPECT_GT(fs::file_size(dir / "fine.mp4"), fs::file_size(dir / "coarse.mp4"));
}

// ---- Streaming to stdout

// The bytes `articula render ... -o -` writes on stdout, and its stderr in `err`.
// (Each test's own folder `dir`: ctest runs the tests of this file in parallel.)
std::string streamed(const fs::path& dir, const std::string& frames, const std::string& extra, std::string* err) {
  const fs::path errFile = dir / "stderr.txt";
  const ShellResult r = capture(articulaExe() + " render " + arm().string() + " --size 160x120 --frames " + frames +
                                " -o - " + extra + " 2>" + errFile.string());
  EXPECT_EQ(r.exitCode, 0);
  *err = readText(errFile);
  return r.output;
}

TEST(Stream, RgbaIsWidthTimesHeightTimesFourBytesAFrameAndTheFirstIsThePngsPixels) {
  const fs::path dir = freshVideoDir("stream_rgba");
  std::string err;
  const std::string bytes = streamed(dir, "0-9", "", &err);
  ASSERT_EQ(bytes.size(), 10u * 160 * 120 * 4);
  const image::Image png = pngFrame(dir, 0);
  EXPECT_EQ(bytes.substr(0, png.rgba.size()), std::string(png.rgba.begin(), png.rgba.end()));
  EXPECT_NE(err.find("articula: " + arm().string() + ": 10 of 61 frames at 160x120"), std::string::npos)
      << "messages go to stderr:\n" << err;
  EXPECT_NE(err.find("frame 9 -> stdout"), std::string::npos) << err;
}

TEST(Stream, RgbHasThreeBytesAPixel) {
  const fs::path dir = freshVideoDir("stream_rgb");
  std::string err;
  const std::string bytes = streamed(dir, "0-4", "-q --stream-format rgb", &err);
  EXPECT_EQ(bytes.size(), 5u * 160 * 120 * 3);
  EXPECT_EQ(err, "");
}

TEST(Stream, PngIsThePngFilesOneAfterAnother) {
  const fs::path dir = freshVideoDir("stream_png");
  std::string err;
  const std::string bytes = streamed(dir, "3-5", "-q --stream-format png", &err);
  ASSERT_EQ(runExecutable(renderArgs(dir / "f_####.png", "3-5")).exitCode, 0);
  EXPECT_EQ(bytes, readText(dir / "f_0003.png") + readText(dir / "f_0004.png") + readText(dir / "f_0005.png"));
}

TEST(Stream, AReaderThatStopsEndsTheRenderQuietlyWith141) {
  const fs::path errFile = freshVideoDir("stream_epipe") / "stderr.txt";
  const ShellResult r = capture("bash -c 'set -o pipefail; " + articulaExe() + " render " + arm().string() +
                                " --size 160x120 --frames 0-60 -o - 2>" + errFile.string() +
                                " | head -c 100 | wc -c; echo \"exit ${PIPESTATUS[0]}\"'");
  EXPECT_EQ(r.output, "100\nexit 141\n");
  const std::string err = readText(errFile);
  EXPECT_EQ(err.find("error"), std::string::npos) << err;
  EXPECT_EQ(err.find("frame 60 -> stdout"), std::string::npos) << "the render went on:\n" << err;
}

// ---- Interrupted, sharded

TEST(Video, AnInterruptedVideoLeavesNothingUnderItsName) {
  const fs::path dir = freshVideoDir("sigint");
  const pid_t child = startExecutable(
      {"render", arm().string(), "--size", "320x240", "--frames", "0-60", "-q", "-o", (dir / "clip.mp4").string()});
  ASSERT_GE(child, 0);
  const std::string partial = ".clip.mp4.partial-" + std::to_string(child);
  for (int i = 0; i < 1000 && listing(dir) != std::vector<std::string>{partial}; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(listing(dir), std::vector<std::string>{partial}) << "ffmpeg writes its temporary file";
  ::kill(child, SIGINT);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status)) << "killed by the signal instead of stopping";
  EXPECT_EQ(WEXITSTATUS(status), 128 + SIGINT);
  EXPECT_EQ(listing(dir), std::vector<std::string>{}) << "no video, whole or partial";
}

TEST(Video, ShardsThenTheFfmpegLineOfDistributedMdMakeTheClip) {
  const fs::path dir = freshVideoDir("shards");
  for (const char* shard : {"0/2", "1/2"})
    ASSERT_EQ(runExecutable(renderArgs(dir / "walker" / "frame_####.png", "0-29", std::string("--shard ") + shard)).exitCode, 0);
  // The line after <!-- concat-command --> in docs/distributed.md, on this folder.
  const std::string doc = readText(sourcePath("docs/distributed.md"));
  const std::size_t marker = doc.find("<!-- concat-command -->");
  ASSERT_NE(marker, std::string::npos);
  const std::size_t start = doc.find('\n', doc.find("```sh", marker)) + 1;
  std::string line = doc.substr(start, doc.find('\n', start) - start);
  ASSERT_NE(line.find("/shared/walker"), std::string::npos) << line;
  line = replaceAll(line, "/shared/", dir.string() + "/");
  ASSERT_EQ(line.rfind("ffmpeg ", 0), 0u) << line;
  std::string output;
  ASSERT_EQ(runShell(line.replace(0, 6, "ffmpeg -v error -nostdin"), &output), 0) << line << "\n" << output;
  EXPECT_EQ(probeVideo(dir / "walker.mp4").summary(), "h264 yuv420p 160x120, 30 frames at 30/1 fps, 1.000 s");
}

}  // namespace
}  // namespace articula::test
