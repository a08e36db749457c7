// What is computed from the passes besides colour: 16-bit depth (rounding, the floor of 1, the
// saturation count), the box each id covers, and the pictures `articula visualize` writes.
#include "image/passes.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <optional>
#include <set>
#include <vector>

namespace articula::image {
namespace {

DepthImage depthOf(int w, int h, std::vector<float> values) {
  DepthImage d(w, h, 1);
  d.samples = std::move(values);
  return d;
}

TEST(QuantizeDepth, RoundsToTheNearestUnitKeepsNothingAtZeroAndNeverMakesADrawnPixelZero) {
  const DepthImage depth = depthOf(6, 1, {0.0f, 1.23444f, 1.23456f, 0.00001f, 2.0f, 6.5535f});
  Image16 out;
  const DepthQuantization q = quantizeDepth(depth, 1e-4, out);
  ASSERT_EQ(out.width, 6);
  ASSERT_EQ(out.channels, 1);
  EXPECT_EQ(out.samples, (std::vector<std::uint16_t>{0, 12344, 12346, 1, 20000, 65535}));
  EXPECT_EQ(q.saturated, 0u);
  EXPECT_NEAR(q.maxDepth, 6.5535, 1e-6);
}

TEST(QuantizeDepth, SaturatesBeyondTheRangeAndCountsThePixels) {
  const DepthImage depth = depthOf(4, 1, {7.0f, 0.0f, 9.5f, 1.0f});
  Image16 out;
  const DepthQuantization q = quantizeDepth(depth, 1e-4, out);
  EXPECT_EQ(out.samples, (std::vector<std::uint16_t>{65535, 0, 65535, 10000}));
  EXPECT_EQ(q.saturated, 2u);
  EXPECT_NEAR(q.maxDepth, 9.5, 1e-6);
  // A coarser scale holds it: one unit is a millimetre.
  EXPECT_EQ(quantizeDepth(depth, 1e-3, out).saturated, 0u);
  EXPECT_EQ(out.samples, (std::vector<std::uint16_t>{7000, 0, 9500, 1000}));
}

TEST(QuantizeDepth, RefusesAScaleThatIsNotPositive) {
  Image16 out;
  EXPECT_THROW(quantizeDepth(depthOf(1, 1, {1}), 0, out), std::invalid_argument);
  EXPECT_THROW(quantizeDepth(depthOf(1, 1, {1}), -1e-4, out), std::invalid_argument);
}

TEST(IdBoxes, AreTheSmallestBoxesAroundEachIdsPixelsAndNothingForAnAbsentId) {
  Image16 ids(5, 4, 1);
  const auto set = [&](int x, int y, std::uint16_t id) { ids.pixel(x, y)[0] = id; };
  set(1, 0, 1);
  set(3, 2, 1);
  set(0, 3, 3);
  set(4, 3, 9);  // beyond the count: ignored
  const std::vector<std::optional<PixelBox>> boxes = idBoxes(ids, 3);
  ASSERT_EQ(boxes.size(), 3u);
  EXPECT_EQ(boxes[0], (PixelBox{1, 0, 3, 2}));
  EXPECT_EQ(boxes[1], std::nullopt);
  EXPECT_EQ(boxes[2], (PixelBox{0, 3, 0, 3}));
}

TEST(Visualize, DepthIsWhiteNearestDarkFarthestAndBlackWhereNothingWasDrawn) {
  Image16 depth(3, 1, 1);
  depth.samples = {0, 20000, 30000};
  const Image picture = visualizeDepth(depth);
  EXPECT_EQ(picture.pixel(0, 0)[0], 0);
  EXPECT_EQ(picture.pixel(1, 0)[0], 255);
  EXPECT_EQ(picture.pixel(2, 0)[0], 40);
  EXPECT_EQ(picture.pixel(2, 0)[3], 255);
}

TEST(Visualize, IdsGetDistinctColoursAndTheBackgroundIsBlack) {
  Image16 ids(9, 1, 1);
  for (int i = 0; i < 9; ++i) ids.pixel(i, 0)[0] = static_cast<std::uint16_t>(i);
  const Image picture = visualizeIds(ids);
  EXPECT_EQ(picture.pixel(0, 0)[0] + picture.pixel(0, 0)[1] + picture.pixel(0, 0)[2], 0);
  std::set<std::vector<int>> colours;
  for (int i = 1; i < 9; ++i) {
    const std::uint8_t* p = picture.pixel(i, 0);
    colours.insert({p[0], p[1], p[2]});
  }
  EXPECT_EQ(colours.size(), 8u);
}

TEST(Visualize, NormalsKeepTheTopByteOfEachChannel) {
  Image16 normals(1, 1, 3);
  normals.samples = {65535, 32768, 0};
  const Image picture = visualizeNormals(normals);
  EXPECT_EQ(picture.pixel(0, 0)[0], 255);
  EXPECT_EQ(picture.pixel(0, 0)[1], 128);
  EXPECT_EQ(picture.pixel(0, 0)[2], 0);
}

}  // namespace
}  // namespace articula::image
