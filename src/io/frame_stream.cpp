#include "io/frame_stream.hpp"

#include <cerrno>
#include <cstring>

#include "common/error.hpp"
#include "io/subprocess.hpp"

namespace articula::io {

std::optional<StreamFormat> streamFormatNamed(std::string_view name) {
  for (const StreamFormatInfo& info : kStreamFormats)
    if (info.name == name) return info.format;
  return std::nullopt;
}

FrameStream::FrameStream(int fd, std::string name, StreamFormat format, PngOptions png)
    : fd_(fd), name_(std::move(name)), format_(format), png_(std::move(png)) {}

void FrameStream::write(const image::Image& frame) {
  std::span<const std::uint8_t> bytes;
  switch (format_) {
    case StreamFormat::Rgba:
      bytes = frame.rgba;
      break;
    case StreamFormat::Rgb: {
      const std::size_t pixels = frame.rgba.size() / 4;
      buffer_.resize(pixels * 3);
      for (std::size_t i = 0; i < pixels; ++i) std::memcpy(&buffer_[i * 3], &frame.rgba[i * 4], 3);
      bytes = buffer_;
      break;
    }
    case StreamFormat::Png:
      buffer_ = encodePng(frame, png_);
      bytes = buffer_;
      break;
  }
  const int error = writeAll(fd_, bytes.data(), bytes.size());
  if (error == EPIPE) throw OutputClosed(name_ + " was closed by its reader");
  if (error != 0) throw EnvironmentError("stream: cannot write to " + name_ + ": " + std::strerror(error));
}

}  // namespace articula::io
