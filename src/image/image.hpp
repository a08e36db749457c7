#pragma once
// The one image type: 8-bit RGBA, rows top-down (as PNG stores them). The single flip from
// OpenGL's bottom-up rows happens where the renderer reads pixels back.
#include <cstdint>
#include <vector>

namespace articula::image {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;  // width * height * 4 bytes

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4, 0) {}

  std::uint8_t* pixel(int x, int y) { return rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4; }
  const std::uint8_t* pixel(int x, int y) const { return rgba.data() + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4; }
  bool operator==(const Image&) const = default;
};

}  // namespace articula::image
