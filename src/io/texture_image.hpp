#pragma once
// Texture images, PNG or JPEG, told apart by their first bytes (not by a file name: glTF data
// URIs and embedded images often have none).
#include <cstdint>
#include <filesystem>
#include <span>

#include "image/image.hpp"

namespace articula::io {

// Decodes PNG (decodePng) or JPEG (decodeJpeg) bytes into RGBA8, rows top-down, sRGB-encoded
// colour as stored. name is used in messages only. Throws InputError("<name>: not a PNG or JPEG
// image") for other bytes, or the decoder's InputError for a corrupt image.
image::Image decodeTextureImage(std::span<const std::uint8_t> bytes, const std::filesystem::path& name);

}  // namespace articula::io
