#include "io/jpeg.hpp"

#include <turbojpeg.h>

#include <cstdint>
#include <string>

#include "common/error.hpp"
#include "io/image_limits.hpp"

namespace articula::io {
namespace {

struct Decompressor {
  tjhandle handle = tjInitDecompress();
  ~Decompressor() {
    if (handle != nullptr) tjDestroy(handle);
  }
  Decompressor() = default;
  Decompressor(const Decompressor&) = delete;
  Decompressor& operator=(const Decompressor&) = delete;
};

}  // namespace

image::Image decodeJpeg(std::span<const std::uint8_t> bytes, const std::filesystem::path& name) {
  Decompressor d;
  if (d.handle == nullptr) fileError(name, std::string("not a valid JPEG: ") + tjGetErrorStr2(nullptr));
  int width = 0, height = 0, subsampling = 0, colorspace = 0;
  if (tjDecompressHeader3(d.handle, bytes.data(), static_cast<unsigned long>(bytes.size()), &width, &height,
                          &subsampling, &colorspace) != 0)
    fileError(name, std::string("not a valid JPEG: ") + tjGetErrorStr2(d.handle));
  if (width <= 0 || height <= 0) fileError(name, "not a valid JPEG: no pixels");
  checkImageSize(static_cast<std::uint64_t>(width), static_cast<std::uint64_t>(height), name, "JPEG");
  image::Image result(width, height);
  // TJFLAG_STOPONWARNING: a truncated file is an error, not a half-grey image.
  if (tjDecompress2(d.handle, bytes.data(), static_cast<unsigned long>(bytes.size()), result.rgba.data(), width,
                    0, height, TJPF_RGBA, TJFLAG_ACCURATEDCT | TJFLAG_STOPONWARNING) != 0)
    fileError(name, std::string("not a valid JPEG: ") + tjGetErrorStr2(d.handle));
  return result;
}

}  // namespace articula::io
