#include "io/image_limits.hpp"

#include <string>

#include "common/environment_limit.hpp"
#include "common/error.hpp"

namespace articula::io {

std::uint64_t maxImagePixels() {
  return limitFromEnvironment(kMaxImagePixelsVariable, kDefaultMaxImagePixels, kMostImagePixels, "pixels");
}

void checkImageSize(std::uint64_t width, std::uint64_t height, const std::filesystem::path& name,
                    std::string_view kind) {
  const std::uint64_t limit = maxImagePixels();
  if (width <= kMaxImageSide && height <= kMaxImageSide && width * height <= limit) return;
  fileError(name, std::string(kind) + " is too large (" + std::to_string(width) + "x" + std::to_string(height) +
                      ", " + std::to_string(width * height) + " pixels): the limit is " + std::to_string(limit) +
                      " pixels and " + std::to_string(kMaxImageSide) + " on a side (" + kMaxImagePixelsVariable +
                      " raises the first, up to " + std::to_string(kMostImagePixels) + ")");
}

}  // namespace articula::io
