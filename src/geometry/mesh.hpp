#pragma once
// Plain CPU triangle meshes, shared by the mesh loader (io) and the renderer (render), and where
// one sits on a figure (the scene gives it, the renderer draws it).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "image/image.hpp"

namespace articula::geometry {

// glTF's metallic-roughness factors; other formats' materials get these defaults, which the
// renderer draws exactly as it draws every part without them (docs/scene-format.md, Meshes).
inline constexpr float kDefaultMetallic = 0.0f;
inline constexpr float kDefaultRoughness = 0.5f;

// One material's worth of triangles. positions, normals, and uvs and colors when not empty, are
// parallel arrays; indices are triangles (three per face, counter-clockwise seen from outside).
struct MeshPart {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;
  // The first texture-coordinate set, (u, v) with v = 0 at the image's bottom row (OpenGL's and
  // assimp's convention); empty when the part has no texture.
  std::vector<Eigen::Vector2f> uvs;
  // Per-vertex colours, linear RGB in [0, 1], multiplying `color` and the texture; empty: none.
  std::vector<Eigen::Vector3f> colors;
  std::vector<std::uint32_t> indices;
  std::optional<Eigen::Vector3f> color;  // linear RGB in [0, 1], from the file's material
  // The base-colour (diffuse) texture, an index into Mesh::textures (needs uvs), or -1.
  int texture = -1;
  float metallic = kDefaultMetallic;    // [0, 1]
  float roughness = kDefaultRoughness;  // [0, 1]

  // Drawn as every part was before textures: no texture, no vertex colours, default factors.
  bool plain() const {
    return texture < 0 && colors.empty() && metallic == kDefaultMetallic && roughness == kDefaultRoughness;
  }
};

struct Mesh {
  std::vector<MeshPart> parts;
  // Base-colour textures: RGBA8, sRGB-encoded colour, rows top-down (image::Image).
  std::vector<image::Image> textures;
  // What the file holds that is not drawn, one phrase each ("textures (2 materials)"), for the
  // warning its users print once per file.
  std::vector<std::string> ignored;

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

// A mesh attached to a link of a figure: the one type that the scene's mesh entries, the stage
// and the renderer's instances share, so that what the scene says reaches the renderer unchanged.
struct MeshAttachment {
  int link = 0;  // the link's index in the figure, and into the link poses X_WL that are drawn
  // The mesh's placement in the link's body frame L, with scale (may mirror): X_LM * p_M, for a
  // point p_M in the mesh's own coordinates, is in L, in metres.
  Eigen::Affine3d X_LM = Eigen::Affine3d::Identity();
  // Linear RGB in [0, 1] (scene files give sRGB; the scene converts). If empty, each mesh part's
  // own colour, else defaultColor, else the link's palette colour (image::paletteColor).
  std::optional<Eigen::Vector3f> color;
  // The colour of the parts that have none of their own. A URDF visual's material is one: as in
  // RViz, a Collada or glTF file's own materials take precedence over it.
  std::optional<Eigen::Vector3f> defaultColor;
};

// Built-in shapes, centred on the origin; cylinder and capsule along +z. Smooth normals on curved
// surfaces, flat normals on the box's faces.
Mesh makeBox(const Eigen::Vector3d& size);
Mesh makeCylinder(double radius, double length, int segments = 32);
Mesh makeSphere(double radius, int segments = 32, int rings = 16);
Mesh makeCapsule(double radius, double length, int segments = 32, int rings = 8);  // length of the straight part
Mesh makeCone(double radius, double length, int segments = 32);  // base at -length/2, apex at +length/2

}  // namespace articula::geometry
