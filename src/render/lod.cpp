#include "render/lod.hpp"

#include <meshoptimizer.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "geometry/closest_point.hpp"

namespace articula::render {
namespace {

// Triangles in a uniform grid of cubic cells, for the distance from a point to their surface.
class TriangleGrid {
 public:
  TriangleGrid(std::span<const Eigen::Vector3f> positions, std::span<const std::uint32_t> triangles)
      : positions_(positions), triangles_(triangles) {
    lo_ = hi_ = positions[triangles[0]].cast<double>();
    for (const std::uint32_t i : triangles) {
      lo_ = lo_.cwiseMin(positions[i].cast<double>());
      hi_ = hi_.cwiseMax(positions[i].cast<double>());
    }
    // Twice the cube root of the triangles on the longest side: a few triangles a cell on a surface.
    const double longest = std::max((hi_ - lo_).maxCoeff(), 1e-12);
    const double perSide = std::clamp(2 * std::cbrt(static_cast<double>(triangles.size() / 3)), 1.0, 64.0);
    cell_ = longest / perSide;
    for (int k = 0; k < 3; ++k)
      size_[k] = std::max(1, static_cast<int>(std::ceil((hi_[k] - lo_[k]) / cell_)));
    // Each cell's triangles are entries_[start_[c], start_[c + 1]): counted, then placed.
    start_.assign(static_cast<std::size_t>(size_[0]) * static_cast<std::size_t>(size_[1]) *
                      static_cast<std::size_t>(size_[2]) + 1,
                  0);
    forEachCell([&](std::size_t c, std::uint32_t) { ++start_[c + 1]; });
    for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    entries_.resize(start_.back());
    std::vector<std::uint32_t> filled(start_.begin(), start_.end() - 1);
    forEachCell([&](std::size_t c, std::uint32_t t) { entries_[filled[c]++] = t; });
  }

  struct Nearest {
    double distance = std::numeric_limits<double>::infinity();
    std::uint32_t triangle = 0;  // the index of its first corner in the grid's triangle list
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
  };

  // The nearest point of the triangles to p.
  Nearest nearest(const Eigen::Vector3d& p) const {
    Nearest best;
    search(p, [&] { return best.distance; }, [&](std::uint32_t t, const Eigen::Vector3d& q, double d) {
      if (d < best.distance) best = {d, t, q};
    });
    return best;
  }

  // Calls f(t, q, d) for the triangles of the cells around p's, shell by shell (q the triangle's
  // point nearest p, d the distance), until every cell left is farther from p than limit(), which
  // f may lower as it goes.
  template <typename Limit, typename F>
  void search(const Eigen::Vector3d& p, Limit limit, F f) const {
    const Eigen::Vector3i c = cellOf(p);
    // How far p is from the faces of its own cell (0 outside the grid, where its cell is clamped):
    // every cell beyond shell r is at least r cells' widths plus this from p.
    double margin = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const double into = p[k] - (lo_[k] + c[k] * cell_);
      margin = std::min(margin, std::min(into, cell_ - into));
    }
    margin = std::max(margin, 0.0);
    const int widest = std::max({size_[0], size_[1], size_[2]});
    for (int r = 0; r <= widest; ++r) {
      for (int z = c.z() - r; z <= c.z() + r; ++z)
        for (int y = c.y() - r; y <= c.y() + r; ++y)
          for (int x = c.x() - r; x <= c.x() + r; ++x) {
            if (std::max({std::abs(x - c.x()), std::abs(y - c.y()), std::abs(z - c.z())}) != r) continue;
            if (x < 0 || y < 0 || z < 0 || x >= size_[0] || y >= size_[1] || z >= size_[2]) continue;
            const std::size_t cell = index(x, y, z);
            for (std::uint32_t e = start_[cell]; e < start_[cell + 1]; ++e) {
              const std::uint32_t t = entries_[e];
              const Eigen::Vector3d q = geometry::closestOnTriangle(p, corner(t, 0), corner(t, 1), corner(t, 2));
              f(t, q, (q - p).norm());
            }
          }
      if (limit() <= r * cell_ + margin) break;
    }
  }

  double cell() const { return cell_; }

  Eigen::Vector3d corner(std::uint32_t t, std::uint32_t k) const { return positions_[triangles_[t + k]].cast<double>(); }
  std::uint32_t vertex(std::uint32_t t, std::uint32_t k) const { return triangles_[t + k]; }

 private:
  // f(cell, first corner's index) for every cell that each triangle's bounding box overlaps.
  template <typename F>
  void forEachCell(F f) const {
    for (std::uint32_t t = 0; t + 2 < triangles_.size(); t += 3) {
      Eigen::Vector3d a = corner(t, 0), b = a;
      for (std::uint32_t v = 1; v < 3; ++v) {
        a = a.cwiseMin(corner(t, v));
        b = b.cwiseMax(corner(t, v));
      }
      const Eigen::Vector3i from = cellOf(a), to = cellOf(b);
      for (int z = from.z(); z <= to.z(); ++z)
        for (int y = from.y(); y <= to.y(); ++y)
          for (int x = from.x(); x <= to.x(); ++x) f(index(x, y, z), t);
    }
  }

  Eigen::Vector3i cellOf(const Eigen::Vector3d& p) const {
    Eigen::Vector3i c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::floor((p[k] - lo_[k]) / cell_)), 0, size_[k] - 1);
    return c;
  }
  std::size_t index(int x, int y, int z) const {
    return (static_cast<std::size_t>(z) * static_cast<std::size_t>(size_[1]) + static_cast<std::size_t>(y)) *
               static_cast<std::size_t>(size_[0]) +
           static_cast<std::size_t>(x);
  }

  std::span<const Eigen::Vector3f> positions_;
  std::span<const std::uint32_t> triangles_;
  Eigen::Vector3d lo_, hi_;
  double cell_ = 1;
  int size_[3] = {1, 1, 1};
  std::vector<std::uint32_t> start_, entries_;
};

// The unit normal that interpolation across triangle t of `grid` gives at its point q.
Eigen::Vector3d normalAt(const TriangleGrid& grid, std::span<const Eigen::Vector3f> normals, std::uint32_t t,
                         const Eigen::Vector3d& q) {
  const Eigen::Vector3d a = grid.corner(t, 0), b = grid.corner(t, 1), c = grid.corner(t, 2);
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area = n.squaredNorm();
  Eigen::Vector3d w(1.0 / 3, 1.0 / 3, 1.0 / 3);  // a degenerate triangle: its corners alike
  if (area > 0) {
    w.y() = (q - a).cross(c - a).dot(n) / area;
    w.z() = (b - a).cross(q - a).dot(n) / area;
    w.x() = 1 - w.y() - w.z();
  }
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::uint32_t k = 0; k < 3; ++k) sum += w[k] * normals[grid.vertex(t, k)].cast<double>().normalized();
  return sum.normalized();
}

// Of the triangles of `grid` about as near p as the nearest (within twice its distance), the
// smallest angle between `reference` and the normal interpolated at the triangle's point nearest p.
// Near a crease or across a thin wall the nearest triangle can be the other face's by a hair; its
// normal is not the one this surface should be compared with.
double matchingNormalAngle(const TriangleGrid& grid, std::span<const Eigen::Vector3f> normals, const Eigen::Vector3d& p,
                           double nearest, const Eigen::Vector3d& reference) {
  const double reach = 2 * nearest + 1e-6 * grid.cell();
  double smallest = std::numbers::pi;
  grid.search(p, [&] { return reach; }, [&](std::uint32_t t, const Eigen::Vector3d& q, double d) {
    if (d <= reach)
      smallest = std::min(smallest, std::acos(std::clamp(reference.dot(normalAt(grid, normals, t, q)), -1.0, 1.0)));
  });
  return smallest;
}

struct Deviation {
  double distance = 0;  // model units
  double normal = 0;    // radians
};

// How far apart the surfaces of `part` and `level` (index lists over the same positions) are, and
// how far apart the normals that each interpolates there, sampled both ways: each vertex of the
// part that the level left out against the level's nearest point, and each level triangle's
// centroid and edge midpoints against the part's nearest point.
Deviation measuredDeviation(std::span<const Eigen::Vector3f> positions, std::span<const Eigen::Vector3f> normals,
                            std::span<const std::uint32_t> part, const TriangleGrid& partGrid,
                            std::span<const std::uint32_t> level) {
  const TriangleGrid levelGrid(positions, level);
  std::vector<bool> onLevel(positions.size(), false), seen(positions.size(), false);
  for (const std::uint32_t i : level) onLevel[i] = true;
  Deviation worst;
  for (const std::uint32_t i : part) {
    if (onLevel[i] || seen[i]) continue;
    seen[i] = true;
    const Eigen::Vector3d p = positions[i].cast<double>();
    const TriangleGrid::Nearest q = levelGrid.nearest(p);
    worst.distance = std::max(worst.distance, q.distance);
    if (!normals.empty())
      worst.normal = std::max(worst.normal, matchingNormalAngle(levelGrid, normals, p, q.distance,
                                                                normals[i].cast<double>().normalized()));
  }
  for (std::uint32_t t = 0; t + 2 < level.size(); t += 3) {
    const Eigen::Vector3d a = levelGrid.corner(t, 0), b = levelGrid.corner(t, 1), c = levelGrid.corner(t, 2);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d((a + b + c) / 3), Eigen::Vector3d((a + b) / 2),
                                     Eigen::Vector3d((b + c) / 2), Eigen::Vector3d((c + a) / 2)}) {
      const TriangleGrid::Nearest q = partGrid.nearest(p);
      worst.distance = std::max(worst.distance, q.distance);
      if (!normals.empty())
        worst.normal = std::max(worst.normal, matchingNormalAngle(partGrid, normals, p, q.distance,
                                                                  normalAt(levelGrid, normals, t, p)));
    }
  }
  return worst;
}

}  // namespace

std::vector<LodLevel> buildLods(std::span<const Eigen::Vector3f> positions, std::span<const Eigen::Vector3f> normals,
                                std::uint32_t base, std::vector<std::uint32_t>& indices, std::uint32_t first,
                                std::uint32_t count) {
  std::vector<LodLevel> levels{{first, count, 0.0f, 0.0f}};
  if (count / 3 < 2 * kMinLodTriangles || positions.empty()) return levels;
  if (normals.size() != positions.size()) normals = {};
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "positions are read as packed float triples");
  const float* xyz = positions.data()->data();
  std::vector<std::uint32_t> source(indices.begin() + first, indices.begin() + first + count);
  for (std::uint32_t& i : source) i -= base;
  const std::vector<std::uint32_t> part = source;
  const TriangleGrid partGrid(positions, part);
  std::vector<std::uint32_t> simplified(source.size());
  while (true) {
    const std::size_t target = static_cast<std::size_t>(static_cast<double>(source.size()) * static_cast<double>(kLodStep)) / 3 * 3;
    if (target / 3 < kMinLodTriangles) break;
    // At most a tenth of the extent per level, by the simplifier's own estimate: the renderer draws
    // a level only where its error is under a few pixels, so coarser ones would rarely be drawn.
    const std::size_t kept =
        meshopt_simplify(simplified.data(), source.data(), source.size(), xyz, positions.size(),
                         sizeof(Eigen::Vector3f), target, 0.1f, meshopt_SimplifyLockBorder, nullptr);
    if (kept == 0 || kept > source.size() * 85 / 100) break;
    const std::span<const std::uint32_t> level(simplified.data(), kept);
    const Deviation deviation = measuredDeviation(positions, normals, part, partGrid, level);
    if (deviation.normal > static_cast<double>(kMaxLodNormalDeviation)) break;
    levels.push_back({static_cast<std::uint32_t>(indices.size()), static_cast<std::uint32_t>(kept),
                      static_cast<float>(deviation.distance), static_cast<float>(deviation.normal)});
    for (const std::uint32_t i : level) indices.push_back(base + i);
    source.assign(level.begin(), level.end());
  }
  return levels;
}

std::size_t chooseLod(std::span<const LodLevel> levels, double unitsToPixels, double maxPixels) {
  if (!std::isfinite(unitsToPixels)) return 0;
  std::size_t chosen = 0;
  for (std::size_t k = 1; k < levels.size(); ++k)
    if (static_cast<double>(levels[k].error) * unitsToPixels <= maxPixels) chosen = k;
  return chosen;
}

double pixelsPerUnit(const Eigen::Matrix4d& clipFromWorld, int width, int height, const Eigen::Vector3d& c,
                     double r) {
  const Eigen::Vector4d clip = clipFromWorld * c.homogeneous();
  const double nearestW = clip.w() - r * clipFromWorld.row(3).head<3>().norm();
  if (!(nearestW > 0)) return std::numeric_limits<double>::infinity();
  const double perUnitAtW1 = std::max(clipFromWorld.row(0).head<3>().norm() * 0.5 * width,
                                      clipFromWorld.row(1).head<3>().norm() * 0.5 * height);
  return perUnitAtW1 / nearestW;
}

}  // namespace articula::render
