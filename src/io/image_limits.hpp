#pragma once
// The one limit on the size of a decoded image (a PNG or a JPEG: a compare or visualize input, a
// texture, a frame checked by --skip-existing), checked against the header before the pixels are
// allocated: a 1 MB file can declare a 1 GB image (docs/RELIABILITY.md, "Limits").
#include <cstdint>
#include <filesystem>
#include <string_view>

namespace articula::io {

// The default: 8192x8192 pixels (256 MiB as RGBA8), the largest frame `render --size` makes.
inline constexpr std::uint64_t kDefaultMaxImagePixels = std::uint64_t{1} << 26;
// What ARTICULA_MAX_IMAGE_PIXELS may raise it to (4 GiB as RGBA8), and the most on either side.
inline constexpr std::uint64_t kMostImagePixels = std::uint64_t{1} << 30;
inline constexpr std::uint64_t kMaxImageSide = 32768;
inline constexpr const char* kMaxImagePixelsVariable = "ARTICULA_MAX_IMAGE_PIXELS";

// The pixel limit: ARTICULA_MAX_IMAGE_PIXELS when set (a whole number from 1 to 2^30), else
// kDefaultMaxImagePixels. Throws InputError naming the variable for any other value.
std::uint64_t maxImagePixels();

// Throws FileError(name, "<kind> is too large (WxH, N pixels): the limit is ...") when width or
// height is over kMaxImageSide or their product over maxImagePixels(); kind is "PNG" or "JPEG".
void checkImageSize(std::uint64_t width, std::uint64_t height, const std::filesystem::path& name,
                    std::string_view kind);

}  // namespace articula::io
