#pragma once
// The automatic camera's framing: a few points that stand for a mesh's shape, and the camera
// that fits a set of such points into the image with a margin. World is Z-up, metres.
#include <Eigen/Core>
#include <span>
#include <vector>

#include "geometry/camera.hpp"
#include "geometry/mesh.hpp"

namespace articula::geometry {

// The margin the automatic camera leaves on each side of the image, as a fraction of the image's
// width or height: the framed points fill 1 - 2 kFramingMargin of the tighter dimension.
inline constexpr double kFramingMargin = 0.08;

// The three-quarter view of the automatic camera: from +x, -y, a little above (degrees).
inline constexpr double kAutomaticAzimuthDegrees = -50, kAutomaticElevationDegrees = 25;

// The vertices of the mesh (its own coordinates M) that are farthest along each of 64 fixed,
// evenly spread directions (a Fibonacci sphere), each vertex once: a cheap stand-in for the
// mesh's convex hull, so that framing sees the shape and not its box. In the direction least well
// covered the hull of these points falls short of the mesh's by at most 6% of its radius (the
// directions are at most 20 degrees from one another). Empty for a mesh without vertices.
std::vector<Eigen::Vector3d> supportPoints(const Mesh& mesh);

// The camera that looks at `points` (world) from azimuth degrees about z (from +x towards +y)
// and elevation degrees above the horizon, z up, with `lens`'s projection and field of view.
// Perspective: the nearest position at which every point projects inside the image with a margin
// of kFramingMargin of the image on each side in the tighter dimension, the points centred in the
// other dimension (their leftmost and rightmost, or top and bottom, projections equally far from
// the image's edges); the nearest point stays at least max(1 mm, a tenth of the points' extent) in
// front of the camera. Orthographic: orthoHeight fits the points' projected extents with the same
// margin, centred in both dimensions, the position in front of every point. The target is on the
// view axis at the points' middle depth. aspect = width / height. Empty points give the default
// Camera with the lens's projection and field of view.
Camera frameView(std::span<const Eigen::Vector3d> points, const Camera& lens, double azimuthDegrees,
                 double elevationDegrees, double aspect);

// The least distance from `target` back along the unit `viewDirection` (from the camera towards
// the target) at which a camera with lens.up, looking at target, sees every point inside the image
// with the margin kFramingMargin (for an orbit, whose target stays put). The target is where it
// is: the points are not centred. The nearest point stays at least max(1 mm, a tenth of the
// points' extent) in front of the camera. Orthographic: the view's size is lens.orthoHeight
// whatever the distance, so this is the least distance that keeps that clearance. Empty points:
// the default Camera's distance. aspect = width / height.
double distanceToFit(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& target,
                     const Eigen::Vector3d& viewDirection, const Camera& lens, double aspect);

}  // namespace articula::geometry
