#include "io/texture_image.hpp"

#include <cstring>

#include "common/error.hpp"
#include "io/jpeg.hpp"
#include "io/png.hpp"

namespace articula::io {

image::Image decodeTextureImage(std::span<const std::uint8_t> bytes, const std::filesystem::path& name) {
  const auto startsWith = [&](const char* magic, std::size_t n) {
    return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
  };
  if (startsWith("\x89PNG\r\n\x1a\n", 8)) return decodePng(bytes, name);
  if (startsWith("\xff\xd8\xff", 3)) return decodeJpeg(bytes, name);
  fileError(name, "not a PNG or JPEG image");
}

}  // namespace articula::io
