#include "render/pixel_cover.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

namespace articula::render {
namespace {

// The x-extent of the convex hull of `box` within the horizontal band y0 <= y <= y1, as
// [lo, hi] (lo > hi: the hull misses the band). That part of the hull is convex, and its corners
// are corners of the box inside the band or crossings of the band's lines by hull edges, all of
// them among the segments between two corners: the ones inside the hull add nothing beyond it.
void extentInBand(const ProjectedBox& box, double y0, double y1, double& lo, double& hi) {
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (std::size_t i = 0; i < box.size(); ++i) {
    const Eigen::Vector2d& p = box[i];
    if (p.y() >= y0 && p.y() <= y1) {
      lo = std::min(lo, p.x());
      hi = std::max(hi, p.x());
    }
    for (std::size_t j = i + 1; j < box.size(); ++j) {
      const Eigen::Vector2d& q = box[j];
      if (p.y() == q.y()) continue;  // level: its ends are corners, counted above
      for (const double y : {y0, y1}) {
        const double t = (y - p.y()) / (q.y() - p.y());
        if (t < 0 || t > 1) continue;
        const double x = p.x() + t * (q.x() - p.x());
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  }
}

}  // namespace

std::vector<PixelRect> coverOfBoxes(std::span<const ProjectedBox> boxes, int width, int height,
                                    int cellSize, double pad) {
  if (width <= 0 || height <= 0 || cellSize <= 0) return {};
  const int columns = (width + cellSize - 1) / cellSize, rows = (height + cellSize - 1) / cellSize;
  // The cell of a pixel coordinate, kept within [-1, count] before it becomes an int: a corner
  // just in front of the camera projects billions of pixels away.
  const auto cellOf = [cellSize](double pixel, int count) {
    return static_cast<int>(
        std::clamp(std::floor(pixel / cellSize), -1.0, static_cast<double>(count)));
  };
  std::vector<unsigned char> covered(
      static_cast<std::size_t>(columns) * static_cast<std::size_t>(rows), 0);
  for (const ProjectedBox& box : boxes) {
    double yLo = std::numeric_limits<double>::infinity(), yHi = -yLo;
    for (const Eigen::Vector2d& p : box) {
      yLo = std::min(yLo, p.y());
      yHi = std::max(yHi, p.y());
    }
    if (!(yHi + pad >= 0 && yLo - pad <= height)) continue;  // off the image (or not a number)
    const int rowLo = std::max(0, cellOf(yLo - pad, rows)),
              rowHi = std::min(rows - 1, cellOf(yHi + pad, rows));
    for (int r = rowLo; r <= rowHi; ++r) {
      double lo = 0, hi = 0;
      extentInBand(box, static_cast<double>(r) * cellSize - pad,
                   static_cast<double>(r + 1) * cellSize + pad, lo, hi);
      if (!(lo <= hi) || hi + pad < 0 || lo - pad > width) continue;
      const int c0 = std::max(0, cellOf(lo - pad, columns)),
                c1 = std::min(columns - 1, cellOf(hi + pad, columns));
      for (int c = c0; c <= c1; ++c)
        covered[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns) +
                static_cast<std::size_t>(c)] = 1;
    }
  }

  std::vector<PixelRect> rects;
  std::vector<std::size_t> below, here;  // the rectangles that reach the row below / this row
  for (int r = 0; r < rows; ++r) {
    here.clear();
    const int y0 = r * cellSize, y1 = std::min(height, (r + 1) * cellSize);
    for (int c = 0; c < columns;) {
      if (!covered[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns) +
                   static_cast<std::size_t>(c)]) {
        ++c;
        continue;
      }
      int end = c;
      while (end + 1 < columns &&
             covered[static_cast<std::size_t>(r) * static_cast<std::size_t>(columns) +
                     static_cast<std::size_t>(end + 1)])
        ++end;
      const int x0 = c * cellSize, x1 = std::min(width, (end + 1) * cellSize);
      const auto same = std::find_if(below.begin(), below.end(), [&](std::size_t i) {
        return rects[i].x == x0 && rects[i].width == x1 - x0;
      });
      if (same != below.end()) {
        rects[*same].height = y1 - rects[*same].y;
        here.push_back(*same);
      } else {
        rects.push_back({x0, y0, x1 - x0, y1 - y0});
        here.push_back(rects.size() - 1);
      }
      c = end + 1;
    }
    std::swap(below, here);
  }
  return rects;
}

}  // namespace articula::render
