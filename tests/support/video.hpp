#pragma once
// Reading a written video back with the real ffprobe and ffmpeg (scripts/setup installs them):
// what ffprobe says of its video stream, and a decoded frame as an image. Used by the video
// writer's tests (tests/io), the stream encoder's (tests/pipeline) and `articula render`'s
// (tests/cli). The test that fails when ffmpeg is missing names scripts/setup.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "image/image.hpp"
#include "io/png.hpp"
#include "support/run_support.hpp"

namespace articula::test {

// A path as one shell word.
inline std::string shellWord(const std::string& s) {
  std::string quoted = "'";
  for (char c : s) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

struct VideoProbe {
  bool ok = false;  // ffprobe ran and found a video stream
  std::string codec, pixFmt, rFrameRate, avgFrameRate;
  int width = 0, height = 0;
  int frames = 0;          // decoded (ffprobe -count_frames)
  double duration = -1;    // the container's, seconds; -1 when it has none (APNG)
  double lastFrameTime = -1;  // the last frame's presentation time, seconds
  std::string text;        // ffprobe's whole answer, for failure messages

  // "h264 yuv420p 160x120, 30 frames at 30/1 fps, 1.000 s" (the average rate; "no duration" when
  // the container has none), to compare with one EXPECT_EQ.
  std::string summary() const {
    if (!ok) return "no video stream: " + text;
    char d[32];
    std::snprintf(d, sizeof d, "%.3f s", duration);
    return codec + " " + pixFmt + " " + std::to_string(width) + "x" + std::to_string(height) + ", " +
           std::to_string(frames) + " frames at " + avgFrameRate + " fps, " + (duration < 0 ? "no duration" : d);
  }
};

inline VideoProbe probeVideo(const std::filesystem::path& file) {
  VideoProbe p;
  const ShellResult r = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,r_frame_rate,avg_frame_rate,nb_read_frames,pix_fmt:format=duration "
      "-of default=nw=1 " + shellWord(file.string()) + " 2>&1");
  p.text = r.output;
  std::map<std::string, std::string> v;
  std::size_t start = 0;
  while (start < r.output.size()) {
    std::size_t end = r.output.find('\n', start);
    if (end == std::string::npos) end = r.output.size();
    const std::string line = r.output.substr(start, end - start);
    if (const std::size_t eq = line.find('='); eq != std::string::npos) v[line.substr(0, eq)] = line.substr(eq + 1);
    start = end + 1;
  }
  if (r.exitCode != 0 || !v.count("codec_name")) return p;
  p.ok = true;
  p.codec = v["codec_name"];
  p.pixFmt = v["pix_fmt"];
  p.rFrameRate = v["r_frame_rate"];
  p.avgFrameRate = v["avg_frame_rate"];
  p.width = std::atoi(v["width"].c_str());
  p.height = std::atoi(v["height"].c_str());
  p.frames = std::atoi(v["nb_read_frames"].c_str());
  if (v["duration"] != "N/A" && !v["duration"].empty()) p.duration = std::atof(v["duration"].c_str());
  const ShellResult times = capture("ffprobe -v error -select_streams v:0 -show_entries frame=pts_time -of csv=p=0 " +
                                    shellWord(file.string()) + " 2>/dev/null | tail -n 1");
  if (times.exitCode == 0 && !times.output.empty()) p.lastFrameTime = std::atof(times.output.c_str());
  return p;
}

// Frame `index` (0-based) of the video decoded by ffmpeg into RGBA (through a PNG written into
// `folder`). An empty image if ffmpeg fails; its message is added as a test failure.
inline image::Image decodeVideoFrame(const std::filesystem::path& video, int index, const std::filesystem::path& folder) {
  const std::filesystem::path png = folder / ("decoded_" + std::to_string(index) + ".png");
  std::string output;
  const int code = runShell("ffmpeg -v error -nostdin -y -i " + shellWord(video.string()) + " -vf 'select=eq(n\\," +
                                std::to_string(index) + ")' -frames:v 1 -pix_fmt rgba " + shellWord(png.string()),
                            &output);
  if (code != 0) {
    ADD_FAILURE() << "ffmpeg could not decode frame " << index << " of " << video << ": " << output;
    return {};
  }
  return io::readPng(png);
}

// The top-left width x height pixels of an image (a padded video frame without its padding).
inline image::Image cropImage(const image::Image& source, int width, int height) {
  image::Image out(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < 4; ++c) out.pixel(x, y)[c] = source.pixel(x, y)[c];
  return out;
}

// Fails the test (once, with what to do) when ffmpeg or ffprobe is not installed.
inline bool haveFfmpeg() {
  const bool have = runShell("command -v ffmpeg && command -v ffprobe") == 0;
  if (!have) ADD_FAILURE() << "ffmpeg and ffprobe are needed (Debian: apt-get install ffmpeg; scripts/setup installs it)";
  return have;
}

}  // namespace articula::test
