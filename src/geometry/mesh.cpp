#include "geometry/mesh.hpp"

#include <Eigen/Geometry>
#include <cassert>
#include <cmath>
#include <numbers>

namespace articula::geometry {

std::size_t Mesh::triangleCount() const {
  std::size_t n = 0;
  for (const MeshPart& part : parts) n += part.indices.size() / 3;
  return n;
}

std::size_t Mesh::vertexCount() const {
  std::size_t n = 0;
  for (const MeshPart& part : parts) n += part.positions.size();
  return n;
}

Bounds bounds(const Mesh& mesh) {
  Bounds b;
  for (const MeshPart& part : mesh.parts)
    for (const Eigen::Vector3f& p : part.positions) b.extend(p.cast<double>());
  return b;
}

namespace {

// One ring of a surface of revolution about z: its radius, height and the (radial, axial)
// components of the normal shared by all its vertices.
struct Ring {
  double rho = 0;
  double z = 0;
  double normalRho = 0;
  double normalZ = 0;
};

// Every vertex on the ring at angle index i is computed by this one function, so rings that two
// sections share (a cylinder's rim, seen by its side and its cap) have bit-identical positions
// and the mesh is watertight.
Eigen::Vector3f ringPoint(const Ring& ring, int i, int segments) {
  const double theta = 2 * std::numbers::pi * (i % segments) / segments;
  return Eigen::Vector3d(ring.rho * std::cos(theta), ring.rho * std::sin(theta), ring.z)
      .cast<float>();
}

// Appends a surface of revolution through the rings, ordered from +z to -z. Each ring gets
// `segments` vertices (a pole too, so that a cone's apex keeps per-column normals); quads
// between consecutive rings become two triangles, counter-clockwise seen from outside, and
// the triangles that would collapse onto a pole are skipped.
void appendLathe(MeshPart& part, const std::vector<Ring>& rings, int segments) {
  assert(segments >= 3 && rings.size() >= 2);
  const auto base = static_cast<std::uint32_t>(part.positions.size());
  for (const Ring& ring : rings) {
    for (int i = 0; i < segments; ++i) {
      const double theta = 2 * std::numbers::pi * i / segments;
      part.positions.push_back(ringPoint(ring, i, segments));
      part.normals.push_back(Eigen::Vector3d(ring.normalRho * std::cos(theta),
                                             ring.normalRho * std::sin(theta), ring.normalZ)
                                 .normalized()
                                 .cast<float>());
    }
  }
  const auto n = static_cast<std::uint32_t>(segments);
  for (std::size_t r = 0; r + 1 < rings.size(); ++r) {
    const bool upperIsPole = rings[r].rho == 0;
    const bool lowerIsPole = rings[r + 1].rho == 0;
    const std::uint32_t upper = base + static_cast<std::uint32_t>(r) * n;
    const std::uint32_t lower = upper + n;
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t j = (i + 1) % n;
      const std::uint32_t ul = upper + i, ur = upper + j, ll = lower + i, lr = lower + j;
      if (!lowerIsPole) part.indices.insert(part.indices.end(), {ll, lr, ur});
      if (!upperIsPole) part.indices.insert(part.indices.end(), {ll, ur, ul});
    }
  }
}

Mesh single(MeshPart part) {
  Mesh mesh;
  mesh.parts.push_back(std::move(part));
  return mesh;
}

// Rings of a hemisphere cap of the given radius centred at height zCentre, from its pole to its
// equator (top) or from its equator to its pole (bottom).
void hemisphereRings(std::vector<Ring>& rings, double radius, double zCentre, int steps, bool top) {
  for (int k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(top ? k : steps - k) / steps;
    const double phi = 0.5 * std::numbers::pi * t;  // 0 at the pole, pi/2 at the equator
    const double s = top ? 1.0 : -1.0;
    // sin(0) is exactly 0, which marks the pole for appendLathe.
    rings.push_back({radius * std::sin(phi), zCentre + s * radius * std::cos(phi), std::sin(phi),
                     s * std::cos(phi)});
  }
}

}  // namespace

Mesh makeBox(const Eigen::Vector3d& size) {
  MeshPart part;
  const Eigen::Vector3d h = 0.5 * size;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {1.0, -1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[axis] = sign;
      // u x v = n, so (-u-v, +u-v, +u+v, -u+v) runs counter-clockwise seen from outside.
      Eigen::Vector3d u = Eigen::Vector3d::Zero();
      u[(axis + 1) % 3] = 1;
      const Eigen::Vector3d v = n.cross(u);
      const auto base = static_cast<std::uint32_t>(part.positions.size());
      for (const auto& [a, b] : {std::pair{-1.0, -1.0}, {1.0, -1.0}, {1.0, 1.0}, {-1.0, 1.0}}) {
        const Eigen::Vector3d p = n + a * u + b * v;
        part.positions.push_back(p.cwiseProduct(h).cast<float>());
        part.normals.push_back(n.cast<float>());
      }
      part.indices.insert(part.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    }
  }
  return single(std::move(part));
}

Mesh makeCylinder(double radius, double length, int segments) {
  MeshPart part;
  const double h = 0.5 * length;
  appendLathe(part, {{0, h, 0, 1}, {radius, h, 0, 1}}, segments);
  appendLathe(part, {{radius, h, 1, 0}, {radius, -h, 1, 0}}, segments);
  appendLathe(part, {{radius, -h, 0, -1}, {0, -h, 0, -1}}, segments);
  return single(std::move(part));
}

Mesh makeCone(double radius, double length, int segments) {
  MeshPart part;
  const double h = 0.5 * length;
  // The side's normal leans outwards by the half-angle: (length, radius) normalised.
  const double norm = std::hypot(length, radius);
  const double nRho = length / norm, nZ = radius / norm;
  appendLathe(part, {{0, h, nRho, nZ}, {radius, -h, nRho, nZ}}, segments);
  appendLathe(part, {{radius, -h, 0, -1}, {0, -h, 0, -1}}, segments);
  return single(std::move(part));
}

Mesh makeSphere(double radius, int segments, int rings) {
  assert(rings >= 2);
  MeshPart part;
  std::vector<Ring> lathe;
  for (int k = 0; k <= rings; ++k) {
    const double phi = std::numbers::pi * k / rings;
    const double s = (k == 0 || k == rings) ? 0.0 : std::sin(phi);
    const double c = k == 0 ? 1.0 : k == rings ? -1.0 : std::cos(phi);
    lathe.push_back({radius * s, radius * c, s, c});
  }
  appendLathe(part, lathe, segments);
  return single(std::move(part));
}

Mesh makeCapsule(double radius, double length, int segments, int rings) {
  assert(rings >= 1);
  MeshPart part;
  std::vector<Ring> lathe;
  hemisphereRings(lathe, radius, 0.5 * length, rings, true);
  hemisphereRings(lathe, radius, -0.5 * length, rings, false);
  if (length <= 0) lathe.erase(lathe.begin() + rings + 1);  // no straight band: a sphere
  // The two equators (end of the top cap, start of the bottom one) form the straight band.
  appendLathe(part, lathe, segments);
  return single(std::move(part));
}

}  // namespace articula::geometry
