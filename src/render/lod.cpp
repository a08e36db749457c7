#include "render/lod.hpp"

#include <meshoptimizer.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>

namespace articula::render {
namespace {

float normalSpread(std::span<const Eigen::Vector3f> normals, std::span<const std::uint32_t> indices) {
  if (normals.empty()) return 0;
  float smallestCos = 1;
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3)
    for (std::size_t e = 0; e < 3; ++e) {
      const Eigen::Vector3f a = normals[indices[t + e]].normalized();
      const Eigen::Vector3f b = normals[indices[t + (e + 1) % 3]].normalized();
      smallestCos = std::min(smallestCos, a.dot(b));
    }
  return std::acos(std::clamp(smallestCos, -1.0f, 1.0f));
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
  // The simplifier's errors are relative to the part's extent; this turns them into model units.
  const float scale = meshopt_simplifyScale(xyz, positions.size(), sizeof(Eigen::Vector3f));
  std::vector<std::uint32_t> source(indices.begin() + first, indices.begin() + first + count);
  for (std::uint32_t& i : source) i -= base;
  levels[0].normalSpread = normalSpread(normals, source);
  std::vector<std::uint32_t> simplified(source.size());
  float error = 0;
  while (true) {
    const std::size_t target = source.size() / 6 * 3;  // half the triangles
    if (target / 3 < kMinLodTriangles) break;
    float levelError = 0;
    // At most a tenth of the extent per level: the renderer draws a level only where its error is
    // under a pixel, so coarser ones would rarely be drawn.
    const std::size_t kept =
        meshopt_simplify(simplified.data(), source.data(), source.size(), xyz, positions.size(),
                         sizeof(Eigen::Vector3f), target, 0.1f, meshopt_SimplifyLockBorder, &levelError);
    if (kept == 0 || kept > source.size() * 85 / 100) break;
    const std::span<const std::uint32_t> level(simplified.data(), kept);
    const float spread = normalSpread(normals, level);
    if (spread > kMaxLodNormalSpread) break;
    error += kLodErrorMargin * levelError * scale;
    levels.push_back({static_cast<std::uint32_t>(indices.size()), static_cast<std::uint32_t>(kept), error, spread});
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
