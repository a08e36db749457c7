#pragma once
// Levels of detail: a mesh part's triangles simplified (meshoptimizer's edge collapse) into
// coarser index lists over the same vertices, each with the geometric error it was made with, so
// that the renderer can draw the coarsest one whose error projects to a fraction of a pixel. On
// llvmpipe a frame's cost follows the number of triangles more than the pixels they cover
// (docs/PERFORMANCE.md, "Against MuJoCo"), and CAD meshes often have several triangles a pixel.
// No GL here: the levels are computed on the CPU, and tests check them without a context.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace articula::render {

// One level: `indexCount` indices from `firstIndex` of the list that buildLods appended to.
struct LodLevel {
  std::uint32_t firstIndex = 0;
  std::uint32_t indexCount = 0;
  // How far apart the level's surface and the part's are, in model units (0 for the part itself),
  // measured both ways: the farthest vertex of the part from the level's triangles, and the
  // farthest centroid or edge midpoint of the level's triangles from the part's.
  float error = 0;
  // How far apart (radians) the normals interpolated across the level and across the part are at
  // the same places, measured at the same samples as `error`.
  float normalDeviation = 0;
};

// Each level keeps about this fraction of the triangles of the one before: smaller steps than
// halving let the cascade go further before kMaxLodNormalDeviation stops it.
inline constexpr float kLodStep = 0.7f;

// Parts with fewer than twice this many triangles keep level 0 alone; no level goes below it.
inline constexpr std::uint32_t kMinLodTriangles = 64;
// The most a level's interpolated normals may deviate from the part's (radians; 3 degrees): the
// key light's highlight (Blinn-Phong exponent 48) moves by a fraction of its width, and a long
// triangle that joins corners far apart on a curve (which shades as a band the part does not
// have) is not made.
inline constexpr float kMaxLodNormalDeviation = 0.05236f;

// The levels of one part, level 0 the part itself (`indices[first, first + count)`), each next one
// made from the one before with about kLodStep of its triangles, its indices appended to `indices`,
// and its error measured against the part. (The simplifier's own estimate measures distances to
// the planes of the part's triangles, not to the triangles: on a dense sphere the farthest vertex
// lay 2.5 times that estimate from the first level.)
// `positions` and `normals` (empty, or one per position) are the vertices the indices refer to,
// from `base` on (an index is `base + i`). Vertices on the part's open border do not move (parts
// of one mesh meet without cracks), and seams (a normal or texture coordinate split) do not open.
//
// The simplifier (meshoptimizer 0.18) weighs positions only, while normals are interpolated
// across each triangle: a coarse mesh with smooth normals (a 16-sided capsule) can keep its shape
// within a tenth of a pixel and still shade differently. So the cascade stops at the first level
// whose normals deviate more than kMaxLodNormalDeviation, as it does when a level would keep more
// than 85% of the triangles before it or go below kMinLodTriangles.
std::vector<LodLevel> buildLods(std::span<const Eigen::Vector3f> positions, std::span<const Eigen::Vector3f> normals,
                                std::uint32_t base, std::vector<std::uint32_t>& indices, std::uint32_t first,
                                std::uint32_t count);

// The coarsest level whose error times `unitsToPixels` (pixels per model unit where the part is
// nearest the camera) is at most `maxPixels`; level 0 if none is, or if unitsToPixels is not finite.
std::size_t chooseLod(std::span<const LodLevel> levels, double unitsToPixels, double maxPixels);

// Pixels per world unit at the point of a sphere (centre c, radius r, world frame) nearest the
// camera, for the projection `clipFromWorld` onto an image of width x height pixels: the larger of
// the two axes' scales divided by the sphere's nearest clip w. Infinity when the sphere reaches the
// camera's plane (w <= 0 somewhere on it). For perspective and orthographic projections alike (a
// shadow map is the light's orthographic image).
double pixelsPerUnit(const Eigen::Matrix4d& clipFromWorld, int width, int height, const Eigen::Vector3d& c,
                     double r);

}  // namespace articula::render
