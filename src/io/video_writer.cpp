#include "io/video_writer.hpp"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include "common/error.hpp"
#include "io/subprocess.hpp"

namespace articula::io {

const VideoFormatInfo& formatInfo(VideoFormat format) {
  for (const VideoFormatInfo& info : kVideoFormats)
    if (info.format == format) return info;
  throw std::invalid_argument("formatInfo: not a video format");
}

std::optional<VideoFormat> videoFormatForExtension(std::string_view extension) {
  if (extension.empty() || extension[0] != '.') return std::nullopt;
  std::string lower(extension.substr(1));
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const VideoFormatInfo& info : kVideoFormats)
    if (info.name == lower) return info.format;
  return std::nullopt;
}

std::vector<std::string> parseFfmpegEncoders(std::string_view listing) {
  // A legend, a line of dashes, then one line per encoder: " V....D libx264   description".
  std::vector<std::string> names;
  bool started = false;
  for (std::size_t start = 0; start < listing.size();) {
    std::size_t end = listing.find('\n', start);
    if (end == std::string_view::npos) end = listing.size();
    const std::string_view line = listing.substr(start, end - start);
    start = end + 1;
    const std::size_t first = line.find_first_not_of(' ');
    if (first == std::string_view::npos) continue;
    if (!started) {
      started = line.substr(first).starts_with("---");
      continue;
    }
    const std::size_t nameStart = line.find_first_not_of(' ', line.find(' ', first));
    if (nameStart == std::string_view::npos) continue;
    const std::size_t nameEnd = line.find(' ', nameStart);
    names.emplace_back(line.substr(nameStart, nameEnd == std::string_view::npos ? nameEnd : nameEnd - nameStart));
  }
  return names;
}

namespace {

constexpr const char* kInstall = "Debian: apt-get install ffmpeg";

// The last few lines a failed ffmpeg wrote, on one line: "line; line".
std::string lastLines(const std::string& text, std::size_t count = 6) {
  std::vector<std::string> lines;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(start, end - start);
    start = end + 1;
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (!line.empty()) lines.push_back(std::move(line));
  }
  std::string joined;
  for (std::size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
    joined += (joined.empty() ? "" : "; ") + lines[i];
  return joined.empty() ? "(it printed nothing)" : joined;
}

std::string number(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace

std::filesystem::path findVideoEncoder(VideoFormat format, std::string_view searchPath, std::string_view output) {
  const VideoFormatInfo& info = formatInfo(format);
  const std::string what = output.empty() ? "." + std::string(info.name) : std::string(output);
  const std::optional<std::filesystem::path> ffmpeg = findProgram("ffmpeg", searchPath);
  if (!ffmpeg)
    throw EnvironmentError("video: writing " + what + " needs the ffmpeg program, which is not on PATH (" +
                           kInstall + ")");
  ChildProcess lister(*ffmpeg, {"ffmpeg", "-hide_banner", "-encoders"}, "video");
  const ChildProcess::Status status = lister.wait();
  if (!status.success())
    throw EnvironmentError("video: '" + ffmpeg->string() + " -encoders' failed (" + status.text() +
                           "): " + lastLines(lister.errorOutput()));
  const std::vector<std::string> encoders = parseFfmpegEncoders(lister.output());
  if (std::find(encoders.begin(), encoders.end(), info.encoder) == encoders.end())
    throw EnvironmentError("video: " + ffmpeg->string() + " has no '" + std::string(info.encoder) +
                           "' encoder, which writing " + what + " needs; install an ffmpeg built with it (" +
                           kInstall + ")");
  return *ffmpeg;
}

std::array<int, 2> videoSize(const VideoSettings& settings) {
  if (!formatInfo(settings.format).evenSize) return {settings.width, settings.height};
  return {settings.width + settings.width % 2, settings.height + settings.height % 2};
}

std::vector<std::string> ffmpegArguments(const VideoSettings& settings, const std::filesystem::path& output) {
  const VideoFormatInfo& info = formatInfo(settings.format);
  const auto [width, height] = videoSize(settings);
  std::vector<std::string> a = {"-hide_banner", "-nostats", "-loglevel", "error",
                                "-f", "rawvideo", "-pix_fmt", "rgba",
                                "-video_size", std::to_string(width) + "x" + std::to_string(height),
                                "-framerate", number(settings.fps), "-i", "pipe:0", "-an"};
  const auto add = [&a](std::initializer_list<std::string> more) { a.insert(a.end(), more); };
  const std::string crf = std::to_string(settings.crf.value_or(info.defaultCrf));
  // sRGB frames as BT.709 video, tagged so, so that players convert them back the same way.
  const auto bt709 = [&] {
    add({"-vf", "scale=out_color_matrix=bt709:out_range=tv", "-colorspace", "bt709", "-color_primaries",
         "bt709", "-color_trc", "iec61966-2-1", "-color_range", "tv"});
  };
  switch (settings.format) {
    case VideoFormat::Mp4:
      // veryfast rather than x264's medium: on rendered frames (flat shading, few details) it
      // takes a third less CPU (10 vs 15 ms a frame at 1280x720), its file is smaller and its
      // PSNR 0.2 dB lower (docs/PERFORMANCE.md, "Video (issue 15)").
      add({"-c:v", "libx264", "-preset", "veryfast", "-crf", crf, "-pix_fmt", "yuv420p"});
      bt709();
      add({"-movflags", "+faststart"});
      break;
    case VideoFormat::Webm:
      // -b:v 0 makes -crf the quality target (constant quality) rather than a cap. The realtime
      // deadline: libvpx's "good" one (cpu-used 4-8) took as much CPU a frame as llvmpipe's render
      // of it (48 ms at 1280x720) and halved the render's rate; realtime at cpu-used 8 takes 12 ms
      // for a file a third larger at the same PSNR (docs/PERFORMANCE.md, "Video (issue 15)").
      add({"-c:v", "libvpx-vp9", "-crf", crf, "-b:v", "0", "-deadline", "realtime", "-cpu-used", "8",
           "-row-mt", "1", "-pix_fmt", settings.alpha ? "yuva420p" : "yuv420p"});
      bt709();
      break;
    case VideoFormat::Gif:
      // One palette for the whole clip: split keeps the frames until palettegen has seen them all.
      add({"-filter_complex",
           std::string("split[a][b];[a]palettegen=stats_mode=full:reserve_transparent=") +
               (settings.alpha ? "1" : "0") + "[p];[b][p]paletteuse",
           "-loop", "0"});
      break;
    case VideoFormat::Apng:
      add({"-pix_fmt", settings.alpha ? "rgba" : "rgb24", "-plays", "0"});
      break;
  }
  add({"-f", std::string(info.name), "-y", output.string()});
  return a;
}

VideoWriter::VideoWriter(std::filesystem::path path, VideoSettings settings)
    : path_(std::move(path)), settings_(std::move(settings)), size_(videoSize(settings_)) {
  const VideoFormatInfo& info = formatInfo(settings_.format);
  if (settings_.width < 1 || settings_.height < 1 || !(settings_.fps > 0))
    throw std::invalid_argument("VideoWriter: the size and the frame rate must be positive");
  if (settings_.alpha && !info.alpha)
    throw std::invalid_argument("VideoWriter: ." + std::string(info.name) + " cannot keep transparency");
  if (settings_.crf && (info.maxCrf == 0 || *settings_.crf < 0 || *settings_.crf > info.maxCrf))
    throw std::invalid_argument("VideoWriter: crf out of range for ." + std::string(info.name));
  temporary_ = path_.parent_path() / ("." + path_.filename().string() + ".partial-" + std::to_string(::getpid()));
  std::vector<std::string> args = ffmpegArguments(settings_, temporary_);
  args.insert(args.begin(), "ffmpeg");
  // At the render's own priority, not below it as the PNG encoder's threads: an encode is a larger
  // share of a frame here (x264 about 10 ms of CPU at 1280x720), and under other processes' load a
  // niced ffmpeg starved and held the render back (with two busy loops beside it: 58% of render
  // only niced, 97% not; docs/PERFORMANCE.md, "Video (issue 15)").
  ffmpeg_ = std::make_unique<ChildProcess>(settings_.ffmpeg, args, "video");
}

VideoWriter::~VideoWriter() {
  if (done_) return;
  ffmpeg_->kill();
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
}

void VideoWriter::fail() {
  const ChildProcess::Status status = ffmpeg_->wait();
  done_ = true;
  std::error_code ec;
  std::filesystem::remove(temporary_, ec);
  throw EnvironmentError("video: ffmpeg failed (" + status.text() + ") writing '" + path_.string() +
                         "': " + lastLines(ffmpeg_->errorOutput()));
}

void VideoWriter::write(const image::Image& frame) {
  if (done_) throw std::invalid_argument("VideoWriter::write after the end");
  if (frame.width != settings_.width || frame.height != settings_.height)
    throw std::invalid_argument("VideoWriter::write: the frame's size is not the video's");
  std::span<const std::uint8_t> bytes(frame.rgba);
  if (size_[0] != frame.width || size_[1] != frame.height) {
    // An odd width or height for 4:2:0: the last column and row once more, so that the edge
    // pixels keep their colour (a black or scaled border would show).
    const std::size_t row = static_cast<std::size_t>(frame.width) * 4;
    const std::size_t paddedRow = static_cast<std::size_t>(size_[0]) * 4;
    padded_.resize(paddedRow * static_cast<std::size_t>(size_[1]));
    for (int y = 0; y < size_[1]; ++y) {
      const std::uint8_t* source = frame.rgba.data() + row * static_cast<std::size_t>(std::min(y, frame.height - 1));
      std::uint8_t* target = padded_.data() + paddedRow * static_cast<std::size_t>(y);
      std::memcpy(target, source, row);
      if (paddedRow > row) std::memcpy(target + row, source + row - 4, 4);
    }
    bytes = padded_;
  }
  if (!ffmpeg_->write(bytes)) fail();  // it stopped reading: it has failed
}

void VideoWriter::finish() {
  if (done_) return;
  const ChildProcess::Status status = ffmpeg_->wait();
  if (!status.success()) fail();
  done_ = true;
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) {
    const std::string reason = ec.message();
    std::filesystem::remove(temporary_, ec);
    throw EnvironmentError("video: cannot write '" + path_.string() + "': " + reason);
  }
}

}  // namespace articula::io
