#include "render/gpu_mesh.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

namespace articula::render {

GpuMesh uploadMesh(const geometry::Mesh& mesh) {
  GpuMesh gpu;
  gpu.bounds = geometry::bounds(mesh);
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  vertices.reserve(mesh.vertexCount() * 6);
  indices.reserve(mesh.triangleCount() * 3);
  for (const geometry::MeshPart& part : mesh.parts) {
    const auto base = static_cast<std::uint32_t>(vertices.size() / 6);
    for (std::size_t i = 0; i < part.positions.size(); ++i) {
      const Eigen::Vector3f& p = part.positions[i];
      const Eigen::Vector3f n =
          i < part.normals.size() ? part.normals[i] : Eigen::Vector3f::UnitZ();
      vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
    }
    GpuMesh::Part range;
    range.offsetBytes = indices.size() * sizeof(std::uint32_t);
    range.count = static_cast<GLsizei>(part.indices.size() / 3 * 3);
    range.color = part.color;
    for (std::size_t i = 0; i < static_cast<std::size_t>(range.count); ++i) {
      if (part.indices[i] >= part.positions.size())  // GL would read outside the buffer
        throw std::invalid_argument("render: mesh index " + std::to_string(part.indices[i]) +
                                    " out of range for a part of " +
                                    std::to_string(part.positions.size()) + " vertices");
      indices.push_back(base + part.indices[i]);
    }
    gpu.parts.push_back(range);
  }
  gpu.vao = VertexArray::create();
  gpu.vertices = Buffer::create();
  gpu.indices = Buffer::create();
  glBindVertexArray(gpu.vao.id());
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
               vertices.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices.id());
  glBufferData(GL_ELEMENT_ARRAY_BUFFER,
               static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
               GL_STATIC_DRAW);
  constexpr GLsizei stride = 6 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return gpu;
}

}  // namespace articula::render
