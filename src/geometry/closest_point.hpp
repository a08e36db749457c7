#pragma once
// The point of a triangle nearest a given point, for measuring how far apart two surfaces are
// (render/lod.cpp measures its levels of detail with it).
#include <Eigen/Core>

namespace articula::geometry {

// The point of triangle abc closest to p, found by the triangle's Voronoi regions (Ericson,
// Real-Time Collision Detection, 5.1.5): a corner, a point on an edge, or the foot of p on the face.
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  const Eigen::Vector3d& c);

}  // namespace articula::geometry
