#include "io/mesh_loader.hpp"

#include <assimp/commonMetaData.h>
#include <assimp/config.h>
#include <assimp/material.h>
#include <assimp/metadata.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/texture.h>
#include <assimp/Importer.hpp>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "image/color.hpp"
#include "io/assimp_guard.hpp"
#include "io/mesh_files.hpp"
#include "io/texture_image.hpp"

namespace articula::io {
namespace {

using geometry::Mesh;
using geometry::MeshPart;


std::string lowerExtension(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Which conventions apply: the importer's own name in the scene metadata, else the extension.
enum class Format { Gltf, Collada, Fbx, Stl, Other };

Format formatOf(const aiScene& scene, const std::filesystem::path& file) {
  aiString source;
  if (scene.mMetaData != nullptr && scene.mMetaData->Get(AI_METADATA_SOURCE_FORMAT, source)) {
    const std::string name = source.C_Str();
    if (name.find("glTF") != std::string::npos) return Format::Gltf;
    if (name.find("Collada") != std::string::npos) return Format::Collada;
    if (name.find("FBX") != std::string::npos) return Format::Fbx;
    if (name.find("STL") != std::string::npos) return Format::Stl;
    return Format::Other;
  }
  const std::string ext = lowerExtension(file);
  if (ext == ".gltf" || ext == ".glb") return Format::Gltf;
  if (ext == ".dae") return Format::Collada;
  if (ext == ".fbx") return Format::Fbx;
  if (ext == ".stl") return Format::Stl;
  return Format::Other;
}

// X_WF: articula's world (Z-up, metres) from the coordinates assimp hands over. For Y-up files,
// +90 deg about x, written out so that it is exact: (x, y, z) -> (x, -z, y).
Eigen::Matrix4d yUpToZUp() {
  Eigen::Matrix4d X;
  X << 1, 0, 0, 0,  //
      0, 0, -1, 0,  //
      0, 1, 0, 0,   //
      0, 0, 0, 1;
  return X;
}

template <typename T>
std::optional<T> metadata(const aiScene& scene, const char* key) {
  T value{};
  if (scene.mMetaData != nullptr && scene.mMetaData->Get(key, value)) return value;
  return std::nullopt;
}

Eigen::Matrix4d fbxWorldFromFile(const aiScene& scene, const std::filesystem::path& file) {
  // FBX writes UnitScaleFactor as a double, older exporters as a float.
  double cmPerUnit = 1.0;
  if (const auto d = metadata<double>(scene, "UnitScaleFactor")) {
    cmPerUnit = *d;
  } else if (const auto f = metadata<float>(scene, "UnitScaleFactor")) {
    cmPerUnit = static_cast<double>(*f);
  }
  if (!std::isfinite(cmPerUnit) || cmPerUnit <= 0.0)
    fileError(file, "FBX UnitScaleFactor must be a positive number, not " + std::to_string(cmPerUnit));

  const int up = metadata<int>(scene, "UpAxis").value_or(1);
  const int upSign = metadata<int>(scene, "UpAxisSign").value_or(1);
  const int front = metadata<int>(scene, "FrontAxis").value_or(2);
  const int frontSign = metadata<int>(scene, "FrontAxisSign").value_or(1);
  const int coord = metadata<int>(scene, "CoordAxis").value_or(0);
  const int coordSign = metadata<int>(scene, "CoordAxisSign").value_or(1);
  const auto axisOk = [](int a) { return a >= 0 && a <= 2; };
  const auto signOk = [](int s) { return s == 1 || s == -1; };
  if (!axisOk(up) || !axisOk(front) || !axisOk(coord) || up == front || up == coord ||
      front == coord || !signOk(upSign) || !signOk(frontSign) || !signOk(coordSign))
    fileError(file, "FBX axis system is inconsistent (UpAxis " + std::to_string(up) + ", FrontAxis " +
                   std::to_string(front) + ", CoordAxis " + std::to_string(coord) + ")");

  // Column a of R is where the file's axis a goes: coord -> +X, front -> -Y, up -> +Z.
  Eigen::Matrix3d R = Eigen::Matrix3d::Zero();
  R.col(coord) = coordSign * Eigen::Vector3d::UnitX();
  R.col(front) = -frontSign * Eigen::Vector3d::UnitY();
  R.col(up) = upSign * Eigen::Vector3d::UnitZ();
  Eigen::Matrix4d X = Eigen::Matrix4d::Identity();
  X.block<3, 3>(0, 0) = (cmPerUnit / 100.0) * R;
  return X;
}

Eigen::Matrix4d worldFromFile(const aiScene& scene, Format format,
                              const std::filesystem::path& file) {
  switch (format) {
    case Format::Gltf:
    case Format::Collada:
      return yUpToZUp();
    case Format::Fbx:
      return fbxWorldFromFile(scene, file);
    case Format::Stl:
    case Format::Other:
      break;
  }
  return Eigen::Matrix4d::Identity();
}

Eigen::Matrix4d toEigen(const aiMatrix4x4& m) {
  Eigen::Matrix4d X;
  for (unsigned r = 0; r < 4; ++r)
    for (unsigned c = 0; c < 4; ++c) X(r, c) = static_cast<double>(m[r][c]);
  return X;
}

// ---- Colour -------------------------------------------------------------------------------------

Eigen::Vector3f clamp01(const Eigen::Vector3f& c) {
  return c.cwiseMax(0.0f).cwiseMin(1.0f);
}

// A file's colour as linear RGB in [0, 1]; none if it is not finite.
std::optional<Eigen::Vector3f> decode(const Eigen::Vector3f& c, bool linear) {
  if (!c.allFinite()) return std::nullopt;
  if (linear) return clamp01(c);
  return Eigen::Vector3f(image::srgbToLinear(c.x()), image::srgbToLinear(c.y()), image::srgbToLinear(c.z()));
}

bool isPlaceholder(const aiMaterial& material) {
  aiString name;
  material.Get(AI_MATKEY_NAME, name);
  if (std::strcmp(name.C_Str(), AI_DEFAULT_MATERIAL_NAME) == 0) return true;
  if (name.length != 0) return false;
  aiColor4D diffuse(1, 1, 1, 1);
  material.Get(AI_MATKEY_COLOR_DIFFUSE, diffuse);
  return diffuse.r == 1.0f && diffuse.g == 1.0f && diffuse.b == 1.0f;
}

std::optional<Eigen::Vector3f> uniformVertexColor(const aiMesh& mesh) {
  if (mesh.mColors[0] == nullptr || mesh.mNumVertices == 0) return std::nullopt;
  const aiColor4D first = mesh.mColors[0][0];
  for (unsigned v = 1; v < mesh.mNumVertices; ++v) {
    const aiColor4D& c = mesh.mColors[0][v];
    if (c.r != first.r || c.g != first.g || c.b != first.b) return std::nullopt;
  }
  return Eigen::Vector3f(first.r, first.g, first.b);
}

std::optional<Eigen::Vector3f> colorOf(const aiScene& scene, const aiMesh& mesh, Format format) {
  const bool linear = format == Format::Gltf;
  if (mesh.mMaterialIndex < scene.mNumMaterials) {
    const aiMaterial& material = *scene.mMaterials[mesh.mMaterialIndex];
    if (!isPlaceholder(material)) {
      aiColor4D c;
      if (format == Format::Gltf && material.Get(AI_MATKEY_BASE_COLOR, c) == AI_SUCCESS)
        return decode({c.r, c.g, c.b}, true);
      if (material.Get(AI_MATKEY_COLOR_DIFFUSE, c) == AI_SUCCESS)
        return decode({c.r, c.g, c.b}, linear);
      return std::nullopt;
    }
  }
  if (const auto c = uniformVertexColor(mesh)) return decode(*c, linear);
  return std::nullopt;
}

// What the raw scene (before SortByPType drops lines and points) holds that is not drawn.
std::vector<std::string> ignoredFeatures(const aiScene& scene) {
  const auto count = [](unsigned n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
  };
  std::vector<std::string> ignored;
  // Base-colour textures are drawn (or reported one by one where they cannot be: loadTextures);
  // every other kind (normal, emissive, occlusion, metallic-roughness maps...) is not.
  unsigned otherTextured = 0;
  std::vector<std::string> otherKinds;
  for (unsigned m = 0; m < scene.mNumMaterials; ++m) {
    const aiMaterial& material = *scene.mMaterials[m];
    bool other = false;
    for (int type = aiTextureType_NONE + 1; type <= AI_TEXTURE_TYPE_MAX; ++type) {
      if (type == aiTextureType_DIFFUSE || type == aiTextureType_BASE_COLOR) continue;
      if (material.GetTextureCount(static_cast<aiTextureType>(type)) == 0) continue;
      other = true;
      std::string kind = aiTextureTypeToString(static_cast<aiTextureType>(type));
      std::transform(kind.begin(), kind.end(), kind.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (std::find(otherKinds.begin(), otherKinds.end(), kind) == otherKinds.end()) otherKinds.push_back(kind);
    }
    if (other) ++otherTextured;
  }
  if (otherTextured > 0) {
    std::string kinds;
    for (const std::string& kind : otherKinds) kinds += (kinds.empty() ? "" : ", ") + kind;
    ignored.push_back("textures other than base colour (" + kinds + "; " +
                      count(otherTextured, "material", "materials") + ")");
  }
  unsigned secondUvSet = 0, linesOrPoints = 0, skinned = 0, morphed = 0;
  for (unsigned i = 0; i < scene.mNumMeshes; ++i) {
    const aiMesh& mesh = *scene.mMeshes[i];
    if (mesh.HasTextureCoords(1)) ++secondUvSet;
    if ((mesh.mPrimitiveTypes & (aiPrimitiveType_LINE | aiPrimitiveType_POINT)) != 0) ++linesOrPoints;
    if (mesh.mNumBones > 0) ++skinned;
    if (mesh.mNumAnimMeshes > 0) ++morphed;
  }
  if (secondUvSet > 0) ignored.push_back("texture coordinates past the first set (" + count(secondUvSet, "mesh", "meshes") + ")");
  if (linesOrPoints > 0) ignored.push_back("lines and points (" + count(linesOrPoints, "mesh", "meshes") + ")");
  if (skinned > 0) ignored.push_back("skinning (" + count(skinned, "mesh", "meshes") + "; drawn in the bind pose)");
  if (morphed > 0) ignored.push_back("morph targets (" + count(morphed, "mesh", "meshes") + "; the base shape is drawn)");
  if (scene.mNumCameras > 0) ignored.push_back(count(scene.mNumCameras, "camera", "cameras"));
  if (scene.mNumLights > 0) ignored.push_back(count(scene.mNumLights, "light", "lights"));
  if (scene.mNumAnimations > 0) ignored.push_back(count(scene.mNumAnimations, "animation", "animations"));
  return ignored;
}

// ---- Textures ----------------------------------------------------------------------------------

// The base-colour texture of each material: an index into Mesh::textures, or -1 (none, or it
// could not be loaded: then one phrase in `ignored` says why).
struct MaterialTextures {
  std::vector<int> ofMaterial;
  std::vector<std::string> names;  // by material, for the message when its meshes have no UVs
};

class TextureLoader {
 public:
  TextureLoader(const aiScene& scene, const std::filesystem::path& file, MeshFiles& files,
                std::vector<image::Image>& textures, std::vector<std::string>& ignored)
      : scene_(scene), file_(file), files_(files), textures_(textures), ignored_(ignored) {}

  MaterialTextures load(Format format) {
    MaterialTextures result;
    for (unsigned m = 0; m < scene_.mNumMaterials; ++m) {
      const aiMaterial& material = *scene_.mMaterials[m];
      // glTF's importer lists baseColorTexture as both kinds; the other formats as diffuse.
      const aiTextureType type = format == Format::Gltf && material.GetTextureCount(aiTextureType_BASE_COLOR) > 0
                                     ? aiTextureType_BASE_COLOR
                                     : aiTextureType_DIFFUSE;
      aiString path;
      unsigned uvIndex = 0;
      if (material.GetTextureCount(type) == 0 ||
          material.GetTexture(type, 0, &path, nullptr, &uvIndex) != AI_SUCCESS) {
        result.ofMaterial.push_back(-1);
        result.names.emplace_back();
        continue;
      }
      const std::string reference = path.C_Str();
      result.names.push_back(reference);
      if (uvIndex != 0) {
        notDrawn(reference, "on texture-coordinate set " + std::to_string(uvIndex) + "; only the first is drawn");
        result.ofMaterial.push_back(-1);
        continue;
      }
      result.ofMaterial.push_back(textureFor(reference));
    }
    return result;
  }

  void notDrawn(const std::string& reference, const std::string& reason) {
    const std::string phrase = "texture '" + reference + "' (" + reason + ")";
    if (std::find(ignored_.begin(), ignored_.end(), phrase) == ignored_.end()) ignored_.push_back(phrase);
  }

 private:
  // The texture's index, loaded on first use; -1 after reporting why it cannot be.
  int textureFor(const std::string& reference) {
    const auto known = byReference_.find(reference);
    if (known != byReference_.end()) return known->second;
    int index = -1;
    try {
      textures_.push_back(read(reference));
      index = static_cast<int>(textures_.size()) - 1;
    } catch (const FileError& e) {
      notDrawn(reference, e.reason());
    }
    byReference_.emplace(reference, index);
    return index;
  }

  image::Image read(const std::string& reference) {
    if (const aiTexture* embedded = scene_.GetEmbeddedTexture(reference.c_str())) {
      if (embedded->mHeight == 0) {  // compressed: mWidth bytes of a PNG, JPEG, ... file
        const auto* bytes = reinterpret_cast<const std::uint8_t*>(embedded->pcData);
        return decodeTextureImage({bytes, embedded->mWidth}, reference);
      }
      image::Image texels(static_cast<int>(embedded->mWidth), static_cast<int>(embedded->mHeight));
      for (std::size_t i = 0; i < std::size_t{embedded->mWidth} * embedded->mHeight; ++i) {
        const aiTexel& t = embedded->pcData[i];
        std::uint8_t* out = texels.rgba.data() + 4 * i;
        out[0] = t.r, out[1] = t.g, out[2] = t.b, out[3] = t.a;
      }
      return texels;
    }
    if (reference.starts_with('*')) fileError(reference, "the embedded texture is missing");
    // Paths written on Windows; a file:// URI; otherwise relative to the mesh file's folder.
    std::string given = reference;
    std::replace(given.begin(), given.end(), '\\', '/');
    if (given.starts_with("file://")) given = given.substr(7);
    const std::filesystem::path path =
        std::filesystem::path(given).is_absolute() ? std::filesystem::path(given) : file_.parent_path() / given;
    // Through the same door as the mesh file: confined, a regular file, at most kMaxMeshFileBytes.
    const MeshFileRead r = files_.read(path.string());
    if (r.refused) fileError(reference, *r.refused);
    if (r.bytes == nullptr)
      fileError(reference, "cannot read " + std::filesystem::absolute(path).lexically_normal().string() + ": " + r.error);
    return decodeTextureImage({reinterpret_cast<const std::uint8_t*>(r.bytes->data()), r.bytes->size()}, reference);
  }

  const aiScene& scene_;
  const std::filesystem::path& file_;
  MeshFiles& files_;
  std::vector<image::Image>& textures_;
  std::vector<std::string>& ignored_;
  std::map<std::string, int> byReference_;
};

// ---- Normals ------------------------------------------------------------------------------------

struct PositionKey {
  std::array<float, 3> p;
  bool operator==(const PositionKey&) const = default;
};

struct VertexKey {
  std::array<float, 11> v;  // position, normal, uv, colour
  bool operator==(const VertexKey&) const = default;
};

template <std::size_t N>
std::size_t hashFloats(const std::array<float, N>& values) {
  std::size_t h = 1469598103934665603ULL;
  for (float f : values) {
    std::uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    h = (h ^ bits) * 1099511628211ULL;
  }
  return h;
}

struct PositionHash {
  std::size_t operator()(const PositionKey& k) const { return hashFloats(k.p); }
};
struct VertexHash {
  std::size_t operator()(const VertexKey& k) const { return hashFloats(k.v); }
};

// + 0.0f turns -0 into +0, so that equal positions have equal bits.
PositionKey keyOf(const Eigen::Vector3f& p) {
  return {{p.x() + 0.0f, p.y() + 0.0f, p.z() + 0.0f}};
}

// Triangles of one mesh instance, already in the world frame.
struct Triangles {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // empty, or one per position
  std::vector<Eigen::Vector2f> uvs;      // empty, or one per position
  std::vector<Eigen::Vector3f> colors;   // empty, or one per position
  std::vector<std::array<std::uint32_t, 3>> faces;
};

// Keeps a part's uvs and colours parallel to its positions once either is in use: the vertices of
// instances without them get (0, 0) and white.
void matchAttributes(Triangles& t, MeshPart& part) {
  const bool uvs = !t.uvs.empty() || !part.uvs.empty(), colors = !t.colors.empty() || !part.colors.empty();
  if (uvs) {
    part.uvs.resize(part.positions.size(), Eigen::Vector2f::Zero());
    t.uvs.resize(t.positions.size(), Eigen::Vector2f::Zero());
  }
  if (colors) {
    part.colors.resize(part.positions.size(), Eigen::Vector3f::Ones());
    t.colors.resize(t.positions.size(), Eigen::Vector3f::Ones());
  }
}

double angleBetween(const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
  return std::atan2(u.cross(v).norm(), u.dot(v));
}

// Appends t to part with normals generated as described in the header. Each face counts with its
// angle at the corner (not its area), so a quad split into two triangles weighs as one face and a
// cylinder's side normals come out exactly radial.
void appendWithGeneratedNormals(const Triangles& t, MeshPart& part) {
  const std::size_t faceCount = t.faces.size();
  std::vector<Eigen::Vector3d> unit(faceCount);
  std::vector<std::array<double, 3>> cornerAngle(faceCount);
  std::vector<bool> degenerate(faceCount, false);
  for (std::size_t f = 0; f < faceCount; ++f) {
    const Eigen::Vector3d a = t.positions[t.faces[f][0]].cast<double>();
    const Eigen::Vector3d b = t.positions[t.faces[f][1]].cast<double>();
    const Eigen::Vector3d c = t.positions[t.faces[f][2]].cast<double>();
    const Eigen::Vector3d n = (b - a).cross(c - a);
    const double length = n.norm();
    degenerate[f] = !(length > 0.0) || !std::isfinite(length);
    unit[f] = degenerate[f] ? Eigen::Vector3d::Zero() : Eigen::Vector3d(n / length);
    cornerAngle[f] = {angleBetween(b - a, c - a), angleBetween(c - b, a - b),
                      angleBetween(a - c, b - c)};
  }

  // Weld corners by position, then list the faces around each welded position (CSR layout).
  std::unordered_map<PositionKey, std::uint32_t, PositionHash> weldOf;
  std::vector<std::uint32_t> weld(t.positions.size());
  for (std::size_t v = 0; v < t.positions.size(); ++v) {
    const auto [it, inserted] =
        weldOf.try_emplace(keyOf(t.positions[v]), static_cast<std::uint32_t>(weldOf.size()));
    weld[v] = it->second;
  }
  std::vector<std::uint32_t> start(weldOf.size() + 1, 0);
  for (std::size_t f = 0; f < faceCount; ++f)
    if (!degenerate[f])
      for (std::uint32_t v : t.faces[f]) ++start[weld[v] + 1];
  for (std::size_t w = 0; w < weldOf.size(); ++w) start[w + 1] += start[w];
  std::vector<std::uint32_t> faceAt(start.back());
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t f = 0; f < faceCount; ++f)
    if (!degenerate[f])
      for (std::uint32_t v : t.faces[f]) faceAt[fill[weld[v]]++] = static_cast<std::uint32_t>(f);

  const double cosCrease = std::cos(kCreaseAngleDegrees * std::numbers::pi / 180.0);
  std::unordered_map<VertexKey, std::uint32_t, VertexHash> vertexOf;
  for (std::size_t f = 0; f < faceCount; ++f) {
    if (degenerate[f]) continue;
    for (std::uint32_t v : t.faces[f]) {
      Eigen::Vector3d sum = Eigen::Vector3d::Zero();
      std::uint32_t previous = std::numeric_limits<std::uint32_t>::max();
      for (std::uint32_t i = start[weld[v]]; i < start[weld[v] + 1]; ++i) {
        const std::uint32_t g = faceAt[i];
        if (g == previous) continue;  // a face touching one position twice counts once
        previous = g;
        if (g != f && unit[g].dot(unit[f]) < cosCrease) continue;
        for (std::size_t k = 0; k < 3; ++k)
          if (weld[t.faces[g][k]] == weld[v]) sum += cornerAngle[g][k] * unit[g];
      }
      const double length = sum.norm();
      const Eigen::Vector3f n =
          (length > 0.0 ? Eigen::Vector3d(sum / length) : unit[f]).cast<float>();
      const PositionKey p = keyOf(t.positions[v]);
      const Eigen::Vector2f uv = t.uvs.empty() ? Eigen::Vector2f::Zero() : t.uvs[v];
      const Eigen::Vector3f c = t.colors.empty() ? Eigen::Vector3f::Ones() : t.colors[v];
      const VertexKey key{{p.p[0], p.p[1], p.p[2], n.x() + 0.0f, n.y() + 0.0f, n.z() + 0.0f, uv.x(), uv.y(), c.x(),
                           c.y(), c.z()}};
      const auto [it, inserted] =
          vertexOf.try_emplace(key, static_cast<std::uint32_t>(part.positions.size()));
      if (inserted) {
        part.positions.push_back(t.positions[v]);
        part.normals.push_back(n);
        if (!t.uvs.empty()) part.uvs.push_back(uv);
        if (!t.colors.empty()) part.colors.push_back(c);
      }
      part.indices.push_back(it->second);
    }
  }
}

void appendWithFileNormals(const Triangles& t, MeshPart& part) {
  const auto base = static_cast<std::uint32_t>(part.positions.size());
  part.positions.insert(part.positions.end(), t.positions.begin(), t.positions.end());
  part.normals.insert(part.normals.end(), t.normals.begin(), t.normals.end());
  part.uvs.insert(part.uvs.end(), t.uvs.begin(), t.uvs.end());
  part.colors.insert(part.colors.end(), t.colors.begin(), t.colors.end());
  for (const auto& face : t.faces)
    for (std::uint32_t v : face) part.indices.push_back(base + v);
}

// ---- The scene walk -----------------------------------------------------------------------------

struct Converter {
  const aiScene& scene;
  Format format;
  const std::filesystem::path& file;
  Mesh mesh;
  MaterialTextures textures;
  TextureLoader& loader;
  std::vector<std::size_t> partOfMaterial;  // index into mesh.parts, or npos

  static constexpr std::size_t npos = std::numeric_limits<std::size_t>::max();

  void addInstance(const aiMesh& source, const Eigen::Matrix4d& X_WM) {
    if (source.mNumVertices == 0 || source.mVertices == nullptr) return;
    const Eigen::Matrix3d linear = X_WM.block<3, 3>(0, 0);
    const double det = linear.determinant();
    if (!(std::abs(det) > 1e-300)) return;  // a zero-scale instance shows nothing
    const Eigen::Matrix3d normalMatrix = linear.inverse().transpose();
    const bool mirrored = det < 0.0;

    Triangles t;
    t.positions.resize(source.mNumVertices);
    for (unsigned v = 0; v < source.mNumVertices; ++v) {
      const aiVector3D& p = source.mVertices[v];
      const Eigen::Vector4d p_W =
          X_WM * Eigen::Vector4d(static_cast<double>(p.x), static_cast<double>(p.y),
                                 static_cast<double>(p.z), 1.0);
      t.positions[v] = p_W.head<3>().cast<float>();
      if (!t.positions[v].allFinite())
        fileError(file, "vertex coordinate overflows after the node transforms in mesh '" +
                       std::string(source.mName.C_Str()) + "'");
    }
    bool fileNormals = source.mNormals != nullptr && format != Format::Stl;
    if (fileNormals) {
      t.normals.resize(source.mNumVertices);
      for (unsigned v = 0; v < source.mNumVertices && fileNormals; ++v) {
        const aiVector3D& n = source.mNormals[v];
        const Eigen::Vector3d n_W =
            normalMatrix * Eigen::Vector3d(static_cast<double>(n.x), static_cast<double>(n.y),
                                           static_cast<double>(n.z));
        const double length = n_W.norm();
        if (!std::isfinite(length) || length < 1e-12)
          fileNormals = false;
        else
          t.normals[v] = (n_W / length).cast<float>();
      }
      if (!fileNormals) t.normals.clear();
    }
    const unsigned material = std::min(source.mMaterialIndex, scene.mNumMaterials);
    const int texture = material < textures.ofMaterial.size() ? textures.ofMaterial[material] : -1;
    if (texture >= 0 && source.HasTextureCoords(0)) {
      t.uvs.resize(source.mNumVertices);
      for (unsigned v = 0; v < source.mNumVertices; ++v) {
        const aiVector3D& uv = source.mTextureCoords[0][v];
        t.uvs[v] = Eigen::Vector2f(uv.x, uv.y);
        if (!t.uvs[v].allFinite()) t.uvs[v].setZero();
      }
    } else if (texture >= 0) {
      loader.notDrawn(textures.names[material], "its meshes have no texture coordinates");
    }
    const bool placeholder = material < scene.mNumMaterials && isPlaceholder(*scene.mMaterials[material]);
    // A placeholder material's uniform vertex colour is the part's colour (colorOf).
    if (source.mColors[0] != nullptr && !(placeholder && uniformVertexColor(source))) {
      t.colors.resize(source.mNumVertices);
      for (unsigned v = 0; v < source.mNumVertices; ++v) {
        const aiColor4D& c = source.mColors[0][v];
        t.colors[v] = decode({c.r, c.g, c.b}, format == Format::Gltf).value_or(Eigen::Vector3f::Ones());
      }
    }
    t.faces.reserve(source.mNumFaces);
    for (unsigned f = 0; f < source.mNumFaces; ++f) {
      const aiFace& face = source.mFaces[f];
      if (face.mNumIndices != 3) continue;  // SortByPType removed points and lines; be safe anyway
      std::array<std::uint32_t, 3> tri{face.mIndices[0], face.mIndices[1], face.mIndices[2]};
      if (mirrored) std::swap(tri[1], tri[2]);
      // FindDegenerates only catches repeated vertices; a zero-area triangle shows nothing either.
      const Eigen::Vector3f& a = t.positions[tri[0]];
      if ((t.positions[tri[1]] - a).cross(t.positions[tri[2]] - a).squaredNorm() == 0.0f) continue;
      t.faces.push_back(tri);
    }
    if (t.faces.empty()) return;

    std::size_t& slot =
        partOfMaterial[std::min<std::size_t>(source.mMaterialIndex, partOfMaterial.size() - 1)];
    if (slot == npos) {
      slot = mesh.parts.size();
      MeshPart& created = mesh.parts.emplace_back();
      created.color = colorOf(scene, source, format);
      // Vertex colours on a placeholder material are the whole colour, not tinted by the palette.
      if (!created.color && !t.colors.empty()) created.color = Eigen::Vector3f::Ones();
      if (!t.uvs.empty()) created.texture = texture;
      if (format == Format::Gltf && material < scene.mNumMaterials && !placeholder) {
        const aiMaterial& m = *scene.mMaterials[material];
        float metallic = geometry::kDefaultMetallic, roughness = geometry::kDefaultRoughness;
        if (m.Get(AI_MATKEY_METALLIC_FACTOR, metallic) == AI_SUCCESS && std::isfinite(metallic))
          created.metallic = std::clamp(metallic, 0.0f, 1.0f);
        if (m.Get(AI_MATKEY_ROUGHNESS_FACTOR, roughness) == AI_SUCCESS && std::isfinite(roughness))
          created.roughness = std::clamp(roughness, 0.0f, 1.0f);
      }
    }
    MeshPart& part = mesh.parts[slot];
    if (part.texture < 0) t.uvs.clear();  // another instance of the material had none
    matchAttributes(t, part);
    if (part.positions.size() + t.positions.size() > std::numeric_limits<std::uint32_t>::max())
      fileError(file, "too many vertices for 32-bit indices");
    if (fileNormals)
      appendWithFileNormals(t, part);
    else
      appendWithGeneratedNormals(t, part);
  }

  void walk(const Eigen::Matrix4d& X_WF) {
    // Materials index parts; one extra slot catches an out-of-range index (validation forbids it).
    partOfMaterial.assign(scene.mNumMaterials + 1, npos);
    std::vector<std::pair<const aiNode*, Eigen::Matrix4d>> stack{{scene.mRootNode, X_WF}};
    // Depth-first, children in file order, so parts come out in a stable order.
    while (!stack.empty()) {
      auto [node, X_WP] = stack.back();
      stack.pop_back();
      const Eigen::Matrix4d X_PN = toEigen(node->mTransformation);
      if (!X_PN.allFinite())
        fileError(file, "node '" + std::string(node->mName.C_Str()) + "' has a non-finite transform");
      const Eigen::Matrix4d X_WN = X_WP * X_PN;
      for (unsigned i = 0; i < node->mNumMeshes; ++i) {
        if (node->mMeshes[i] < scene.mNumMeshes)
          addInstance(*scene.mMeshes[node->mMeshes[i]], X_WN);
      }
      for (unsigned c = node->mNumChildren; c-- > 0;) stack.emplace_back(node->mChildren[c], X_WN);
    }
  }
};

void checkFinite(const aiScene& scene, const std::filesystem::path& file) {
  for (unsigned m = 0; m < scene.mNumMeshes; ++m) {
    const aiMesh& mesh = *scene.mMeshes[m];
    for (unsigned v = 0; v < mesh.mNumVertices; ++v) {
      const aiVector3D& p = mesh.mVertices[v];
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        fileError(file, "vertex " + std::to_string(v) + " of mesh '" + mesh.mName.C_Str() +
                       "' has a non-finite coordinate (NaN or infinity)");
    }
  }
}

// The node tree as imported, within the guard's limits (assimp_guard.hpp) whatever the format, with
// room for the two levels an importer may add above the file's own nodes (Collada's scene root):
// the post-processing steps walk it recursively. Iterative.
void checkNodeTree(const aiScene& scene, const std::filesystem::path& file) {
  std::vector<std::pair<const aiNode*, std::uint64_t>> stack{{scene.mRootNode, 1}};
  std::uint64_t count = 0;
  while (!stack.empty()) {
    const auto [node, depth] = stack.back();
    stack.pop_back();
    if (node == nullptr) continue;
    if (depth > kMaxMeshNodeDepth + 2)
      fileError(file, "its node tree is deeper than " + std::to_string(kMaxMeshNodeDepth + 2) + " levels");
    if (++count > kMaxMeshNodes)
      fileError(file, "its node tree has more than " + std::to_string(kMaxMeshNodes) + " nodes");
    for (unsigned c = 0; c < node->mNumChildren; ++c) stack.emplace_back(node->mChildren[c], depth + 1);
  }
}

// What the size of a binary STL says about the file: its header's triangle count against the
// file's size. Empty if the file is too short to have a header (84 bytes).
struct StlSize {
  bool solid = false;  // the header starts with "solid"
  std::uint32_t triangles = 0;
  std::uint64_t expected = 0, actual = 0;
};
std::optional<StlSize> stlSize(std::string_view bytes) {
  if (bytes.size() < 84) return std::nullopt;
  const auto head = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i])); };
  StlSize s;
  s.solid = bytes.substr(0, 5) == "solid";
  s.triangles = head(80) | head(81) << 8 | head(82) << 16 | head(83) << 24;
  s.expected = 84 + 50 * std::uint64_t{s.triangles};
  s.actual = bytes.size();
  return s;
}

std::string binaryStlSays(const StlSize& s) {
  return "its header announces " + std::to_string(s.triangles) + " triangles, which take " +
         std::to_string(s.expected) + " bytes, but the file has " + std::to_string(s.actual) +
         (s.actual < s.expected ? " (truncated?)" : "");
}

// Why the import failed, for the message. Some of assimp's reasons say little about the file;
// for those, what is wrong with it.
std::string importFailure(const std::filesystem::path& file, std::string_view bytes, const std::string& reason) {
  // assimp reads an .stl file as binary STL when its size is 84 + 50 * (the header's triangle
  // count), else as ASCII STL when it starts with "solid" (binary headers often do too).
  const bool stl = lowerExtension(file) == ".stl";
  if (reason.rfind("Failed to determine STL storage representation", 0) == 0) {
    const std::optional<StlSize> s = stlSize(bytes);
    if (!s)
      return "not an STL file: " + std::to_string(bytes.size()) +
             " bytes are too few for a binary STL (84 at least), and an ASCII STL starts with "
             "'solid'";
    return "not an STL file: as binary STL " + binaryStlSays(*s) +
           "; an ASCII STL starts with 'solid'";
  }
  if (stl && reason.find("contains no vertices") != std::string::npos) {
    const std::optional<StlSize> s = stlSize(bytes);
    if (s && s->solid)
      return "not a readable STL file: it starts with 'solid', so it was read as ASCII STL, and no "
             "facet was found; if it is a binary STL, " +
             binaryStlSays(*s);
  }
  if (reason == "No meshes remaining")  // SortByPType removed every point and line
    return "no triangles (empty mesh): the file holds only points or lines";
  return "assimp cannot import it: " + reason;
}

// The mesh file it refers to as `asked` (assimp's path: the mesh file's folder, then the reference),
// as the file writes it: relative to that folder where it is.
std::string asReferenced(const std::string& asked, const std::filesystem::path& file) {
  const std::string folder = file.parent_path().string();
  if (!folder.empty() && asked.size() > folder.size() + 1 && asked.starts_with(folder) && asked[folder.size()] == '/')
    return asked.substr(folder.size() + 1);
  return asked;
}

// A file the mesh refers to was refused: the load fails, whatever assimp made of its absence.
void refuseRefusedReferences(const MeshFiles& files, const std::filesystem::path& file) {
  if (const auto& refused = files.firstRefusal())
    fileError(file, "cannot read '" + asReferenced(refused->first, file) + "', which it refers to: " + refused->second);
}

}  // namespace

const MeshFormat* meshFormatOf(const std::filesystem::path& file) {
  const std::string ext = lowerExtension(file);
  for (const MeshFormat& format : kMeshFormats)
    if (format.extension == ext) return &format;
  return nullptr;
}

std::string meshFormatList(std::string_view separator) {
  std::string list;
  for (const MeshFormat& format : kMeshFormats) {
    if (!list.empty()) list += separator;
    list += format.extension;
  }
  return list;
}

Mesh loadMesh(const std::filesystem::path& file, const MeshOptions& options) {
  // Every file read for this mesh, this one first, goes through `files` (mesh_files.hpp); it
  // outlives the importer, whose IOSystem reads from it.
  MeshFiles files(options.folders);
  files.afterOpenForTesting = options.afterOpenForTesting;
  const MeshFileRead main = files.read(file.string());
  if (main.refused && !main.notRegular.empty()) fileError(file, "cannot read mesh: is " + main.notRegular + ", not a regular file");
  if (main.refused) fileError(file, "cannot read mesh: " + *main.refused);
  if (main.bytes == nullptr) fileError(file, "cannot read mesh: " + main.error);
  const std::string_view bytes = *main.bytes;
  // The formats whose conventions io knows and tests; assimp's other readers (about forty, some
  // barely maintained) stay out of reach of scene files.
  if (meshFormatOf(file) == nullptr)
    fileError(file, "unsupported mesh format '" + file.extension().string() +
                   "' (supported: " + meshFormatList(", ") + ")");
  // The very bytes assimp parses: it opens the mesh file through `files`, which hands them over.
  refuseInputsThatBreakAssimp(file, bytes);

  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyBool(AI_CONFIG_PP_FD_REMOVE, true);
  // FindDegenerates' area check removes every triangle under 1e-6 square units (assimp's
  // ai_epsilon), which in a file in metres is every triangle under about 1.4 mm on a side: CAD
  // meshes lost their fine detail and showed holes (the UR5 wrist lost 7,700 of its 10,700).
  // Triangles of zero area are dropped in addInstance instead.
  importer.SetPropertyBool(AI_CONFIG_PP_FD_CHECKAREA, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_NO_SKELETON_MESHES, true);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_CAMERAS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_LIGHTS, false);

  // Two stages: the raw (validated) scene is checked for NaN/Inf first, because FindInvalidData
  // would otherwise drop such a mesh silently, then the post-processing runs.
  importer.SetIOHandler(files.newIoSystem());
  const aiScene* scene = importer.ReadFile(file.string(), aiProcess_ValidateDataStructure);
  refuseRefusedReferences(files, file);
  if (scene == nullptr) fileError(file, importFailure(file, bytes, importer.GetErrorString()));
  checkNodeTree(*scene, file);
  checkFinite(*scene, file);
  std::vector<std::string> features = ignoredFeatures(*scene);
  // No aiProcess_GenSmoothNormals: assimp computes it per vertex index, which is wrong for indexed
  // files (glTF, PLY: a shared box corner gets one face's normal); normals are generated below.
  scene = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_SortByPType |
                                       aiProcess_FindDegenerates | aiProcess_FindInvalidData |
                                       aiProcess_JoinIdenticalVertices |
                                       aiProcess_ValidateDataStructure);
  if (scene == nullptr) fileError(file, importFailure(file, bytes, importer.GetErrorString()));
  if (scene->mRootNode == nullptr) fileError(file, "no triangles (empty mesh)");

  const Format format = formatOf(*scene, file);
  std::vector<image::Image> images;
  std::vector<std::string> ignored;  // the textures that are not drawn first, then the features
  TextureLoader loader(*scene, file, files, images, ignored);
  Converter converter{*scene, format, file, {}, loader.load(format), loader, {}};
  converter.walk(worldFromFile(*scene, format, file));
  converter.mesh.textures = std::move(images);
  ignored.insert(ignored.end(), features.begin(), features.end());
  std::vector<MeshPart>& parts = converter.mesh.parts;
  parts.erase(std::remove_if(parts.begin(), parts.end(),
                             [](const MeshPart& p) { return p.indices.empty(); }),
              parts.end());
  if (parts.empty()) fileError(file, "no triangles (empty mesh)");
  converter.mesh.ignored = std::move(ignored);
  return std::move(converter.mesh);
}

const Mesh& MeshCache::load(const std::filesystem::path& file) {
  std::error_code ec;
  const std::filesystem::path key = std::filesystem::canonical(file, ec);
  if (ec) {
    loadMesh(file);  // throws the usual message for a missing or unreadable file
    fileError(file, "cannot resolve the path: " + ec.message());
  }
  const auto it = meshes_.find(key);
  if (it != meshes_.end()) return it->second;
  return meshes_.emplace(key, loadMesh(file, options_)).first->second;
}

}  // namespace articula::io
