#pragma once
// PNG files with libpng: encoding a frame (to memory or to a file, atomically) and decoding any PNG
// into the RGBA8 Image; 16-bit grey and RGB images (the depth, ids and normals passes) both ways,
// samples as stored. No libpng type or longjmp leaves png.cpp.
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
#include "image/raster.hpp"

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

// Writes image to path as a PNG, atomically, through writeOutputFile (io/output_file.hpp): the
// bytes go to a temporary file in the same folder (".<name>.tmp-<pid>-<n>"), which is then renamed
// onto path. A reader sees either the old file or the complete new one; on failure the temporary
// is removed and an existing file at path is left untouched.
// The folder is created if missing. Throws EnvironmentError("png: cannot write '<path>': <reason>")
// when the folder is not writable, the disk is full, or the rename fails, "output: cannot create
// the folder ..." as writeOutputFile; std::invalid_argument as encodePng.
void writePng(const image::Image& image, const std::filesystem::path& path,
              const PngOptions& options = {});

// A 16-bit PNG of a 1-channel (grey) or 3-channel (RGB) image, samples as they are (no gamma, no
// scaling), options.text as tEXt chunks; options.alpha is ignored. Throws as encodePng, and
// std::invalid_argument for another channel count.
std::vector<std::uint8_t> encodePng16(const image::Image16& image, const PngOptions& options = {});
// The same written to path atomically, as writePng.
void writePng16(const image::Image16& image, const std::filesystem::path& path, const PngOptions& options = {});

// Decodes a 16-bit grey (1 channel) or RGB (3 channels) PNG, interlaced or not, samples as
// stored. Throws InputError("<name>: not a valid PNG: ...") on corrupt data and ("<name>: not a
// 16-bit grey or RGB PNG ...") for any other kind of PNG, and on images over the limits of
// decodePng.
image::Image16 decodePng16(std::span<const std::uint8_t> bytes, const std::filesystem::path& name);
// Reads and decodes the file at path as decodePng16 does; a missing file is an InputError.
image::Image16 readPng16(const std::filesystem::path& path);

// Decodes any PNG (grey, palette, RGB, with or without alpha, 8 or 16 bits, interlaced) into
// 8-bit sRGB RGBA, rows top-down, alpha not premultiplied; a file without alpha gives 255.
// name is used in error messages only.
// Throws InputError("<name>: not a valid PNG: <libpng's reason>") on corrupt or truncated data, and
// ("<name>: PNG is too large ...") before allocating an image over io/image_limits.hpp's limit.
image::Image decodePng(std::span<const std::uint8_t> bytes, const std::filesystem::path& name);

// The text of the first tEXt chunk called keyword among the chunks before the image data of the
// PNG file at path; nothing if the file is missing, unreadable, not a regular file (a FIFO is
// never opened for blocking), not a PNG or has no such chunk.
// Reads only those first chunks, never the image.
std::optional<std::string> readPngText(const std::filesystem::path& path, std::string_view keyword);

// Whether the file at path is a whole PNG: the signature, then chunks whose CRCs are right, up to
// an IEND chunk that ends the file. Checks the bytes without decoding the image (a frame cut short
// by a killed process or a full disk fails it); false for a missing file, or one that is not a
// regular file (never blocks on a FIFO).
bool isWholePng(const std::filesystem::path& path);

// Reads and decodes the PNG file at path as decodePng does.
// Throws InputError("<path>: ...") if the file is missing or unreadable, or as decodePng.
image::Image readPng(const std::filesystem::path& path);

}  // namespace articula::io
