#pragma once
// Mesh upload: a CPU mesh becomes one vertex array over one interleaved vertex buffer and one
// index buffer, with a range of indices per part.
#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "geometry/mesh.hpp"
#include "render/gl.hpp"
#include "render/gl_objects.hpp"

namespace articula::render {

struct GpuMesh {
  // One part's triangles: `count` indices from byte `offsetBytes` of the index buffer.
  struct Part {
    GLsizei count = 0;
    std::size_t offsetBytes = 0;
    std::optional<Eigen::Vector3f> color;  // the part's own colour (linear RGB), if it has one
  };
  VertexArray vao;  // attribute 0: position, 1: normal (vec3 each, model frame)
  Buffer vertices;
  Buffer indices;
  std::vector<Part> parts;
  geometry::Bounds bounds;  // of the CPU mesh, model frame
};

// Uploads the mesh into the current context (a part without normals gets +z). Triangles only: a
// part's trailing indices that make no whole triangle are dropped. Throws std::invalid_argument
// ("render: mesh index ... out of range ...") for an index past its part's vertices.
GpuMesh uploadMesh(const geometry::Mesh& mesh);

}  // namespace articula::render
