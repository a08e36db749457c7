#include "render/readback.hpp"

#include <algorithm>

#include "render/gl.hpp"

namespace articula::render {

image::Image readPixelsTopDown(int width, int height) {
  image::Image out(width, height);
  readPixelsTopDown(out);
  return out;
}

namespace {

// Reads GL's bottom-up rows into `data` and flips them in place (no second buffer).
void readRows(GLenum attachment, GLenum format, GLenum type, int width, int height, std::size_t rowBytes,
              std::uint8_t* data) {
  glReadBuffer(attachment);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, width, height, format, type, data);
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* top = data + rowBytes * static_cast<std::size_t>(y);
    std::swap_ranges(top, top + rowBytes, data + rowBytes * static_cast<std::size_t>(height - 1 - y));
  }
}

template <typename T>
void readRaster(GLenum attachment, GLenum format, GLenum type, image::Raster<T>& out) {
  const std::size_t rowBytes =
      static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.channels) * sizeof(T);
  readRows(attachment, format, type, out.width, out.height, rowBytes,
           reinterpret_cast<std::uint8_t*>(out.samples.data()));
}

}  // namespace

void readPixelsTopDown(image::Image& out) {
  readRows(GL_COLOR_ATTACHMENT0, GL_RGBA, GL_UNSIGNED_BYTE, out.width, out.height,
           static_cast<std::size_t>(out.width) * 4, out.rgba.data());
}

void readPixelsTopDown(GLenum attachment, GLenum format, GLenum type, image::Raster<float>& out) {
  readRaster(attachment, format, type, out);
}

void readPixelsTopDown(GLenum attachment, GLenum format, GLenum type, image::Image16& out) {
  readRaster(attachment, format, type, out);
}

void unpremultiplyAlpha(image::Image& image) {
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const unsigned alpha = image.rgba[i + 3];
    if (alpha == 0 || alpha == 255) continue;
    for (std::size_t c = 0; c < 3; ++c)
      image.rgba[i + c] = static_cast<std::uint8_t>(
          std::min(255u, (image.rgba[i + c] * 255u + alpha / 2) / alpha));
  }
}

}  // namespace articula::render
