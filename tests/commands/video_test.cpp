// Video outputs that fail before any frame is drawn (issue 15): no ffmpeg on the PATH is an
// environment error naming what to install, found before a GL context is made or a folder made.
// The bad-input cases of video and stream options are in the bad corpus (video_*.args,
// stream_*.args, crf_*.args).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/run_support.hpp"

namespace articula::test {
namespace {

TEST(Video, NoFfmpegOnThePathIsAnEnvironmentErrorBeforeAnyFrame) {
  const std::filesystem::path dir = freshDir("commands_video_test", "no_ffmpeg");
  for (const char* name : {"clip.mp4", "clip.webm", "clip.gif", "clip.apng", "clip.png"}) {
    const Outcome o = runExecutable(renderArgs(dir / "sub" / name, "0-9"), "PATH=/nonexistent");
    EXPECT_EQ(o.exitCode, 3) << name;
    EXPECT_EQ(o.err, "articula: error: video: writing '" + std::string(name) +
                         "' needs the ffmpeg program, which is not on PATH (Debian: apt-get install ffmpeg)\n");
  }
  EXPECT_EQ(listing(dir), std::vector<std::string>{}) << "not even the output folder";
}

}  // namespace
}  // namespace articula::test
