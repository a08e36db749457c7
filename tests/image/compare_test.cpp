#include "image/compare.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace articula::image {
namespace {

// A deterministic, non-uniform opaque image so that tests do not pass by accident on flat colour.
Image gradient(int w, int h) {
  Image im(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = im.pixel(x, y);
      p[0] = static_cast<std::uint8_t>((x * 7 + y * 3) % 256);
      p[1] = static_cast<std::uint8_t>((x * 2 + y * 11) % 256);
      p[2] = static_cast<std::uint8_t>((x + y) % 256);
      p[3] = 255;
    }
  }
  return im;
}

TEST(Compare, IdenticalImagesAreAlike) {
  const Image a = gradient(32, 24);
  const CompareResult r = compare(a, a);
  EXPECT_TRUE(r.sameSize);
  EXPECT_TRUE(r.alike);
  EXPECT_EQ(r.differing, 0u);
  EXPECT_EQ(r.total, 32u * 24u);
  EXPECT_EQ(r.fraction, 0.0);
  EXPECT_EQ(r.maxDifference, 0);
  EXPECT_EQ(r.psnr, std::numeric_limits<double>::infinity());
  EXPECT_EQ(summary(r, {}), "alike: identical (768 pixels)");
}

TEST(Compare, OneChangedPixelAtThresholdDoesNotCount) {
  const Image a = gradient(40, 25);
  Image b = a;
  b.pixel(5, 6)[1] = static_cast<std::uint8_t>(a.pixel(5, 6)[1] + 3);  // exactly the threshold
  const CompareResult r = compare(a, b);
  EXPECT_EQ(r.differing, 0u);
  EXPECT_EQ(r.maxDifference, 3);
  EXPECT_TRUE(r.alike);
  EXPECT_TRUE(std::isfinite(r.psnr));
}

TEST(Compare, OneChangedPixelAboveThresholdCounts) {
  const Image a = gradient(40, 25);
  Image b = a;
  b.pixel(5, 6)[1] = static_cast<std::uint8_t>(a.pixel(5, 6)[1] + 4);
  const CompareResult r = compare(a, b);
  EXPECT_EQ(r.differing, 1u);
  EXPECT_EQ(r.maxDifference, 4);
  EXPECT_DOUBLE_EQ(r.fraction, 1.0 / 1000.0);
}

TEST(Compare, AlphaDifferenceCounts) {
  const Image a = gradient(8, 8);
  Image b = a;
  b.pixel(1, 1)[3] = 0;
  const CompareResult r = compare(a, b);
  EXPECT_EQ(r.differing, 1u);
  EXPECT_EQ(r.maxDifference, 255);
  EXPECT_TRUE(std::isfinite(r.psnr));
}

TEST(Compare, FractionExactlyAtLimitPasses) {
  // 40x25 = 1000 pixels: with the default 0.1%, one differing pixel passes and two fail.
  const Image a = gradient(40, 25);
  Image b = a;
  b.pixel(0, 0)[0] = static_cast<std::uint8_t>(a.pixel(0, 0)[0] ^ 0x80);
  CompareResult r = compare(a, b);
  EXPECT_EQ(r.differing, 1u);
  EXPECT_EQ(r.fraction, CompareOptions{}.maxFraction);
  EXPECT_TRUE(r.alike);
  b.pixel(39, 24)[2] = static_cast<std::uint8_t>(a.pixel(39, 24)[2] ^ 0x80);
  r = compare(a, b);
  EXPECT_EQ(r.differing, 2u);
  EXPECT_FALSE(r.alike);

  // The same boundary with a custom limit: 3 of 100 pixels at 3%.
  const Image c = gradient(10, 10);
  Image d = c;
  for (int x = 0; x < 3; ++x) d.pixel(x, 0)[0] = static_cast<std::uint8_t>(c.pixel(x, 0)[0] ^ 0x40);
  EXPECT_TRUE(compare(c, d, {.threshold = 3, .maxFraction = 0.03}).alike);
  EXPECT_FALSE(compare(c, d, {.threshold = 3, .maxFraction = 0.029}).alike);
}

TEST(Compare, SizeMismatch) {
  const CompareResult r = compare(gradient(320, 240), gradient(640, 480));
  EXPECT_FALSE(r.sameSize);
  EXPECT_FALSE(r.alike);
  EXPECT_EQ(r.referenceSize, (Size{320, 240}));
  EXPECT_EQ(r.actualSize, (Size{640, 480}));
  EXPECT_EQ(summary(r, {}), "differ: sizes 320x240 and 640x480");
  // Same pixel count, other shape: still different sizes.
  EXPECT_FALSE(compare(gradient(4, 6), gradient(6, 4)).sameSize);
}

TEST(Compare, PsnrMatchesHandComputation) {
  // 2x2 images, 16 channel values; two channels differ, by 10 and by 20.
  // MSE = (100 + 400) / 16 = 31.25; PSNR = 10 log10(65025 / 31.25) = 33.1823... dB.
  Image a(2, 2);
  for (auto& v : a.rgba) v = 100;
  Image b = a;
  b.pixel(0, 0)[0] = 110;
  b.pixel(1, 1)[2] = 80;
  const CompareResult r = compare(a, b);
  EXPECT_NEAR(r.psnr, 10.0 * std::log10(65025.0 / 31.25), 1e-12);
  EXPECT_NEAR(r.psnr, 33.1823, 1e-4);
  EXPECT_EQ(r.differing, 2u);
  EXPECT_EQ(r.maxDifference, 20);
}

TEST(Compare, SummaryLine) {
  const Image a = gradient(40, 25);
  Image b = a;
  b.pixel(3, 3)[0] = static_cast<std::uint8_t>(a.pixel(3, 3)[0] ^ 0x40);
  b.pixel(4, 3)[0] = static_cast<std::uint8_t>(a.pixel(4, 3)[0] ^ 0x40);
  const CompareOptions options;
  const CompareResult r = compare(a, b, options);
  // MSE = 2 * 64^2 / 4000 = 2.048; PSNR = 10 log10(65025 / 2.048) = 45.0 dB.
  EXPECT_EQ(summary(r, options),
            "differ: 2 of 1000 pixels (0.200%) exceed 3/255; max difference 64/255; PSNR 45.0 dB "
            "(limit 0.100%)");
  const CompareOptions loose{.threshold = 3, .maxFraction = 0.01};
  EXPECT_EQ(summary(compare(a, b, loose), loose),
            "alike: 2 of 1000 pixels (0.200%) exceed 3/255; max difference 64/255; PSNR 45.0 dB "
            "(limit 1.000%)");
}

TEST(Compare, EmptyImagesAreAlike) {
  const CompareResult r = compare(Image{}, Image{});
  EXPECT_TRUE(r.alike);
  EXPECT_EQ(r.total, 0u);
}

TEST(DiffImage, ColoursAtDifferingAndEqualPixels) {
  Image a(4, 1);
  for (int x = 0; x < 4; ++x) {
    std::uint8_t* p = a.pixel(x, 0);
    p[0] = p[1] = p[2] = 255;  // white: luma 255, the lightest grey
    p[3] = 255;
  }
  a.pixel(3, 0)[0] = a.pixel(3, 0)[1] = a.pixel(3, 0)[2] = 0;  // black: the darkest grey
  Image b = a;
  b.pixel(1, 0)[1] = 255 - 4;  // just above the threshold of 3
  b.pixel(2, 0)[1] = 0;        // the largest difference
  const Image d = diffImage(a, b, 3);
  ASSERT_EQ(d.width, 4);
  ASSERT_EQ(d.height, 1);
  auto rgba = [&](int x) {
    const std::uint8_t* p = d.pixel(x, 0);
    return std::vector<int>{p[0], p[1], p[2], p[3]};
  };
  EXPECT_EQ(rgba(0), (std::vector<int>{176, 176, 176, 255}));  // equal, white reference
  EXPECT_EQ(rgba(3), (std::vector<int>{80, 80, 80, 255}));     // equal, black reference
  EXPECT_EQ(rgba(2), (std::vector<int>{255, 0, 0, 255}));      // largest difference: pure red
  const std::vector<int> small = rgba(1);                      // small difference: dull red
  EXPECT_GT(small[0], small[1] + 80);
  EXPECT_EQ(small[1], small[2]);
  EXPECT_LT(small[0], 255);
  EXPECT_GT(small[1], 0);
}

TEST(DiffImage, DifferentSizesThrow) {
  EXPECT_THROW(diffImage(Image(2, 2), Image(2, 3), 3), std::invalid_argument);
}

}  // namespace
}  // namespace articula::image
