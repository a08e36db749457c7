#include "io/exr.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <cstring>
#include <exception>
#include <new>
#include <span>
#include <stdexcept>

#include "common/error.hpp"
#include "io/output_file.hpp"

namespace articula::io {
namespace {

// OpenEXR writes to a stream it can seek back in (the line offset table): into memory here, so
// that the file itself is written in one go under a temporary name and renamed.
class MemoryStream : public Imf::OStream {
 public:
  explicit MemoryStream(std::vector<std::uint8_t>& bytes) : Imf::OStream("memory"), bytes_(bytes) {}
  void write(const char c[], int n) override {
    const std::size_t count = static_cast<std::size_t>(n);
    if (position_ + count > bytes_.size()) bytes_.resize(position_ + count);
    std::memcpy(bytes_.data() + position_, c, count);
    position_ += count;
  }
  std::uint64_t tellp() override { return position_; }
  void seekp(std::uint64_t position) override { position_ = static_cast<std::size_t>(position); }

 private:
  std::vector<std::uint8_t>& bytes_;
  std::size_t position_ = 0;
};

}  // namespace

std::vector<std::uint8_t> encodeExrDepth(const image::DepthImage& depth, const ExrOptions& options) {
  if (depth.width <= 0 || depth.height <= 0) throw std::invalid_argument("encodeExrDepth: the image is empty");
  if (depth.channels != 1) throw std::invalid_argument("encodeExrDepth: depth has one channel");
  std::vector<std::uint8_t> bytes;
  try {
    Imf::Header header(depth.width, depth.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    header.lineOrder() = Imf::INCREASING_Y;
    header.channels().insert("Z", Imf::Channel(Imf::FLOAT));
    for (const auto& [name, value] : options.attributes) header.insert(name, Imf::StringAttribute(value));
    Imf::FrameBuffer frame;
    // OpenEXR's slice takes a writable pointer but only reads through it when writing.
    char* base = reinterpret_cast<char*>(const_cast<float*>(depth.samples.data()));
    frame.insert("Z", Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<std::size_t>(depth.width)));
    MemoryStream stream(bytes);
    Imf::OutputFile file(stream, header);
    file.setFrameBuffer(frame);
    file.writePixels(depth.height);
  } catch (const std::bad_alloc&) {
    throw EnvironmentError("exr: out of memory while encoding a " + std::to_string(depth.width) + "x" +
                           std::to_string(depth.height) + " depth image");
  } catch (const std::exception& e) {
    throw EnvironmentError(std::string("exr: OpenEXR cannot encode the depth image: ") + e.what());
  }
  return bytes;
}

void writeExrDepth(const image::DepthImage& depth, const std::filesystem::path& path, const ExrOptions& options) {
  const std::vector<std::uint8_t> bytes = encodeExrDepth(depth, options);
  writeOutputFile(path, std::as_bytes(std::span(bytes)), {.subsystem = "exr", .sync = options.sync, .failAfterBytesForTesting = std::nullopt});
}

image::DepthImage readExrDepth(const std::filesystem::path& path) {
  try {
    Imf::InputFile file(path.c_str());
    const Imath::Box2i window = file.header().dataWindow();
    if (file.header().channels().findChannel("Z") == nullptr) fileError(path, "not a valid EXR depth file: no Z channel");
    const int width = window.max.x - window.min.x + 1, height = window.max.y - window.min.y + 1;
    image::DepthImage depth(width, height, 1);
    Imf::FrameBuffer frame;
    // OpenEXR addresses the slice from the data window's origin.
    char* base = reinterpret_cast<char*>(depth.samples.data()) -
                 (static_cast<std::ptrdiff_t>(window.min.x) + static_cast<std::ptrdiff_t>(window.min.y) * width) *
                     static_cast<std::ptrdiff_t>(sizeof(float));
    frame.insert("Z", Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * static_cast<std::size_t>(width)));
    file.setFrameBuffer(frame);
    file.readPixels(window.min.y, window.max.y);
    return depth;
  } catch (const FileError&) {
    throw;
  } catch (const std::exception& e) {
    fileError(path, std::string("not a valid EXR depth file: ") + e.what());
  }
}

}  // namespace articula::io
