#pragma once
// Video and animated-image files, written by the ffmpeg program: articula pipes raw RGBA frames to
// its stdin and ffmpeg encodes them. The program rather than the libav* libraries: its filter
// graphs give GIF's clip-wide palette and APNG for nothing, the encoders are those of the user's
// own ffmpeg, and the tests read the results back with ffprobe anyway.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.hpp"
#include "io/clip_writer.hpp"

namespace articula::io {

class ChildProcess;

enum class VideoFormat { Mp4, Webm, Gif, Apng };

struct VideoFormatInfo {
  VideoFormat format;
  std::string_view name;     // the file extension without its dot, and ffmpeg's muxer
  std::string_view encoder;  // ffmpeg's encoder (`ffmpeg -encoders`)
  std::string_view what;     // for help and messages
  bool evenSize;             // 4:2:0 chroma: width and height must be even (odd sizes are padded)
  bool alpha;                // can keep a transparent background
  int defaultCrf;            // the quality knob (lower is better) and its largest value; 0: none
  int maxCrf;
};

// Every format, in the order help and docs list them.
inline constexpr std::array<VideoFormatInfo, 4> kVideoFormats{{
    {VideoFormat::Mp4, "mp4", "libx264", "H.264, yuv420p", true, false, 18, 51},
    {VideoFormat::Webm, "webm", "libvpx-vp9", "VP9, yuv420p (yuva420p with a transparent background)", true, true, 31, 63},
    {VideoFormat::Gif, "gif", "gif", "GIF, one 256-colour palette made from the whole clip", false, true, 0, 0},
    {VideoFormat::Apng, "apng", "apng", "animated PNG, lossless", false, true, 0, 0},
}};

const VideoFormatInfo& formatInfo(VideoFormat format);

// The format a file extension names (".mp4", ".webm", ".gif", ".apng"; any letter case), or
// nothing. ".png" is not among them: a PNG output is an animation or a frame sequence depending on
// its frame-number field, which the caller knows (pipeline/output.hpp).
std::optional<VideoFormat> videoFormatForExtension(std::string_view extension);

// The encoder names in the text `ffmpeg -encoders` prints (the word after each line's flags).
std::vector<std::string> parseFfmpegEncoders(std::string_view listing);

// The ffmpeg program that can write `format`: found on searchPath (PATH's form) and asked with
// `ffmpeg -encoders` whether it has the format's encoder. Run before the first frame is rendered.
// Throws EnvironmentError("video: ...") naming the package to install when there is no ffmpeg or
// it lacks the encoder, or when `ffmpeg -encoders` fails. `output` names what is written in the
// messages ("'clip.mp4'"); by default the format's extension (".mp4").
std::filesystem::path findVideoEncoder(VideoFormat format, std::string_view searchPath, std::string_view output = {});

struct VideoSettings {
  VideoFormat format = VideoFormat::Mp4;
  int width = 0, height = 0;  // the frames' size, >= 1
  double fps = 30;            // frames per second, > 0: the clip's
  std::optional<int> crf;     // mp4 and webm, 0 to formatInfo().maxCrf; nothing: the default
  bool alpha = false;         // keep transparency (formats with .alpha only); else the frames are opaque
  std::filesystem::path ffmpeg = "ffmpeg";  // the program (findVideoEncoder)
};

// The width and height of the video: the frames' own, or for a format with evenSize one more
// pixel where that is odd (the last column or row repeated; the picture is not scaled).
std::array<int, 2> videoSize(const VideoSettings& settings);

// ffmpeg's arguments after the program name for writing raw RGBA frames from its stdin into
// `output` (the muxer is named with -f, so the name may have any extension).
std::vector<std::string> ffmpegArguments(const VideoSettings& settings, const std::filesystem::path& output);

// One video file. The frames go to ffmpeg, which writes a temporary file beside the final one
// (".<name>.partial-<pid>"); finish() renames it onto the final name once ffmpeg has succeeded.
// Destroyed without finish() (an error, a signal), it kills ffmpeg and removes the temporary, so
// no file ever appears under the final name unless it is complete.
class VideoWriter final : public ClipWriter {
 public:
  // Starts ffmpeg. Throws EnvironmentError("video: ...") if it cannot be started, and
  // std::invalid_argument on settings the format does not take (alpha, crf out of range).
  VideoWriter(std::filesystem::path path, VideoSettings settings);
  ~VideoWriter() override;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Sends one frame (its size must be the settings'; std::invalid_argument otherwise). Blocks while
  // ffmpeg's input pipe is full. Throws EnvironmentError("video: ffmpeg ... '<path>': <its
  // stderr>") when ffmpeg has failed.
  void write(const image::Image& frame) override;
  // Waits for ffmpeg and renames the temporary onto the final name. Throws EnvironmentError when
  // ffmpeg failed (its stderr in the message) or the rename does; nothing is left behind then.
  void finish() override;

  const std::filesystem::path& temporaryPath() const { return temporary_; }

 private:
  [[noreturn]] void fail();  // ffmpeg failed: reaps it, removes the temporary, throws
  std::filesystem::path path_, temporary_;
  VideoSettings settings_;
  std::array<int, 2> size_;
  std::vector<std::uint8_t> padded_;  // a frame with its odd column or row repeated
  std::unique_ptr<ChildProcess> ffmpeg_;
  bool done_ = false;
};

}  // namespace articula::io
