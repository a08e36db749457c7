#include "render/gpu_mesh.hpp"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace articula::render {
namespace {

// GL_EXT_texture_filter_anisotropic (core in 4.6), which the 3.3 loader does not define.
constexpr GLenum kTextureMaxAnisotropy = 0x84FE;
constexpr GLenum kMaxTextureMaxAnisotropy = 0x84FF;
constexpr GLenum kUploadUnit = 7;  // no program samples it (GL 3.3 guarantees 16 units)

float maxAnisotropy() {
  if (!hasGlExtension("GL_EXT_texture_filter_anisotropic") &&
      !hasGlExtension("GL_ARB_texture_filter_anisotropic"))
    return 1.0f;
  GLfloat largest = 1.0f;
  glGetFloatv(kMaxTextureMaxAnisotropy, &largest);
  return std::min(largest, 16.0f);
}

}  // namespace

Texture uploadTexture(const image::Image& image) {
  // On a unit of its own, so that the units the programs sample keep their textures.
  GLint activeUnit = GL_TEXTURE0;
  glGetIntegerv(GL_ACTIVE_TEXTURE, &activeUnit);
  glActiveTexture(GL_TEXTURE0 + kUploadUnit);
  Texture texture = Texture::create();
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, image.width, image.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
               image.rgba.data());
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glGenerateMipmap(GL_TEXTURE_2D);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_REPEAT);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_REPEAT);
  const float anisotropy = maxAnisotropy();
  if (anisotropy > 1.0f) glTexParameterf(GL_TEXTURE_2D, kTextureMaxAnisotropy, anisotropy);
  glBindTexture(GL_TEXTURE_2D, 0);
  glActiveTexture(static_cast<GLenum>(activeUnit));
  return texture;
}

GpuMesh uploadMesh(const geometry::Mesh& mesh, bool levelsOfDetail) {
  GpuMesh gpu;
  gpu.bounds = geometry::bounds(mesh);
  const bool material = std::any_of(mesh.parts.begin(), mesh.parts.end(),
                                    [](const geometry::MeshPart& p) { return !p.plain(); });
  const std::size_t floats = material ? 11 : 6;  // position, normal[, uv, colour]
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  vertices.reserve(mesh.vertexCount() * floats);
  indices.reserve(mesh.triangleCount() * 3);
  for (const geometry::MeshPart& part : mesh.parts) {
    const auto base = static_cast<std::uint32_t>(vertices.size() / floats);
    for (std::size_t i = 0; i < part.positions.size(); ++i) {
      const Eigen::Vector3f& p = part.positions[i];
      const Eigen::Vector3f n =
          i < part.normals.size() ? part.normals[i] : Eigen::Vector3f::UnitZ();
      vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
      if (!material) continue;
      const Eigen::Vector2f uv = i < part.uvs.size() ? part.uvs[i] : Eigen::Vector2f::Zero();
      const Eigen::Vector3f c = i < part.colors.size() ? part.colors[i] : Eigen::Vector3f::Ones();
      // Images are uploaded top row first (t = 0); assimp's v is 0 at the bottom row.
      vertices.insert(vertices.end(), {uv.x(), 1.0f - uv.y(), c.x(), c.y(), c.z()});
    }
    GpuMesh::Part range;
    range.offsetBytes = indices.size() * sizeof(std::uint32_t);
    range.count = static_cast<GLsizei>(part.indices.size() / 3 * 3);
    range.color = part.color;
    range.material = !part.plain();
    range.texture = part.texture;
    range.metallic = part.metallic;
    range.roughness = part.roughness;
    if (part.texture >= static_cast<int>(mesh.textures.size()))
      throw std::invalid_argument("render: texture " + std::to_string(part.texture) + " out of range for a mesh of " +
                                  std::to_string(mesh.textures.size()) + " textures");
    for (std::size_t i = 0; i < static_cast<std::size_t>(range.count); ++i) {
      if (part.indices[i] >= part.positions.size())  // GL would read outside the buffer
        throw std::invalid_argument("render: mesh index " + std::to_string(part.indices[i]) +
                                    " out of range for a part of " +
                                    std::to_string(part.positions.size()) + " vertices");
      indices.push_back(base + part.indices[i]);
    }
    const auto first = static_cast<std::uint32_t>(range.offsetBytes / sizeof(std::uint32_t));
    const auto count = static_cast<std::uint32_t>(range.count);
    const bool smearable = part.texture >= 0 || !part.colors.empty();  // by the simplifier
    range.lods = !levelsOfDetail || smearable ? std::vector<LodLevel>{{first, count, 0.0f, 0.0f}}
                           : buildLods(part.positions, part.normals, base, indices, first, count);
    if (range.lods.size() > 1) {  // the sphere a level is chosen by
      Eigen::Vector3f lo = part.positions.front(), hi = lo;
      for (const Eigen::Vector3f& p : part.positions) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      range.center = 0.5f * (lo + hi);
      for (const Eigen::Vector3f& p : part.positions) range.radius = std::max(range.radius, (p - range.center).norm());
    }
    gpu.parts.push_back(range);
  }
  for (const image::Image& image : mesh.textures) gpu.textures.push_back(uploadTexture(image));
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
  const auto stride = static_cast<GLsizei>(floats * sizeof(float));
  const auto attribute = [&](GLuint index, GLint size, std::size_t offsetFloats) {
    glEnableVertexAttribArray(index);
    glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(offsetFloats * sizeof(float)));
  };
  attribute(0, 3, 0);
  attribute(1, 3, 3);
  if (material) {
    attribute(2, 2, 6);
    attribute(3, 3, 8);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  return gpu;
}

}  // namespace articula::render
