#pragma once
// Frames streamed to a file descriptor (`articula render -o -`: stdout) for another program to
// read: raw pixels, or one PNG file after another.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/clip_writer.hpp"
#include "io/png.hpp"

namespace articula::io {

// rgba: width * height * 4 bytes a frame, R G B A, rows top to bottom, no header or padding;
// rgb: the same with 3 bytes a pixel (alpha dropped); png: each frame a whole PNG file.
enum class StreamFormat { Rgba, Rgb, Png };

struct StreamFormatInfo {
  StreamFormat format;
  std::string_view name;
};
inline constexpr std::array<StreamFormatInfo, 3> kStreamFormats{{
    {StreamFormat::Rgba, "rgba"}, {StreamFormat::Rgb, "rgb"}, {StreamFormat::Png, "png"}}};

std::optional<StreamFormat> streamFormatNamed(std::string_view name);

class FrameStream final : public ClipWriter {
 public:
  // Writes to fd (not owned), named `name` in messages ("stdout"); png: the encoder's options.
  FrameStream(int fd, std::string name, StreamFormat format, PngOptions png = {});
  // Throws OutputClosed when the reader has closed the stream (EPIPE; no SIGPIPE is raised), and
  // EnvironmentError("stream: cannot write to <name>: <reason>") on any other failure.
  void write(const image::Image& frame) override;
  void finish() override {}

 private:
  int fd_;
  std::string name_;
  StreamFormat format_;
  PngOptions png_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace articula::io
