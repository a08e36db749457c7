#pragma once
// Anti-aliased 2D drawing onto an image::Image, for charts and labels.
//
// Coordinates are in pixels, x to the right and y down, with pixel (i, j) covering the square
// [i, i+1) x [j, j+1): its centre is (i + 0.5, j + 0.5). A 1 px line along y = 10.5 therefore fills
// row 10 exactly, and a rectangle from (2, 3) to (5, 4) fills three whole pixels.
//
// Colours are 8-bit sRGB with straight (not premultiplied) alpha. Every primitive computes a
// coverage in [0, 1] per pixel and blends `colour` over the image with alpha = coverage * colour.a
// in sRGB space (the same as most 2D libraries; simple and predictable). The destination alpha
// becomes the "over" composite, so drawing on an opaque image keeps it opaque.
//
// Every function clips to the image and to an optional clip rectangle; nothing throws.
#include <cstdint>
#include <limits>
#include <span>

#include "image/image.hpp"

namespace articula::canvas {

struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  bool operator==(const Color&) const = default;
};

// A colour from its 0xRRGGBB hex code, e.g. rgb(0x0072B2); opaque unless alpha is given.
constexpr Color rgb(std::uint32_t hex, std::uint8_t alpha = 255) {
  return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8),
          static_cast<std::uint8_t>(hex), alpha};
}

struct Point {
  double x = 0, y = 0;
};

// A rectangle in pixel coordinates, [x0, x1) x [y0, y1); empty when x1 <= x0 or y1 <= y0.
struct Rect {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double width() const { return x1 - x0; }
  double height() const { return y1 - y0; }
};

// Whole pixels [x0, x1) x [y0, y1) that drawing may touch. The default clips to the image only.
struct Clip {
  int x0 = 0, y0 = 0;
  int x1 = std::numeric_limits<int>::max(), y1 = std::numeric_limits<int>::max();
};

// The pixels a rectangle covers at least partly, as a Clip.
Clip clipOf(const Rect&);

// Blends colour over pixel (x, y) with the given coverage in [0, 1] (clamped). Out-of-image
// pixels are ignored.
void blendPixel(image::Image&, int x, int y, Color, double coverage);

// Sets every pixel to colour (no blending).
void fill(image::Image&, Color);

// Fills a rectangle; partly covered edge pixels get their covered area as coverage.
void fillRect(image::Image&, const Rect&, Color, const Clip& = {});

// A straight line of the given width (pixels) with round caps.
void drawLine(image::Image&, Point a, Point b, double width, Color, const Clip& = {});

// Connected line segments with round joins and caps. Each pixel is blended once with the largest
// coverage any segment gives it, so joints of a densely sampled curve are not darker than the rest
// and translucent colours stay even.
void drawPolyline(image::Image&, std::span<const Point>, double width, Color, const Clip& = {});

// A filled disc.
void fillCircle(image::Image&, Point centre, double radius, Color, const Clip& = {});

// A filled square standing on a corner; radius is the centre-to-corner distance.
void fillDiamond(image::Image&, Point centre, double radius, Color, const Clip& = {});

}  // namespace articula::canvas
