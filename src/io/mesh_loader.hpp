#pragma once
// Mesh files into plain CPU meshes, with assimp (5.2.5 on Debian 12). assimp stays inside
// mesh_loader.cpp: no aiScene leaves it.
//
// Formats: those of kMeshFormats below (OBJ with its .mtl, binary or ascii STL and FBX), chosen
// by extension (case-insensitive). Only these: their units, axes and colours are known and
// tested, and assimp's forty other readers stay out of reach of scene files.
//
// What loadMesh returns, whatever the format:
//
// * Geometry: every node's transform is baked into the vertices (positions by the accumulated node
//   transform, normals by its inverse transpose, triangle order reversed under a mirroring
//   transform, so triangles stay counter-clockwise seen from outside). Polygons are triangulated;
//   points, lines and degenerate triangles are dropped. Vertices with equal position and normal are
//   shared.
//
// * Frame and units: articula's world is Z-up, in metres. Per format:
//   - glTF 2.0 (.gltf, .glb): metres and Y-up by specification; rotated +90 deg about x, so the
//     file's +Y becomes +Z (and its +Z becomes -Y).
//   - Collada (.dae): assimp 5.2.5 itself applies <unit meter="..."> and converts <up_axis> to Y-up
//     in the root node's transform; the result is then rotated +90 deg about x like glTF. So a
//     Z_UP file comes out as written and a Y_UP one with its +Y along +Z, both in metres.
//   - FBX: assimp 5.2.5 applies neither the unit nor the axes (AI_CONFIG_FBX_CONVERT_TO_M has no
//     effect there), so loadMesh reads them from the file's GlobalSettings: coordinates are scaled
//     by UnitScaleFactor / 100 (the factor is centimetres per file unit), and the axis system
//     (UpAxis, FrontAxis, CoordAxis and their signs; default Y-up) is mapped so that the up axis
//     becomes +Z, the coord axis +X and the front axis -Y (for a Y-up file, +90 deg about x).
//   - Everything else (STL, OBJ, PLY, ...): taken as it is, no scale, no rotation. Robot meshes are
//     modelled in their link frame, often in millimetres; the scene scales them.
//
// * Normals: taken from the file where it has valid ones. Where it has none (or zero/non-finite
//   ones), and always for STL (whose facet normals only repeat the winding), they are generated
//   after the transform: at each position, a corner's normal is the mean of the normals of the
//   faces meeting there that lie within kCreaseAngleDegrees of its own face, each weighted by its
//   angle at that corner, so a cylinder's side is smooth while a box, a chamfer or a cap keeps
//   sharp edges. Normals are always unit length.
//
// * Parts and colour: one MeshPart per material used, holding every triangle of every mesh instance
//   with that material, in the order the node tree first reaches them. MeshPart::color is the
//   material's colour as linear RGB clamped to [0, 1]:
//   - glTF: baseColorFactor (AI_MATKEY_BASE_COLOR), linear by specification, taken as is.
//   - other formats: the diffuse colour (AI_MATKEY_COLOR_DIFFUSE: OBJ/MTL Kd, Collada <diffuse>,
//     FBX DiffuseColor) is taken to be authored as a display (sRGB-encoded) value, as colours
//     picked on screen are, and is linearised with the sRGB transfer function (Kd 0.5 -> 0.214).
//   - a mesh whose material is one of assimp's placeholders (named "DefaultMaterial", or unnamed
//     and white, as for STL, OBJ without MTL, PLY, glTF primitives without material) gets the
//     per-vertex colour if every vertex has the same one (sRGB-decoded as above, except glTF), and
//     otherwise no colour (std::nullopt: the scene or renderer chooses), or white if its vertex
//     colours vary (they are then its whole colour).
//
// * Vertex colours (glTF COLOR_0, assimp's colour set 0, any format) are MeshPart::colors, linear
//   (glTF) or sRGB-decoded (the others), multiplying the part's colour, as glTF specifies.
//
// * Textures: a material's base-colour texture (glTF baseColorTexture, else the diffuse texture:
//   OBJ map_Kd, Collada <diffuse><texture>, FBX DiffuseColor) becomes one of Mesh::textures, and
//   the part gets MeshPart::uvs (texture-coordinate set 0) and MeshPart::texture. The image is
//   embedded (assimp's aiTexture: a glTF data URI or GLB buffer, compressed or raw texels) or a
//   file, relative to the mesh file's folder (backslashes read as slashes, file:// stripped), read
//   like every file of the mesh (below); PNG or JPEG by content. Each texture file
//   is read once per mesh file. glTF's metallicFactor and roughnessFactor become
//   MeshPart::metallic and roughness (other formats and glTF placeholders keep the defaults).
//
// * Not drawn, and listed in Mesh::ignored (one phrase each): a base-colour texture that cannot be
//   drawn, one phrase per texture, "texture 'REFERENCE' (REASON)", REASON being that it is refused
//   (MeshFileRead::refused in mesh_files.hpp: "/abs/path is outside the folders the scene may read;
//   --allow-path /abs would allow it", "/abs/path is a FIFO, not a regular file", ...), cannot be
//   read ("cannot read /abs/path: No such file or directory"), is corrupt
//   ("not a valid PNG: ...", "not a valid JPEG: ...") or neither PNG nor JPEG ("not a PNG or JPEG
//   image"), is on a texture-coordinate set other than the first, or that its meshes have no
//   texture coordinates (the material's colour factor is drawn instead); then textures of other
//   kinds (normal, emissive, occlusion, metallic-roughness maps...), texture coordinates past the
//   first set, lines and points, skinning (drawn in the bind pose), morph targets (the base shape
//   is drawn), embedded cameras, lights and animations.
//
// * Files: every file read for the mesh, the mesh file and each file it refers to (glTF buffers,
//   an OBJ's material library, textures), goes through io::MeshFiles (mesh_files.hpp): a regular
//   file, opened once without blocking, under one of MeshOptions::folders where it really is, at
//   most kMaxMeshFileBytes, read from the descriptor checked. assimp parses those very bytes.
//
// Errors: loadMesh throws articula::InputError, whose message is "<path>: <reason>", when the file
// is missing or unreadable ("cannot read mesh: No such file or directory"), refused ("cannot read
// mesh: is a FIFO, not a regular file", "cannot read mesh: /abs/real is outside the folders ..."),
// refers to a file that is refused ("cannot read '../outside/x.bin', which it refers to:
// /abs/outside/x.bin is outside the folders the scene may read; --allow-path /abs/outside would
// allow it"; one that is missing is assimp's to report), has an unsupported
// extension, is one of the damaged inputs on which assimp 5.2.5 hangs or crashes, or nests or
// chains nodes past the limits (refused before assimp sees it: see assimp_guard.hpp), has an
// imported node tree past those limits, cannot be imported ("assimp cannot import it: " followed
// by assimp's own Importer::GetErrorString()), has a NaN or infinite vertex coordinate or node
// transform, or holds no triangle ("no triangles (empty mesh)").
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "geometry/mesh.hpp"

namespace articula::io {

// A mesh file format loadMesh reads.
struct MeshFormat {
  std::string_view extension;  // lower case, with the dot
  bool metres;                 // converted to metres on load (see above); else sizes are as written
};

// Every format loadMesh reads, in the order messages, help and docs list them.
inline constexpr MeshFormat kMeshFormats[] = {{".obj", false}, {".stl", false}, {".ply", false}, {".gltf", true},
                                              {".glb", true},  {".dae", true},  {".fbx", true}};

// The format of file by its extension (case-insensitive), or nullptr if loadMesh does not read it.
const MeshFormat* meshFormatOf(const std::filesystem::path& file);

// The extensions of kMeshFormats joined by separator, e.g. ".obj, .stl, ..." for ", ".
std::string meshFormatList(std::string_view separator);

// Faces meeting at an angle larger than this keep separate normals where io generates them:
// larger than a 12-sided cylinder's 30 deg between sides, smaller than a 45 deg chamfer.
inline constexpr double kCreaseAngleDegrees = 40.0;

// Where a mesh file and the files it refers to may come from.
struct MeshOptions {
  // Folders under which the mesh file and every file it refers to (buffers, material libraries,
  // textures) must lie, where they really are: those from which the scene may read mesh files (its
  // folder, --allow-path, the packages, the asset library). Empty: the mesh file's own folder.
  std::vector<std::filesystem::path> folders;
  // Called with the path each time a file has been opened, before it is checked (mesh_files.hpp).
  std::function<void(const std::string&)> afterOpenForTesting = {};
};

// Loads every triangle of the mesh file as described above, in metres, Z-up.
// Throws InputError (see above); a texture that cannot be drawn is listed in Mesh::ignored.
geometry::Mesh loadMesh(const std::filesystem::path& file, const MeshOptions& options = {});

// Loads each distinct file once, however many links use it. Files are keyed by their canonical
// path, so "a/../b.stl" and "b.stl" are the same file. A failed load is not remembered: the next
// load of that file tries again and throws again. Not thread-safe.
class MeshCache {
 public:
  explicit MeshCache(MeshOptions options = {}) : options_(std::move(options)) {}

  // The mesh in file, loaded on first use; the reference stays valid as long as the cache.
  // Throws InputError as loadMesh.
  const geometry::Mesh& load(const std::filesystem::path& file);

  // How many distinct files have been loaded.
  std::size_t size() const { return meshes_.size(); }

 private:
  MeshOptions options_;
  std::map<std::filesystem::path, geometry::Mesh> meshes_;
};

}  // namespace articula::io
