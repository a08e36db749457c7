#include "io/png.hpp"

#include <fcntl.h>
#include <png.h>
#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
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
#include "common/input_file.hpp"
#include "io/output_file.hpp"
#include "io/image_limits.hpp"
#include "io/read_file.hpp"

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

// How one image's rows are laid out and what PNG they make.
struct RowLayout {
  const std::uint8_t* data = nullptr;
  png_uint_32 width = 0, height = 0;
  std::size_t stride = 0;  // bytes per row of `data`
  int bitDepth = 8;        // 8 or 16 (16-bit samples in the host's byte order)
  int colorType = PNG_COLOR_TYPE_RGB;
  bool dropFourthByte = false;  // RGB from RGBA8 rows: libpng drops each pixel's 4th byte
};

// Returns false with state->message set when libpng fails.
bool encodeRows(EncodeState* state, const RowLayout& rows, int level, int filters,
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
  png_set_IHDR(png, info, rows.width, rows.height, rows.bitDepth, rows.colorType,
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
  if (rows.dropFourthByte) png_set_filler(png, 0, PNG_FILLER_AFTER);
  if (rows.bitDepth == 16 && std::endian::native == std::endian::little) png_set_swap(png);  // PNG is big-endian
  for (png_uint_32 y = 0; y < rows.height; ++y) png_write_row(png, rows.data + rows.stride * y);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

// ---- Decoding 16-bit images: libpng's full read API, for the samples as stored ------------------
// (The simplified API treats 16-bit data as linear light and may convert it.) As for encoding,
// every libpng call is in a function that calls setjmp itself and holds only plain data.

struct DecodeState {
  const std::uint8_t* data = nullptr;
  std::size_t size = 0, offset = 0;
  char message[256] = {};
};

void onPngReadError(png_structp png, png_const_charp message) {
  auto* state = static_cast<DecodeState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void onPngRead(png_structp png, png_bytep out, png_size_t size) {
  auto* state = static_cast<DecodeState*>(png_get_io_ptr(png));
  if (state->size - state->offset < size) png_error(png, "the data ends early");
  std::memcpy(out, state->data + state->offset, size);
  state->offset += size;
}

struct Header16 {
  png_uint_32 width = 0, height = 0;
  int bitDepth = 0, colorType = 0, interlace = 0;
};

bool readHeader(png_structp png, png_infop info, Header16* header) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  png_get_IHDR(png, info, &header->width, &header->height, &header->bitDepth, &header->colorType,
               &header->interlace, nullptr, nullptr);
  if (std::endian::native == std::endian::little) png_set_swap(png);
  if (header->interlace != PNG_INTERLACE_NONE) png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return true;
}

bool readImage(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

// Destroys the read struct on every path.
struct ReadStructGuard {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStructGuard() {
    if (png != nullptr) png_destroy_read_struct(&png, info != nullptr ? &info : nullptr, nullptr);
  }
};

// Frees the simplified API's internal state on every path (png_image_free is a no-op once a read
// has finished or failed).
struct PngImageGuard {
  png_image& image;
  ~PngImageGuard() { png_image_free(&image); }
};

}  // namespace

namespace {

void checkOptions(const PngOptions& options, const char* what) {
  if (options.level < 0 || options.level > 9)
    throw std::invalid_argument(std::string(what) + ": zlib level must be 0-9");
  for (const auto& [keyword, text] : options.text)
    if (keyword.empty() || keyword.size() > 79 || text.find('\0') != std::string::npos)
      throw std::invalid_argument(std::string(what) + ": a tEXt keyword must have 1-79 characters, its text no NUL");
}

std::vector<std::uint8_t> encode(const RowLayout& rows, std::size_t rawBytes, const PngOptions& options) {
  std::vector<std::uint8_t> out;
  // A level-1 frame is typically a tenth of the raw size; reserving that avoids most regrowth.
  out.reserve(rawBytes / 8 + 1024);
  EncodeState state;
  state.out = &out;
  const bool ok = encodeRows(&state, rows, options.level, filterMask(options.filter), options.text);
  if (state.outOfMemory)
    throw EnvironmentError("png: out of memory while encoding a " + std::to_string(rows.width) + "x" +
                           std::to_string(rows.height) + " image");
  if (!ok) throw EnvironmentError(std::string("png: libpng cannot encode the image: ") + state.message);
  return out;
}

void writeBytes(const std::vector<std::uint8_t>& bytes, const std::filesystem::path& path,
                const PngOptions& options) {
  writeOutputFile(path, std::as_bytes(std::span(bytes)),
                  {.subsystem = "png", .sync = options.sync, .failAfterBytesForTesting = options.failAfterBytesForTesting});
}

}  // namespace

std::vector<std::uint8_t> encodePng(const image::Image& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("encodePng: the image is empty");
  if (image.rgba.size() !=
      static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4)
    throw std::invalid_argument(
        "encodePng: the rgba buffer does not hold width * height * 4 bytes");
  checkOptions(options, "encodePng");
  RowLayout rows;
  rows.data = image.rgba.data();
  rows.width = static_cast<png_uint_32>(image.width);
  rows.height = static_cast<png_uint_32>(image.height);
  rows.stride = static_cast<std::size_t>(image.width) * 4;
  rows.colorType = options.alpha ? PNG_COLOR_TYPE_RGBA : PNG_COLOR_TYPE_RGB;
  rows.dropFourthByte = !options.alpha;
  return encode(rows, image.rgba.size(), options);
}

std::vector<std::uint8_t> encodePng16(const image::Image16& image, const PngOptions& options) {
  if (image.width <= 0 || image.height <= 0)
    throw std::invalid_argument("encodePng16: the image is empty");
  if (image.channels != 1 && image.channels != 3)
    throw std::invalid_argument("encodePng16: the image must have 1 (grey) or 3 (RGB) channels");
  if (image.samples.size() != image::Image16::sampleCount(image.width, image.height, image.channels))
    throw std::invalid_argument("encodePng16: the samples do not fill width * height * channels");
  checkOptions(options, "encodePng16");
  RowLayout rows;
  rows.data = reinterpret_cast<const std::uint8_t*>(image.samples.data());
  rows.width = static_cast<png_uint_32>(image.width);
  rows.height = static_cast<png_uint_32>(image.height);
  rows.stride = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.channels) * 2;
  rows.bitDepth = 16;
  rows.colorType = image.channels == 1 ? PNG_COLOR_TYPE_GRAY : PNG_COLOR_TYPE_RGB;
  return encode(rows, image.samples.size() * 2, options);
}

void writePng(const image::Image& image, const std::filesystem::path& path,
              const PngOptions& options) {
  writeBytes(encodePng(image, options), path, options);
}

void writePng16(const image::Image16& image, const std::filesystem::path& path, const PngOptions& options) {
  writeBytes(encodePng16(image, options), path, options);
}

image::Image16 decodePng16(std::span<const std::uint8_t> bytes, const std::filesystem::path& name) {
  DecodeState state;
  state.data = bytes.data();
  state.size = bytes.size();
  if (bytes.size() < 8 || png_sig_cmp(bytes.data(), 0, 8) != 0) fileError(name, "not a valid PNG: not a PNG signature");
  ReadStructGuard guard;
  guard.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, onPngReadError, onPngWarning);
  if (guard.png == nullptr) throw EnvironmentError("png: cannot create the libpng read struct");
  guard.info = png_create_info_struct(guard.png);
  if (guard.info == nullptr) throw EnvironmentError("png: cannot create the libpng info struct");
  png_set_read_fn(guard.png, &state, onPngRead);
  Header16 header;
  if (!readHeader(guard.png, guard.info, &header)) fileError(name, std::string("not a valid PNG: ") + state.message);
  checkImageSize(header.width, header.height, name, "PNG");
  if (header.bitDepth != 16 || (header.colorType != PNG_COLOR_TYPE_GRAY && header.colorType != PNG_COLOR_TYPE_RGB))
    fileError(name, "not a 16-bit grey or RGB PNG (bit depth " + std::to_string(header.bitDepth) + ", colour type " +
                        std::to_string(header.colorType) + ")");
  image::Image16 result(static_cast<int>(header.width), static_cast<int>(header.height),
                        header.colorType == PNG_COLOR_TYPE_GRAY ? 1 : 3);
  std::vector<png_bytep> rows(header.height);
  for (png_uint_32 y = 0; y < header.height; ++y)
    rows[y] = reinterpret_cast<png_bytep>(result.pixel(0, static_cast<int>(y)));
  if (!readImage(guard.png, rows.data())) fileError(name, std::string("not a valid PNG: ") + state.message);
  return result;
}

image::Image16 readPng16(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path, "PNG");
  return decodePng16(bytes, path);
}

image::Image decodePng(std::span<const std::uint8_t> bytes, const std::filesystem::path& name) {
  png_image png;
  std::memset(&png, 0, sizeof png);
  png.version = PNG_IMAGE_VERSION;
  PngImageGuard guard{png};
  if (png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()) == 0)
    fileError(name, std::string("not a valid PNG: ") + png.message);
  checkImageSize(png.width, png.height, name, "PNG");
  png.format = PNG_FORMAT_RGBA;
  image::Image result(static_cast<int>(png.width), static_cast<int>(png.height));
  if (png_image_finish_read(&png, nullptr, result.rgba.data(), 0, nullptr) == 0)
    fileError(name, std::string("not a valid PNG: ") + png.message);
  return result;
}

namespace {

// Reads exactly n bytes from fd (false at the end of the file or on an error).
bool readExactly(int fd, char* to, std::size_t n) {
  while (n > 0) {
    const ssize_t got = ::read(fd, to, n);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) return false;
    to += got;
    n -= static_cast<std::size_t>(got);
  }
  return true;
}

std::uint32_t bigEndian(const unsigned char* bytes) {
  return std::uint32_t{bytes[0]} << 24 | std::uint32_t{bytes[1]} << 16 | std::uint32_t{bytes[2]} << 8 |
         std::uint32_t{bytes[3]};
}

constexpr std::string_view kPngSignature("\x89PNG\r\n\x1a\n", 8);

}  // namespace

bool isWholePng(const std::filesystem::path& path) {
  std::vector<std::uint8_t> bytes;
  try {
    bytes = InputFile(path, "PNG").readAll<std::vector<std::uint8_t>>();
  } catch (const InputError&) {
    return false;
  }
  const std::size_t size = bytes.size();
  if (size < kPngSignature.size() || std::memcmp(bytes.data(), kPngSignature.data(), kPngSignature.size()) != 0)
    return false;
  // Chunks: a 4-byte big-endian length, a 4-byte type, the data, a 4-byte CRC of type and data.
  for (std::size_t at = kPngSignature.size(); size - at >= 12;) {
    const std::uint64_t length = bigEndian(&bytes[at]);
    if (length > size - at - 12) return false;
    const std::size_t end = at + 8 + static_cast<std::size_t>(length);
    const uLong crc = ::crc32(::crc32(0L, Z_NULL, 0), &bytes[at + 4], static_cast<uInt>(length + 4));
    if (crc != bigEndian(&bytes[end])) return false;
    if (std::memcmp(&bytes[at + 4], "IEND", 4) == 0) return end + 4 == size;
    at = end + 4;
  }
  return false;  // cut short before IEND
}

std::optional<std::string> readPngText(const std::filesystem::path& path, std::string_view keyword) {
  std::optional<InputFile> in;
  try {
    in.emplace(path, "PNG");  // never blocks on a FIFO, never reads a device
  } catch (const InputError&) {
    return std::nullopt;
  }
  const auto read = [&](char* to, std::size_t n) { return readExactly(in->descriptor(), to, n); };
  char signature[8];
  if (!read(signature, sizeof signature) || std::memcmp(signature, kPngSignature.data(), 8) != 0)
    return std::nullopt;
  // Chunks: a 4-byte big-endian length, a 4-byte type, the data, a 4-byte CRC.
  for (int chunk = 0; chunk < 64; ++chunk) {
    unsigned char head[8];
    if (!read(reinterpret_cast<char*>(head), sizeof head)) return std::nullopt;
    const std::uint32_t length = bigEndian(head);
    const std::string_view type(reinterpret_cast<const char*>(head + 4), 4);
    if (type == "IDAT" || type == "IEND" || length > (1U << 20)) return std::nullopt;
    std::string data(length, '\0');
    char crc[4];
    if (!read(data.data(), length) || !read(crc, sizeof crc)) return std::nullopt;
    if (type != "tEXt") continue;
    const std::size_t nul = data.find('\0');
    if (nul != std::string::npos && std::string_view(data).substr(0, nul) == keyword)
      return data.substr(nul + 1);
  }
  return std::nullopt;
}

image::Image readPng(const std::filesystem::path& path) {
  const std::vector<std::uint8_t> bytes = readFileBytes(path, "PNG");
  return decodePng(bytes, path);
}

}  // namespace articula::io
