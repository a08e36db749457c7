#pragma once
// What `render -o` names: a PNG frame sequence (a pattern with a frame-number field), one video
// or animated-image file (by its extension), or the stream on stdout ("-").
#include <filesystem>
#include <optional>
#include <string>

#include "io/video_writer.hpp"
#include "pipeline/frames.hpp"

namespace articula::pipeline {

enum class OutputKind { Frames, Video, Stream };

struct Output {
  OutputKind kind = OutputKind::Frames;
  std::optional<OutputPattern> pattern;  // Frames
  std::filesystem::path file;            // Video
  io::VideoFormat format = io::VideoFormat::Mp4;  // Video
  // Video: the name ends in .png (an animated PNG; one frame of it is a plain PNG file).
  bool pngName = false;
};

// "-": the stream. A name ending in .mp4, .webm, .gif or .apng (any case): that video, and so is a
// .png name without '#' or '%' (an animated PNG). Anything else is an OutputPattern.
// Throws InputError for a video name with '#' or '%' (a video is one file), for a name without a
// frame-number field that is no video, and as OutputPattern does.
Output parseOutput(const std::string& text);

}  // namespace articula::pipeline
