#pragma once
// JPEG decoding with libjpeg-turbo's TurboJPEG API, which reports errors by return value (the
// classic libjpeg API exits through a longjmp that must not cross C++ frames). No TurboJPEG type
// leaves jpeg.cpp.
#include <cstdint>
#include <filesystem>
#include <span>

#include "image/image.hpp"

namespace articula::io {

// Decodes a baseline or progressive JPEG (grey, YCbCr or CMYK) into 8-bit RGBA (alpha 255), rows
// top-down, colour as stored (sRGB-encoded). name is used in error messages only.
// Throws InputError("<name>: not a valid JPEG: <TurboJPEG's reason>") on corrupt or truncated
// data, and on images larger than 32768x32768 or 2^28 pixels (decodePng's limits).
image::Image decodeJpeg(std::span<const std::uint8_t> bytes, const std::filesystem::path& name);

}  // namespace articula::io
