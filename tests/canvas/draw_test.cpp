#include "canvas/draw.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace articula::canvas {
namespace {

image::Image white(int w, int h) {
  image::Image im(w, h);
  fill(im, rgb(0xFFFFFF));
  return im;
}

std::vector<int> at(const image::Image& im, int x, int y) {
  const std::uint8_t* p = im.pixel(x, y);
  return {p[0], p[1], p[2], p[3]};
}

const std::vector<int> kWhite{255, 255, 255, 255};
const std::vector<int> kBlack{0, 0, 0, 255};

TEST(Draw, RgbFromHex) {
  EXPECT_EQ(rgb(0x0072B2), (Color{0x00, 0x72, 0xB2, 255}));
  EXPECT_EQ(rgb(0x102030, 7), (Color{0x10, 0x20, 0x30, 7}));
}

TEST(Draw, HorizontalOnePixelLineIsSolidAtItsCentre) {
  image::Image im = white(30, 20);
  drawLine(im, {5, 10.5}, {25, 10.5}, 1.0, rgb(0x000000));
  for (int x = 6; x < 25; ++x) {
    EXPECT_EQ(at(im, x, 10), kBlack) << x;
    EXPECT_EQ(at(im, x, 9), kWhite) << x;
    EXPECT_EQ(at(im, x, 11), kWhite) << x;
  }
  EXPECT_EQ(at(im, 2, 10), kWhite);
  EXPECT_EQ(at(im, 28, 10), kWhite);
}

TEST(Draw, LineBetweenPixelRowsCoversBothHalfway) {
  image::Image im = white(30, 20);
  drawLine(im, {5, 10}, {25, 10}, 1.0, rgb(0x000000));
  const std::vector<int> above = at(im, 15, 9), below = at(im, 15, 10);
  EXPECT_EQ(above, below);
  EXPECT_NEAR(above[0], 128, 2);
}

TEST(Draw, ThickDiagonalLineIsSolidAlongItsAxisAndClearFarAway) {
  image::Image im = white(40, 40);
  drawLine(im, {5, 5}, {35, 35}, 4.0, rgb(0x0000FF));
  for (int i = 6; i < 35; ++i) EXPECT_EQ(at(im, i, i), (std::vector<int>{0, 0, 255, 255})) << i;
  EXPECT_EQ(at(im, 30, 10), kWhite);
  EXPECT_EQ(at(im, 10, 30), kWhite);
}

TEST(Draw, PolylineJointsAreBlendedOnce) {
  // A translucent zig-zag: where segments meet, the colour is the same as mid-segment.
  image::Image im = white(60, 30);
  const Point points[] = {{5, 15.5}, {20, 15.5}, {35, 15.5}, {50, 15.5}};
  drawPolyline(im, points, 3.0, rgb(0x000000, 128));
  EXPECT_EQ(at(im, 20, 15), at(im, 12, 15));
  EXPECT_EQ(at(im, 35, 15), at(im, 27, 15));
  EXPECT_NEAR(at(im, 12, 15)[0], 127, 1);
}

TEST(Draw, FillRectCoversWholeAndPartialPixels) {
  image::Image im = white(10, 10);
  fillRect(im, {2, 3, 5, 4}, rgb(0x000000));
  EXPECT_EQ(at(im, 2, 3), kBlack);
  EXPECT_EQ(at(im, 4, 3), kBlack);
  EXPECT_EQ(at(im, 5, 3), kWhite);
  EXPECT_EQ(at(im, 2, 4), kWhite);
  image::Image half = white(10, 10);
  fillRect(half, {2.5, 3, 4, 4}, rgb(0x000000));
  EXPECT_NEAR(at(half, 2, 3)[0], 128, 1);
  EXPECT_EQ(at(half, 3, 3), kBlack);
}

TEST(Draw, CircleAndDiamond) {
  image::Image im = white(40, 20);
  fillCircle(im, {10, 10}, 5, rgb(0xFF0000));
  fillDiamond(im, {30, 10}, 5, rgb(0x00FF00));
  EXPECT_EQ(at(im, 10, 10), (std::vector<int>{255, 0, 0, 255}));
  EXPECT_EQ(at(im, 9, 9), (std::vector<int>{255, 0, 0, 255}));
  EXPECT_EQ(at(im, 10, 3), kWhite);  // just outside the radius
  EXPECT_EQ(at(im, 14, 14), kWhite);
  EXPECT_EQ(at(im, 30, 10), (std::vector<int>{0, 255, 0, 255}));
  EXPECT_EQ(at(im, 33, 13), kWhite);  // the diamond's corner is cut
  EXPECT_EQ(at(im, 33, 10), (std::vector<int>{0, 255, 0, 255}));
}

TEST(Draw, BlendOverTransparentKeepsColourAndSetsAlpha) {
  image::Image im(4, 4);  // all zero: transparent black
  blendPixel(im, 1, 1, rgb(0xFF8000), 0.5);
  EXPECT_EQ(at(im, 1, 1), (std::vector<int>{255, 128, 0, 128}));
  blendPixel(im, -1, 0, rgb(0xFF8000), 1);  // outside: ignored
  blendPixel(im, 4, 4, rgb(0xFF8000), 1);
}

TEST(Draw, ClipLimitsDrawing) {
  image::Image im = white(20, 20);
  fillRect(im, {0, 0, 20, 20}, rgb(0x000000), Clip{5, 5, 10, 10});
  EXPECT_EQ(at(im, 5, 5), kBlack);
  EXPECT_EQ(at(im, 9, 9), kBlack);
  EXPECT_EQ(at(im, 10, 9), kWhite);
  EXPECT_EQ(at(im, 4, 5), kWhite);
  drawLine(im, {-100, 15.5}, {100, 15.5}, 1, rgb(0x000000), clipOf({0, 0, 8, 20}));
  EXPECT_EQ(at(im, 7, 15), kBlack);
  EXPECT_EQ(at(im, 8, 15), kWhite);
}

TEST(Draw, DegenerateInputsDrawNothingOrADot) {
  image::Image im = white(10, 10);
  drawPolyline(im, {}, 2, rgb(0x000000));
  drawLine(im, {5, 5}, {5, 5}, 0, rgb(0x000000));
  fillCircle(im, {5, 5}, 0, rgb(0x000000));
  EXPECT_EQ(im, white(10, 10));
  drawLine(im, {5, 5}, {5, 5}, 2, rgb(0x000000));  // a round dot
  EXPECT_LT(at(im, 5, 5)[0], 128);
  // Far outside coordinates are clipped, not overflowed.
  drawLine(im, {-1e300, 0}, {1e300, 1e300}, 3, rgb(0x000000));
}

}  // namespace
}  // namespace articula::canvas
