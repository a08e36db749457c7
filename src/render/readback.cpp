#include "render/readback.hpp"

#include <algorithm>

#include "render/gl.hpp"

namespace articula::render {

image::Image readPixelsTopDown(int width, int height) {
  image::Image out(width, height);
  readPixelsTopDown(out);
  return out;
}

void readPixelsTopDown(image::Image& out) {
  const int width = out.width, height = out.height;
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, out.rgba.data());
  // Flip in place: no second buffer.
  const std::size_t row = static_cast<std::size_t>(width) * 4;
  for (int y = 0; y < height / 2; ++y) {
    std::uint8_t* top = out.pixel(0, y);
    std::swap_ranges(top, top + row, out.pixel(0, height - 1 - y));
  }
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
