#pragma once
// Where on the image a figure can be: the MSAA figure layer is cleared and composited only there
// (renderer.cpp), so the work follows the figure's outline rather than its bounding rectangle.
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

namespace articula::render {

// A rectangle of the image in GL's pixels: from the bottom left, x right, y up.
struct PixelRect {
  int x = 0, y = 0, width = 0, height = 0;
};

// The corners of a box projected onto the image, in GL's pixels (any order).
using ProjectedBox = std::array<Eigen::Vector2d, 8>;

// The cells (cellSize pixels square, from the bottom left) of a width x height image that come
// within `pad` pixels of the convex hull of a box's projected corners, for every box, as
// rectangles that do not overlap (so that a blend drawn once in each blends each pixel once):
// each row of cells' runs, a run merged with the one below when they span the same columns.
// Clipped to the image; empty if no box reaches it.
std::vector<PixelRect> coverOfBoxes(std::span<const ProjectedBox> boxes, int width, int height,
                                    int cellSize, double pad);

}  // namespace articula::render
