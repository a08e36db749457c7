#pragma once
// Plain CPU triangle meshes, shared by the mesh loader (io) and the renderer (render).
#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace articula::geometry {

// One material's worth of triangles. positions and normals are parallel arrays; indices are
// triangles (three per face, counter-clockwise seen from outside).
struct MeshPart {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  std::vector<std::uint32_t> indices;
  std::optional<Eigen::Vector3f> color;  // linear RGB in [0, 1], from the file's material
};

struct Mesh {
  std::vector<MeshPart> parts;

  std::size_t triangleCount() const;
  std::size_t vertexCount() const;
};

struct Bounds {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-std::numeric_limits<double>::infinity());

  bool empty() const { return (min.array() > max.array()).any(); }
  void extend(const Eigen::Vector3d& p) { min = min.cwiseMin(p); max = max.cwiseMax(p); }
  void extend(const Bounds& b) { if (!b.empty()) { extend(b.min); extend(b.max); } }
  Eigen::Vector3d center() const { return 0.5 * (min + max); }
  Eigen::Vector3d size() const { return max - min; }
};

Bounds bounds(const Mesh& mesh);

// Built-in shapes, centred on the origin; cylinder and capsule along +z. Smooth normals on curved
// surfaces, flat normals on the box's faces.
Mesh makeBox(const Eigen::Vector3d& size);
Mesh makeCylinder(double radius, double length, int segments = 32);
Mesh makeSphere(double radius, int segments = 32, int rings = 16);
Mesh makeCapsule(double radius, double length, int segments = 32, int rings = 8);  // length of the straight part
Mesh makeCone(double radius, double length, int segments = 32);  // base at -length/2, apex at +length/2

}  // namespace articula::geometry
