#include "io/png.hpp"

#include <fcntl.h>
#include <png.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>
#include <utility>
#include <string_view>

#include "common/error.hpp"
#include "io/output_file.hpp"

namespace articula::io {
namespace {

// ---- Encoding: the one place that uses libpng's full write API ----------------------------------
// The simplified png_image writer cannot choose the row filter, and the filter is what makes level
// 1 both fast and small. The full API reports errors by longjmp, so every libpng call happens in
// encodeRows below, which calls setjmp itself; the callbacks and encodeRows hold only plain data,
// so a longjmp never skips a C++ destructor (STYLE: no exception or longjmp across a C library).

struct EncodeState {
  std::vector<std::uint8_t>* out = nullptr;
  bool outOfMemory = false;
  char message[256] = {};
};

void onPngError(png_structp png, png_const_charp message) {
  auto* state = static_cast<EncodeState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void onPngWarning(png_structp, png_const_charp) {}

void onPngWrite(png_structp png, png_bytep data, png_size_t size) {
  auto* state = static_cast<EncodeState*>(png_get_io_ptr(png));
  if (state->outOfMemory) return;
  try {
    state->out->insert(state->out->end(), data, data + size);
  } catch (const std::bad_alloc&) {
    state->outOfMemory = true;  // reported after libpng returns; never thrown through libpng
  }
}

void onPngFlush(png_structp) {}

int filterMask(PngFilter filter) {
  switch (filter) {
    case PngFilter::None:
      return PNG_FILTER_NONE;
    case PngFilter::Sub:
      return PNG_FILTER_SUB;
    case PngFilter::Up:
      return PNG_FILTER_UP;
    case PngFilter::Average:
      return PNG_FILTER_AVG;
    case PngFilter::Paeth:
      return PNG_FILTER_PAETH;
    case PngFilter::Adaptive:
      return PNG_ALL_FILTERS;
  }
  return PNG_ALL_FILTERS;
}

// Returns false with state->message set when libpng fails.
bool encodeRows(EncodeState* state, const std::uint8_t* rgba, png_uint_32 width, png_uint_32 height,
                int level, int filters, bool alpha,
                const std::vector<std::pair<std::string, std::string>>& text) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, state, onPngError, onPngWarning);
  if (png == nullptr) {
    std::snprintf(state->message, sizeof state->message, "%s",
                  "cannot create the libpng write struct");
    return false;
  }
  png_infop info = png_create_info_struct(png);
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(state->message, sizeof state->message, "%s",
                  "cannot create the libpng info struct");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, state, onPngWrite, onPngFlush);
  png_set_compression_level(png, level);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, filters);
  // Fewer, larger IDAT chunks: less per-chunk CRC and callback overhead.
  png_set_compression_buffer_size(png, 1U << 16);
  png_set_IHDR(png, info, width, height, 8, alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  std::vector<png_text> chunks(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    chunks[i].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[i].key = const_cast<png_charp>(text[i].first.c_str());  // libpng copies them
    chunks[i].text = const_cast<png_charp>(text[i].second.c_str());
    chunks[i].text_length = text[i].second.size();
  }
  if (!chunks.empty()) png_set_text(png, info, chunks.data(), static_cast<int>(chunks.size()));
  png_write_info(png, info);
  if (!alpha) png_set_filler(png, 0, PNG_FILLER_AFTER);  // libpng drops the 4th byte of each pixel
  const std::size_t stride = static_cast<std::size_t>(width) * 4;
  for (png_uint_32 y = 0; y < height; ++y) png_write_row(png, rgba + stride * y);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// ---- Files --------------------------------------------------------------------------------------

std::string errnoText(int error) {
  return std::system_category().message(error);
}

std::vector<std::uint8_t> readFileBytes(const std::filesystem::path& path) {
  std::vector<std::uint8_t> bytes;
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fileError(path, "cannot read PNG: " + errnoText(errno));
  std::uint8_t buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int error = errno;
      ::close(fd);
      fileError(path, "cannot read PNG: " + errnoText(error));
    }
    if (n == 0) break;
    try {
      bytes.insert(bytes.end(), buffer, buffer + n);
    } catch (...) {
      ::close(fd);
      throw;
    }
  }
  ::close(fd);
  return bytes;
}

// Frees the simplified API's internal state on every path (png_image_free is a no-op once a read
// has finished or failed).
struct PngImageGuard {
  png_image& image;
  ~PngImageGuard() { png_image_free(&image); }
};

}  // namespace

std::vector<std::uint8_t> encodePng(const image::Image& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("encodePng: the image is empty");
  if (image.rgba.size() !=
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    throw std::invalid_argument(
        "encodePng: the rgba buffer does not hold width * height * 4 bytes");
  if (options.level < 0 || options.level > 9)
    throw std::invalid_argument("encodePng: zlib level must be 0-9");
  for (const auto& [keyword, text] : options.text)
    if (keyword.empty() || keyword.size() > 79 || text.find('\0') != std::string::npos)
      throw std::invalid_argument("encodePng: a tEXt keyword must have 1-79 characters, its text no NUL");

  std::vector<std::uint8_t> out;
  // A level-1 frame is typically a tenth of the raw size; reserving that avoids most regrowth.
  out.reserve(image.rgba.size() / 8 + 1024);
  EncodeState state;
  state.out = &out;
  const bool ok = encodeRows(&state, image.rgba.data(), static_cast<png_uint_32>(image.width),
                             static_cast<png_uint_32>(image.height), options.level,
                             filterMask(options.filter), options.alpha, options.text);
  if (state.outOfMemory)
    throw EnvironmentError("png: out of memory while encoding a " + std::to_string(image.width) +
                           "x" + std::to_string(image.height) + " image");
  if (!ok)
    throw EnvironmentError(std::string("png: libpng cannot encode the image: ") + state.message);
  return out;
}

void writePng(const image::Image& image, const std::filesystem::path& path,
              const PngOptions& options) {
  const std::vector<std::uint8_t> bytes = encodePng(image, options);
  writeOutputFile(path, std::as_bytes(std::span(bytes)),
                  {.subsystem = "png", .sync = options.sync, .failAfterBytesForTesting = options.failAfterBytesForTesting});
}

image::Image decodePng(std::span<const std::uint8_t> bytes, const std::filesystem::path& name) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  PngImageGuard guard{png};
  if (png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()) == 0)
    fileError(name, std::string("not a valid PNG: ") + png.message);
  constexpr png_uint_32 kMaxSide = 32768;
  constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 28;
  if (png.width > kMaxSide || png.height > kMaxSide ||
      std::uint64_t{png.width} * std::uint64_t{png.height} > kMaxPixels)
    fileError(name, "PNG is too large (" + std::to_string(png.width) + "x" +
                             std::to_string(png.height) + "; at most 32768x32768 and 2^28 pixels)");
  png.format = PNG_FORMAT_RGBA;
  image::Image result(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, result.rgba.data(), 0, nullptr) == 0)
    fileError(name, std::string("not a valid PNG: ") + png.message);
  return result;
}

std::optional<std::string> readPngText(const std::filesystem::path& path, std::string_view keyword) {
  std::ifstream in(path, std::ios::binary);
  const auto read = [&](char* to, std::size_t n) {
    return static_cast<bool>(in.read(to, static_cast<std::streamsize>(n)));
  };
  char signature[8];
  if (!read(signature, sizeof signature) || std::memcmp(signature, "\x89PNG\r\n\x1a\n", 8) != 0)
    return std::nullopt;
  // Chunks: a 4-byte big-endian length, a 4-byte type, the data, a 4-byte CRC.
  for (int chunk = 0; chunk < 64; ++chunk) {
    unsigned char head[8];
    if (!read(reinterpret_cast<char*>(head), sizeof head)) return std::nullopt;
    const std::uint32_t length = std::uint32_t{head[0]} << 24 | std::uint32_t{head[1]} << 16 |
                                 std::uint32_t{head[2]} << 8 | std::uint32_t{head[3]};
    const std::string_view type(reinterpret_cast<const char*>(head + 4), 4);
    if (type == "IDAT" || type == "IEND" || length > (1U << 20)) return std::nullopt;
    std::string data(length, '\0');
    if (!read(data.data(), length) || !in.ignore(4)) return std::nullopt;
    if (type != "tEXt") continue;
    const std::size_t nul = data.find('\0');
    if (nul != std::string::npos && std::string_view(data).substr(0, nul) == keyword)
      return data.substr(nul + 1);
  }
  return std::nullopt;
}

image::Image readPng(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path);
  return decodePng(bytes, path);
}

}  // namespace articula::io
