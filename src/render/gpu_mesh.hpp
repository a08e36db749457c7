#pragma once
// Mesh upload: a CPU mesh becomes one vertex array over one interleaved vertex buffer and one
// index buffer, with a range of indices per part, and its textures.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "geometry/mesh.hpp"
#include "render/gl.hpp"
#include "render/gl_objects.hpp"
#include "render/lod.hpp"

namespace articula::render {

struct GpuMesh {
  // One part's triangles: `count` indices from byte `offsetBytes` of the index buffer.
  struct Part {
    GLsizei count = 0;
    std::size_t offsetBytes = 0;
    std::optional<Eigen::Vector3f> color;  // the part's own colour (linear RGB), if it has one
    // Drawn with the material program (a texture, vertex colours or glTF factors other than the
    // defaults: geometry::MeshPart::plain() is false), else as every part was before textures.
    bool material = false;
    int texture = -1;  // index into GpuMesh::textures, or -1 (the renderer's white texel)
    float metallic = geometry::kDefaultMetallic, roughness = geometry::kDefaultRoughness;
    // Levels of detail (render/lod.hpp), lods[0] being count and offsetBytes above; one level only
    // for a part with a texture or vertex colours, whose simplification would smear them.
    std::vector<LodLevel> lods;
    // With levels: a sphere around the part's vertices, model frame, where the renderer measures
    // how large a level's error is on the image.
    Eigen::Vector3f center = Eigen::Vector3f::Zero();
    float radius = 0;
  };
  // Attribute 0: position, 1: normal (vec3 each, model frame); with a material part also
  // 2: texture coordinates (vec2, t = 0 at the image's top row, as uploaded) and 3: vertex colour
  // (vec3, linear RGB; white where the file has none).
  VertexArray vao;
  Buffer vertices;
  Buffer indices;
  std::vector<Part> parts;
  std::vector<Texture> textures;  // sRGB8_ALPHA8, mipmapped, trilinear (anisotropic where offered)
  geometry::Bounds bounds;        // of the CPU mesh, model frame
};

// Uploads the mesh into the current context (a part without normals gets +z), with each part's
// levels of detail if `levelsOfDetail` (else lods holds level 0 alone). Triangles only: a
// part's trailing indices that make no whole triangle are dropped. A mesh whose parts are all
// plain keeps the position-and-normal layout, so drawing it costs what it did before textures.
// Throws std::invalid_argument ("render: mesh index ... out of range ...") for an index past its
// part's vertices, or a texture index past the mesh's textures.
GpuMesh uploadMesh(const geometry::Mesh& mesh, bool levelsOfDetail = false);

// An sRGB texture of the RGBA8 image (rows top-down: row 0 at t = 0), with mipmaps, trilinear
// filtering, repeat wrapping and the largest anisotropy up to 16 where
// GL_EXT/ARB_texture_filter_anisotropic is offered.
Texture uploadTexture(const image::Image& image);

}  // namespace articula::render
