// coverOfBoxes: the cells a projected box can reach, as rectangles that do not overlap. Checked on
// hand-placed boxes and, for a diagonal one, against points sampled inside its hull.
#include "render/pixel_cover.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>

namespace articula::render {
namespace {

// The eight corners of an image-aligned rectangle (each twice: a box seen along its depth).
ProjectedBox flatBox(double x0, double y0, double x1, double y1) {
  return {Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0), Eigen::Vector2d(x0, y1),
          Eigen::Vector2d(x1, y1), Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y0),
          Eigen::Vector2d(x0, y1), Eigen::Vector2d(x1, y1)};
}

// A thin box from `a` to `b`, `halfWidth` to either side, a little deeper at one end.
ProjectedBox diagonalBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double halfWidth) {
  const Eigen::Vector2d n = Eigen::Vector2d(a.y() - b.y(), b.x() - a.x()).normalized() * halfWidth;
  return {a + n, a - n, b + n, b - n, a + 1.2 * n, a - 1.2 * n, b + 0.8 * n, b - 0.8 * n};
}

bool inside(const PixelRect& r, const Eigen::Vector2d& p) {
  return p.x() >= r.x && p.x() <= r.x + r.width && p.y() >= r.y && p.y() <= r.y + r.height;
}

long long area(const std::vector<PixelRect>& rects) {
  long long a = 0;
  for (const PixelRect& r : rects) a += static_cast<long long>(r.width) * r.height;
  return a;
}

void expectNoOverlap(const std::vector<PixelRect>& rects) {
  for (std::size_t i = 0; i < rects.size(); ++i)
    for (std::size_t j = i + 1; j < rects.size(); ++j) {
      const PixelRect &a = rects[i], &b = rects[j];
      const bool apart = a.x + a.width <= b.x || b.x + b.width <= a.x || a.y + a.height <= b.y ||
                         b.y + b.height <= a.y;
      EXPECT_TRUE(apart) << "rectangles " << i << " and " << j << " overlap";
    }
}

// The one rectangle that a box on a 640 x 480 image in 16-pixel cells is covered by, as x, y,
// width, height.
std::array<int, 4> onlyRectangleOf(const ProjectedBox& box, double pad = 2.0) {
  const std::vector<PixelRect> cover =
      coverOfBoxes(std::vector<ProjectedBox>{box}, 640, 480, 16, pad);
  EXPECT_EQ(cover.size(), 1u);
  if (cover.empty()) return {};
  return {cover[0].x, cover[0].y, cover[0].width, cover[0].height};
}

TEST(CoverOfBoxes, ATinyBoxIsTheOneCellItIsIn) {
  EXPECT_EQ(onlyRectangleOf(flatBox(100.2, 50.2, 101.0, 51.0)), (std::array{96, 48, 16, 16}));
}

TEST(CoverOfBoxes, PaddingReachesIntoTheNextCell) {
  // 1 pixel short of x = 112: with 2 pixels of padding the next column is covered too.
  EXPECT_EQ(onlyRectangleOf(flatBox(100.0, 50.0, 111.0, 51.0)), (std::array{96, 48, 32, 16}));
  EXPECT_EQ(onlyRectangleOf(flatBox(100.0, 50.0, 111.0, 51.0), 0.5), (std::array{96, 48, 16, 16}));
}

TEST(CoverOfBoxes, AnAlignedBoxIsOneRectangleOfWholeCells) {
  // Columns 2-4 and rows 1-3: the rows span the same columns and merge.
  EXPECT_EQ(onlyRectangleOf(flatBox(35.0, 20.0, 75.0, 60.0)), (std::array{32, 16, 48, 48}));
}

TEST(CoverOfBoxes, IsClippedToTheImageAndEmptyOffIt) {
  const std::vector<ProjectedBox> partly{flatBox(-50.0, 290.0, 20.0, 400.0)};
  const std::vector<PixelRect> cover =
      coverOfBoxes(partly, 100, 300, 16, 2.0);  // 300 = 18.75 cells
  ASSERT_EQ(cover.size(), 1u);
  EXPECT_EQ(cover[0].x, 0);
  EXPECT_EQ(cover[0].width, 32);
  EXPECT_EQ(cover[0].y, 288);  // 290 less the padding is in row 18
  EXPECT_EQ(cover[0].y + cover[0].height, 300) << "the last row is cut at the image's edge";
  const std::vector<ProjectedBox> off{flatBox(-90.0, 10.0, -10.0, 40.0),
                                      flatBox(10.0, 320.0, 40.0, 400.0)};
  EXPECT_TRUE(coverOfBoxes(off, 100, 300, 16, 2.0).empty());
  const std::vector<ProjectedBox> both{partly[0], flatBox(60.0, 10.0, 70.0, 20.0)};
  expectNoOverlap(coverOfBoxes(both, 100, 300, 16, 2.0));
}

// All of the cover's rectangles, as x, y, width, height, in its order.
std::vector<std::array<int, 4>> rectanglesOf(const std::vector<ProjectedBox>& boxes) {
  const std::vector<PixelRect> cover = coverOfBoxes(boxes, 640, 480, 16, 2.0);
  expectNoOverlap(cover);
  std::vector<std::array<int, 4>> out;
  for (const PixelRect& r : cover) out.push_back({r.x, r.y, r.width, r.height});
  return out;
}

TEST(CoverOfBoxes, RowsMergeOnlyWhenTheyTouchAndSpanTheSameColumns) {
  // Rows 1-2 and 4-5 over the same columns, row 3 empty: two rectangles, not one across the gap.
  EXPECT_EQ(rectanglesOf({flatBox(35, 20, 75, 40), flatBox(35, 70, 75, 90)}),
            (std::vector<std::array<int, 4>>{{32, 16, 48, 32}, {32, 64, 48, 32}}));
  // An L: rows 1-2 over columns 2-4, row 3 over columns 2-7.
  EXPECT_EQ(rectanglesOf({flatBox(35, 20, 75, 40), flatBox(35, 52, 120, 60)}),
            (std::vector<std::array<int, 4>>{{32, 16, 48, 32}, {32, 48, 96, 16}}));
  // Two boxes side by side in the same rows, a column apart: a rectangle each.
  EXPECT_EQ(rectanglesOf({flatBox(35, 20, 42, 40), flatBox(70, 20, 75, 40)}),
            (std::vector<std::array<int, 4>>{{32, 16, 16, 32}, {64, 16, 16, 32}}));
}

TEST(CoverOfBoxes, ACornerFarOffTheImageStillCoversWhatCrossesIt) {
  // A corner just in front of the camera projects billions of pixels away: the box still
  // covers the cells it crosses (here its corner at the centre of the image, and beyond).
  ProjectedBox box = flatBox(300, 200, 330, 230);
  box[3] = Eigen::Vector2d(4e12, 3e12);
  box[7] = Eigen::Vector2d(-4e12, 3e12);
  const std::vector<PixelRect> cover =
      coverOfBoxes(std::vector<ProjectedBox>{box}, 640, 480, 16, 2.0);
  expectNoOverlap(cover);
  EXPECT_GT(area(cover), 640 * 120) << "the wedge above the box widens past the image's sides";
  bool centre = false;
  for (const PixelRect& r : cover) centre = centre || inside(r, Eigen::Vector2d(315, 215));
  EXPECT_TRUE(centre);
}

TEST(CoverOfBoxes, ADiagonalBoxIsCoveredEverywhereByFarLessThanItsRectangle) {
  const Eigen::Vector2d a(20, 30), b(600, 410);
  const std::vector<ProjectedBox> boxes{diagonalBox(a, b, 12.0), flatBox(500.0, 20.0, 540.0, 60.0)};
  const std::vector<PixelRect> cover = coverOfBoxes(boxes, 640, 480, 16, 2.0);
  expectNoOverlap(cover);
  // Every point of either hull, and every point within the padding of one, is in the cover:
  // points on the segments between two corners (the hull's edges among them, where a mistake
  // would show first) and mixes of all corners, each moved up to 1.99 pixels any way.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const auto expectCovered = [&](Eigen::Vector2d p) {
    const double angle = 6.283185307179586 * unit(rng);
    p += 1.99 * std::sqrt(unit(rng)) * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    bool found = false;
    for (const PixelRect& r : cover) found = found || inside(r, p);
    EXPECT_TRUE(found) << "(" << p.x() << ", " << p.y() << ") is in no rectangle";
    return found;
  };
  for (const ProjectedBox& box : boxes) {
    for (const Eigen::Vector2d& p : box)
      for (const Eigen::Vector2d& q : box)
        for (int k = 0; k <= 200; ++k)
          if (!expectCovered(p + (q - p) * (k / 200.0))) return;
    for (int k = 0; k < 5000; ++k) {
      Eigen::Vector2d p = Eigen::Vector2d::Zero();
      double total = 0;
      for (const Eigen::Vector2d& corner : box) {
        const double w = unit(rng);
        p += w * corner;
        total += w;
      }
      if (!expectCovered(p / total)) return;
    }
  }
  // The diagonal box's bounding rectangle alone is 580 x 400 pixels.
  EXPECT_LT(area(cover), 580 * 400 / 4);
  EXPECT_GT(area(cover), 24 * 690);  // at least the band's own area
}

}  // namespace
}  // namespace articula::render
