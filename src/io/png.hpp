#pragma once
// PNG files with libpng: encoding a frame (to memory or to a file, atomically) and decoding any PNG
// into the RGBA8 Image. No libpng type or longjmp leaves png.cpp.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "image/image.hpp"

namespace articula::io {

// The PNG row filter the encoder applies before zlib. Adaptive lets libpng try all five per row
// (its default); the others use one filter for every row.
enum class PngFilter { None, Sub, Up, Average, Paeth, Adaptive };

struct PngOptions {
  // zlib level, 0 (store) to 9 (smallest). Default: level 1 with no row filter, chosen by
  // measurement on rendered frames (docs/PERFORMANCE.md, "PNG level and filter").
  int level = 1;
  PngFilter filter = PngFilter::None;
  // true: 8-bit RGBA; false: 8-bit RGB, the alpha channel dropped (rendered frames are opaque).
  bool alpha = false;
  // fsync the temporary file before renaming it onto the final name, so that the frame survives
  // a power loss. Off by default: a frame sequence can be re-rendered, and fsync costs a few ms
  // per frame on a busy disk. The rename alone already guarantees that a reader never sees a
  // partial file.
  bool sync = false;
  // tEXt chunks written before the image data, in this order: (keyword of 1-79 printable Latin-1
  // characters, text). `articula render` stamps each frame with what it was made from, so that
  // --skip-existing can tell its own current frames from stale ones (readPngText).
  std::vector<std::pair<std::string, std::string>> text;
  // Test hook: the file write fails with ENOSPC ("No space left on device") once this many bytes
  // have reached the temporary file, as on a full disk. Never set outside tests.
  std::optional<std::size_t> failAfterBytesForTesting;
};

// Encodes image (width, height >= 1) into PNG bytes (8-bit RGB or RGBA, no interlacing, no
// ancillary chunks but options.text, so equal images and options give equal bytes).
// Throws EnvironmentError("png: ...") if libpng fails or memory runs out, and std::invalid_argument
// on an empty image, a level outside 0-9 or an rgba buffer whose size does not match.
std::vector<std::uint8_t> encodePng(const image::Image& image, const PngOptions& options = {});

// Writes image to path as a PNG through writeOutputFile (io/output_file.hpp): its folder created if
// missing, the bytes written to a temporary file beside it and renamed onto path, so a reader sees
// either the old file or the complete new one; on failure nothing is left behind.
// Throws EnvironmentError("png: cannot write '<path>': <reason>") when the folder is not
// writable, the disk is full, or the rename fails, "output: cannot create the folder ..." as
// writeOutputFile; std::invalid_argument as encodePng.
void writePng(const image::Image& image, const std::filesystem::path& path,
              const PngOptions& options = {});

// Decodes any PNG (grey, palette, RGB, with or without alpha, 8 or 16 bits, interlaced) into
// 8-bit sRGB RGBA, rows top-down, alpha not premultiplied; a file without alpha gives 255.
// name is used in error messages only.
// Throws InputError("<name>: not a valid PNG: <libpng's reason>") on corrupt or truncated data and
// on images larger than 32768x32768 or 2^28 pixels.
image::Image decodePng(std::span<const std::uint8_t> bytes, const std::filesystem::path& name);

// The text of the first tEXt chunk called keyword among the chunks before the image data of the
// PNG file at path; nothing if the file is missing, unreadable, not a PNG or has no such chunk.
// Reads only those first chunks, never the image.
std::optional<std::string> readPngText(const std::filesystem::path& path, std::string_view keyword);

// Reads and decodes the PNG file at path as decodePng does.
// Throws InputError("<path>: ...") if the file is missing or unreadable, or as decodePng.
image::Image readPng(const std::filesystem::path& path);

}  // namespace articula::io
