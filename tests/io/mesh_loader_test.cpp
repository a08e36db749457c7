#include "io/mesh_loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "image/color.hpp"
#include "support/paths.hpp"

namespace articula::io {
namespace {

using geometry::Mesh;
using geometry::MeshPart;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::filesystem::path kMeshes = test::sourcePath("tests/data/meshes");
const std::filesystem::path kAssets = test::sourcePath("assets");

// ---- Helpers that need no geometry .cpp (io tests link articula::io only)
// ----------------------------

std::size_t triangles(const Mesh& mesh) {
  std::size_t n = 0;
  for (const MeshPart& part : mesh.parts) n += part.indices.size() / 3;
  return n;
}

std::size_t vertices(const Mesh& mesh) {
  std::size_t n = 0;
  for (const MeshPart& part : mesh.parts) n += part.positions.size();
  return n;
}

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Constant(INFINITY);
  Eigen::Vector3d max = Eigen::Vector3d::Constant(-INFINITY);
};

Box boundsOf(const Mesh& mesh) {
  Box b;
  for (const MeshPart& part : mesh.parts)
    for (const Eigen::Vector3f& p : part.positions) {
      b.min = b.min.cwiseMin(p.cast<double>());
      b.max = b.max.cwiseMax(p.cast<double>());
    }
  return b;
}

std::string str(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s << "(" << v.x() << ", " << v.y() << ", " << v.z() << ")";
  return s.str();
}

::testing::AssertionResult boundsAre(const Mesh& mesh, const Eigen::Vector3d& min,
                                     const Eigen::Vector3d& max, double tolerance) {
  const Box b = boundsOf(mesh);
  const double error =
      std::max((b.min - min).cwiseAbs().maxCoeff(), (b.max - max).cwiseAbs().maxCoeff());
  if (error <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "bounds are " << str(b.min) << " - " << str(b.max) << ", expected " << str(min) << " - "
         << str(max) << " (worst error " << error << ", tolerance " << tolerance << ")";
}

::testing::AssertionResult normalsAreUnit(const Mesh& mesh) {
  for (const MeshPart& part : mesh.parts) {
    if (part.normals.size() != part.positions.size())
      return ::testing::AssertionFailure()
             << part.normals.size() << " normals for " << part.positions.size() << " positions";
    for (std::size_t v = 0; v < part.normals.size(); ++v) {
      const float length = part.normals[v].norm();
      if (!(std::abs(length - 1.0f) < 1e-5f))
        return ::testing::AssertionFailure() << "normal " << v << " has length " << length;
    }
  }
  return ::testing::AssertionSuccess();
}

Eigen::Vector3d faceNormal(const MeshPart& part, std::size_t t) {
  const Eigen::Vector3d a = part.positions[part.indices[3 * t]].cast<double>();
  const Eigen::Vector3d b = part.positions[part.indices[3 * t + 1]].cast<double>();
  const Eigen::Vector3d c = part.positions[part.indices[3 * t + 2]].cast<double>();
  return (b - a).cross(c - a).normalized();
}

// Every corner's normal equals its triangle's normal from the winding: flat shading, and the
// normals agree with the counter-clockwise order.
::testing::AssertionResult flatShaded(const Mesh& mesh) {
  for (const MeshPart& part : mesh.parts)
    for (std::size_t t = 0; t < part.indices.size() / 3; ++t) {
      const Eigen::Vector3d n = faceNormal(part, t);
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector3d vn =
            part.normals[part.indices[3 * t + static_cast<std::size_t>(k)]].cast<double>();
        if (!(n.dot(vn) > 0.9999))
          return ::testing::AssertionFailure() << "triangle " << t << ": corner normal " << str(vn)
                                               << " differs from the face normal " << str(n);
      }
    }
  return ::testing::AssertionSuccess();
}

// Every edge (by position) is used once in each direction, and the enclosed volume is positive:
// closed shells, counter-clockwise seen from outside.
::testing::AssertionResult closedAndOutward(const Mesh& mesh) {
  for (std::size_t p = 0; p < mesh.parts.size(); ++p) {
    const MeshPart& part = mesh.parts[p];
    using Key = std::array<float, 3>;
    const auto key = [&](std::uint32_t i) {
      return Key{part.positions[i].x(), part.positions[i].y(), part.positions[i].z()};
    };
    std::map<std::pair<Key, Key>, int> edges;
    double volume = 0.0;
    for (std::size_t t = 0; t < part.indices.size() / 3; ++t) {
      for (std::size_t k = 0; k < 3; ++k)
        ++edges[{key(part.indices[3 * t + k]), key(part.indices[3 * t + (k + 1) % 3])}];
      const Eigen::Vector3d a = part.positions[part.indices[3 * t]].cast<double>();
      const Eigen::Vector3d b = part.positions[part.indices[3 * t + 1]].cast<double>();
      const Eigen::Vector3d c = part.positions[part.indices[3 * t + 2]].cast<double>();
      volume += a.dot(b.cross(c)) / 6.0;
    }
    for (const auto& [edge, count] : edges) {
      const auto reverse = edges.find({edge.second, edge.first});
      if (count != 1 || reverse == edges.end() || reverse->second != 1)
        return ::testing::AssertionFailure()
               << "part " << p << " is not closed: an edge is used " << count
               << " times one way and " << (reverse == edges.end() ? 0 : reverse->second)
               << " the other";
    }
    if (!(volume > 0.0))
      return ::testing::AssertionFailure()
             << "part " << p << " has volume " << volume << " (inside out)";
  }
  return ::testing::AssertionSuccess();
}

using image::srgbToLinear;

void expectColor(const MeshPart& part, const Eigen::Vector3f& expected) {
  ASSERT_TRUE(part.color.has_value());
  EXPECT_NEAR(part.color->x(), expected.x(), 1e-5f);
  EXPECT_NEAR(part.color->y(), expected.y(), 1e-5f);
  EXPECT_NEAR(part.color->z(), expected.z(), 1e-5f);
}

// The file +Y -> world +Z rotation of a box [0,1] x [0,2] x [0,3] given in a Y-up file.
const Eigen::Vector3d kYUpBoxMin(0, -3, 0);
const Eigen::Vector3d kYUpBoxMax(1, 0, 2);

// A file name as a test name: "arm_base.stl" -> "arm_base_stl".
std::string testName(std::string file) {
  for (char& c : file)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return file;
}

// ---- Formats, units, axes
// -------------------------------------------------------------------------

TEST(LoadMesh, GltfIsYUpAndTurnedZUpWithLinearBaseColor) {
  const Mesh mesh = loadMesh(kMeshes / "box_y_up.gltf");
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_TRUE(boundsAre(mesh, kYUpBoxMin, kYUpBoxMax, 1e-6));
  expectColor(mesh.parts[0], {0.25f, 0.5f, 0.75f});  // baseColorFactor is linear: taken as is
  EXPECT_TRUE(normalsAreUnit(mesh));
  EXPECT_TRUE(flatShaded(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, GlbLoadsLikeGltf) {
  const Mesh mesh = loadMesh(kMeshes / "box_y_up.glb");
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_TRUE(boundsAre(mesh, kYUpBoxMin, kYUpBoxMax, 1e-6));
  expectColor(mesh.parts[0], {0.25f, 0.5f, 0.75f});
  EXPECT_TRUE(flatShaded(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, ColladaUnitAndYUpGiveMetresZUp) {
  // 100 x 200 x 300 mm, Y_UP: assimp scales to metres, io turns +Y into +Z.
  const Mesh mesh = loadMesh(kMeshes / "box_mm_y_up.dae");
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_TRUE(boundsAre(mesh, {0, -0.3, 0}, {0.1, 0, 0.2}, 1e-7));
  ASSERT_EQ(mesh.parts.size(), 1u);
  expectColor(mesh.parts[0],
              {srgbToLinear(0.5f), srgbToLinear(0.25f), 1.0f});  // <diffuse> is display-referred
  EXPECT_TRUE(flatShaded(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, ColladaZUpComesOutAsWritten) {
  const Mesh mesh = loadMesh(kMeshes / "box_z_up.dae");
  EXPECT_TRUE(boundsAre(mesh, {0, 0, 0}, {1, 2, 3}, 1e-6));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, ColladaInterleavedSourcesLoadAsTheSameBox) {
  // Positions and normals in one array, two accessors at offsets 0 and 3 with stride 6: valid
  // Collada that the guard against assimp's overruns must let through.
  const Mesh interleaved = loadMesh(kMeshes / "collada_interleaved_sources.dae");
  const Mesh separate = loadMesh(kMeshes / "box_z_up.dae");
  ASSERT_EQ(interleaved.parts.size(), separate.parts.size());
  EXPECT_EQ(interleaved.parts[0].positions, separate.parts[0].positions);
  EXPECT_EQ(interleaved.parts[0].normals, separate.parts[0].normals);
  EXPECT_EQ(interleaved.parts[0].indices, separate.parts[0].indices);
}

TEST(LoadMesh, FbxCentimetresYUpGiveMetresZUp) {
  // 10 x 20 x 30 cm (UnitScaleFactor 1), Y-up; the file has no normals.
  const Mesh mesh = loadMesh(kMeshes / "box_cm_y_up.fbx");
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_TRUE(boundsAre(mesh, {0, -0.3, 0}, {0.1, 0, 0.2}, 1e-7));
  ASSERT_EQ(mesh.parts.size(), 1u);
  expectColor(mesh.parts[0], {srgbToLinear(0.5f), srgbToLinear(0.25f), 1.0f});
  EXPECT_TRUE(normalsAreUnit(mesh));
  EXPECT_TRUE(flatShaded(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, BinaryFbxLoadsLikeAscii) {
  const Mesh mesh = loadMesh(kMeshes / "box_cm_y_up_binary.fbx");
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_TRUE(boundsAre(mesh, {0, -0.3, 0}, {0.1, 0, 0.2}, 1e-7));
  ASSERT_EQ(mesh.parts.size(), 1u);
  expectColor(mesh.parts[0], {srgbToLinear(0.5f), srgbToLinear(0.25f), 1.0f});
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, FbxInchesZUpFrontMinusY) {
  // 3ds Max style axes (up Z, front -Y) need no rotation; UnitScaleFactor 2.54 cm per unit.
  const Mesh mesh = loadMesh(kMeshes / "box_inch_z_up.fbx");
  EXPECT_TRUE(boundsAre(mesh, {0, 0, 0}, {0.0254, 0.0508, 0.0762}, 1e-7));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, BinaryStlAsWrittenWithGeneratedFlatNormals) {
  // Facet normals all zero, as many exporters write them: io generates normals.
  const Mesh mesh = loadMesh(kMeshes / "box_no_normals.stl");
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_EQ(vertices(mesh), 24u);  // 4 per face: the box keeps flat faces
  EXPECT_TRUE(boundsAre(mesh, {0, 0, 0}, {1, 2, 3}, 0.0));
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_FALSE(mesh.parts[0].color.has_value());  // assimp's DefaultMaterial is no colour
  EXPECT_TRUE(normalsAreUnit(mesh));
  EXPECT_TRUE(flatShaded(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, AsciiStl) {
  const Mesh mesh = loadMesh(kMeshes / "box_ascii.stl");
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_TRUE(boundsAre(mesh, {0, 0, 0}, {1, 2, 3}, 0.0));
  EXPECT_TRUE(flatShaded(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
}

// What a file holds that is not drawn is listed, one phrase per feature, for the warning.
struct IgnoredCase {
  const char* file;
  std::vector<std::string> ignored;
};
void PrintTo(const IgnoredCase& c, std::ostream* out) { *out << c.file; }

class LoadMeshIgnored : public testing::TestWithParam<IgnoredCase> {};

TEST_P(LoadMeshIgnored, ListsEachFeatureThatIsNotDrawn) {
  const Mesh mesh = loadMesh(kMeshes / GetParam().file);
  EXPECT_GT(triangles(mesh), 0u);
  EXPECT_EQ(mesh.ignored, GetParam().ignored);
}

INSTANTIATE_TEST_SUITE_P(
    Features, LoadMeshIgnored,
    testing::Values(IgnoredCase{"ignored_texture.gltf", {"texture '*0' (its meshes have no texture coordinates)"}},
                    IgnoredCase{"ignored_texture.obj",
                                {"texture 'checker.png' (cannot read " +
                                 std::filesystem::weakly_canonical(kMeshes / "checker.png").string() +
                                 ": No such file or directory)"}},
                    IgnoredCase{"ignored_normal_map.gltf",
                                {"textures other than base colour (normals; 1 material)",
                                 "texture coordinates past the first set (1 mesh)"}},
                    // Vertex colours are drawn, varying or not.
                    IgnoredCase{"varying_vertex_colours.ply", {}}, IgnoredCase{"textured_cube_embedded.gltf", {}},
                    IgnoredCase{"ignored_lines.obj", {"lines and points (1 mesh)"}},
                    IgnoredCase{"ignored_skin.gltf", {"skinning (1 mesh; drawn in the bind pose)"}},
                    IgnoredCase{"ignored_morph_target.gltf", {"morph targets (1 mesh; the base shape is drawn)"}},
                    IgnoredCase{"ignored_camera_light.gltf", {"1 camera", "1 light"}},
                    // A uniform vertex colour is drawn (as the part's colour): nothing to say.
                    IgnoredCase{"vertex_colour.ply", {}}, IgnoredCase{"box_y_up.gltf", {}}),
    [](const testing::TestParamInfo<IgnoredCase>& p) {
      std::string name = p.param.file;
      for (char& c : name)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
      return name;
    });

TEST(LoadMesh, TinyTrianglesInAFileInMetresAreKept) {
  // assimp's area check would drop all twelve (each under 1e-6 square units): holes in CAD meshes.
  const Mesh mesh = loadMesh(kMeshes / "box_tenth_mm.obj");
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_TRUE(boundsAre(mesh, {0, 0, 0}, {1e-4, 2e-4, 3e-4}, 1e-10));  // float positions
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, IndexedFileWithoutNormalsGetsFlatBoxNormals) {
  // 8 shared corners: assimp's own GenSmoothNormals would give each corner one face's normal.
  const Mesh mesh = loadMesh(kMeshes / "box_indexed_no_normals.ply");
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_EQ(vertices(mesh), 24u);
  EXPECT_TRUE(normalsAreUnit(mesh));
  EXPECT_TRUE(flatShaded(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, PlyHeaderLineWithoutKeywordIsAComment) {
  // As Blender 2.47 wrote it (assimp's PLY/Wuson.ply): assimp reads the file, and so does io.
  const Mesh mesh = loadMesh(kMeshes / "ply_blender_247_header.ply");
  EXPECT_EQ(triangles(mesh), 12u);
  EXPECT_TRUE(boundsAre(mesh, {0, 0, 0}, {1, 2, 3}, 0.0));
}

TEST(LoadMesh, GltfWithoutNormalsGetsFlatBoxNormals) {
  const Mesh mesh = loadMesh(kMeshes / "box_no_normals.gltf");
  EXPECT_EQ(vertices(mesh), 24u);
  EXPECT_TRUE(flatShaded(mesh));
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_FALSE(mesh.parts[0].color.has_value());  // no material: assimp's white placeholder
}

TEST(LoadMesh, GeneratedNormalsSmoothACylinderAndKeepItsCapsSharp) {
  // 16 sides (22.5 deg apart, under the crease angle), caps at 90 deg (over it).
  const Mesh mesh = loadMesh(kMeshes / "cylinder_indexed_no_normals.ply");
  EXPECT_EQ(triangles(mesh), 16u * 2 + 14u * 2);
  EXPECT_EQ(vertices(mesh), 16u * 4);  // each rim position: one side normal, one cap normal
  ASSERT_TRUE(normalsAreUnit(mesh));
  const MeshPart& part = mesh.parts.at(0);
  for (std::size_t v = 0; v < part.positions.size(); ++v) {
    const Eigen::Vector3f& p = part.positions[v];
    const Eigen::Vector3f& n = part.normals[v];
    if (std::abs(n.z()) > 0.5f) {
      EXPECT_NEAR(n.z(), p.z() > 1.0f ? 1.0f : -1.0f, 1e-6f) << "cap vertex " << v;
    } else {
      const Eigen::Vector3f radial(p.x(), p.y(), 0.0f);
      EXPECT_GT(n.dot(radial.normalized()), 0.99999f) << "side vertex " << v << " is not smooth";
    }
  }
}

TEST(LoadMesh, UniformVertexColourBecomesThePartColour) {
  const Mesh mesh = loadMesh(kMeshes / "vertex_colour.ply");
  ASSERT_EQ(mesh.parts.size(), 1u);
  expectColor(mesh.parts[0], {1.0f, srgbToLinear(128.0f / 255.0f), 0.0f});
}

TEST(LoadMesh, VaryingVertexColoursArePerVertexAndSrgbDecoded) {
  const Mesh mesh = loadMesh(kMeshes / "varying_vertex_colours.ply");
  ASSERT_EQ(mesh.parts.size(), 1u);
  const MeshPart& part = mesh.parts[0];
  ASSERT_EQ(part.colors.size(), part.positions.size());
  expectColor(part, {1.0f, 1.0f, 1.0f});  // a placeholder material: the vertex colours are the colour
  bool found = false;  // the file's red channel is 30 * (vertex index): 120 somewhere
  for (const Eigen::Vector3f& c : part.colors) found = found || std::abs(c.x() - srgbToLinear(120.0f / 255.0f)) < 1e-6f;
  EXPECT_TRUE(found);
  EXPECT_FALSE(part.plain());
}

TEST(LoadMesh, GltfVertexColoursAreLinear) {
  const Mesh mesh = loadMesh(kMeshes / "vertex_colours.gltf");
  ASSERT_EQ(mesh.parts.size(), 1u);
  const MeshPart& part = mesh.parts[0];
  ASSERT_EQ(part.colors.size(), part.positions.size());
  expectColor(part, {1.0f, 0.5f, 1.0f});  // baseColorFactor, multiplied by the renderer
  for (std::size_t v = 0; v < part.positions.size(); ++v)
    if (part.normals[v].y() < -0.5f) {
      EXPECT_TRUE(part.colors[v].isApprox(Eigen::Vector3f(0.6f, 0.8f, 0.2f))) << v;
    }
}

TEST(LoadMesh, EmbeddedBaseColourTextureWithItsUvs) {
  const Mesh mesh = loadMesh(kMeshes / "textured_cube_embedded.gltf");
  ASSERT_EQ(mesh.parts.size(), 1u);
  ASSERT_EQ(mesh.textures.size(), 1u);
  const MeshPart& part = mesh.parts[0];
  EXPECT_EQ(part.texture, 0);
  ASSERT_EQ(part.uvs.size(), part.positions.size());
  EXPECT_EQ(part.metallic, 0.0f);
  EXPECT_EQ(part.roughness, 0.5f);
  const image::Image& checker = mesh.textures[0];
  ASSERT_EQ(checker.width, 64);
  ASSERT_EQ(checker.height, 64);
  EXPECT_EQ((std::array{checker.pixel(16, 16)[0], checker.pixel(16, 16)[1], checker.pixel(16, 16)[2]}),
            (std::array<std::uint8_t, 3>{200, 40, 40}));
  // The -Y face's corner at -X, +Z (the image's top-left, seen from outside) has (u, v) = (0, 1):
  // assimp's convention, v = 0 at the image's bottom row.
  for (std::size_t v = 0; v < part.positions.size(); ++v)
    if (part.normals[v].y() < -0.5f && part.positions[v].x() < 0 && part.positions[v].z() > 0) {
      EXPECT_TRUE(part.uvs[v].isApprox(Eigen::Vector2f(0, 1))) << part.uvs[v].transpose();
    }
}

TEST(LoadMesh, TexturesOfEveryFormatAreTheSameImage) {
  const Mesh reference = loadMesh(kMeshes / "textured_cube_embedded.gltf");
  for (const char* file : {"textured_cube_external.gltf", "textured_cube.obj"}) {
    const Mesh mesh = loadMesh(kMeshes / file);
    ASSERT_EQ(mesh.textures.size(), 1u) << file;
    EXPECT_EQ(mesh.textures[0], reference.textures[0]) << file;
    EXPECT_TRUE(mesh.ignored.empty()) << file << ": " << mesh.ignored.front();
  }
  const Mesh jpeg = loadMesh(kMeshes / "textured_cube_jpeg.dae");
  ASSERT_EQ(jpeg.textures.size(), 1u);
  EXPECT_EQ(jpeg.textures[0].width, 64);
  EXPECT_EQ(jpeg.parts[0].texture, 0);
}

TEST(LoadMesh, GltfWithoutFactorsGetsTheSpecificationsDefaults) {
  const Mesh mesh = loadMesh(kMeshes / "box_y_up.gltf");
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_EQ(mesh.parts[0].metallic, 1.0f);
  EXPECT_EQ(mesh.parts[0].roughness, 1.0f);
  EXPECT_FALSE(mesh.parts[0].plain());
}

TEST(LoadMesh, ATextureOutsideTheFoldersIsNotRead) {
  const std::filesystem::path file = kMeshes / "confined" / "texture_outside.obj";
  const std::string root = std::filesystem::weakly_canonical(kMeshes).string();
  const Mesh alone = loadMesh(file);  // by default the mesh file's own folder only
  EXPECT_TRUE(alone.textures.empty());
  EXPECT_EQ(alone.parts[0].texture, -1);
  EXPECT_EQ(alone.ignored, (std::vector<std::string>{"texture '../checker_2x2.png' (" + root +
                                                      "/checker_2x2.png is outside the folders the scene may read; "
                                                      "--allow-path " + root + " would allow it)"}));
  const Mesh allowed = loadMesh(file, {.folders = {kMeshes}});
  EXPECT_EQ(allowed.textures.size(), 1u);
  EXPECT_TRUE(allowed.ignored.empty());
}

TEST(LoadMesh, ObjMaterialsGiveOnePartEachWithLinearisedKd) {
  const Mesh mesh = loadMesh(kMeshes / "two_materials.obj");
  ASSERT_EQ(mesh.parts.size(), 2u);
  EXPECT_EQ(triangles(mesh), 24u);
  EXPECT_TRUE(boundsAre(mesh, {0, 0, 0}, {3, 2, 3}, 0.0));
  expectColor(mesh.parts[0], {srgbToLinear(0.5f), srgbToLinear(0.25f), 1.0f});
  expectColor(mesh.parts[1], {1.0f, 0.0f, 0.0f});
  EXPECT_TRUE(closedAndOutward(mesh));
}

// ---- Node transforms
// ------------------------------------------------------------------------------

TEST(LoadMesh, NodeTransformsAreBakedAndNormalsUseTheInverseTranspose) {
  // A unit wedge under root (translate 0,0,5) and child (translate 10,0,0, scale 1,3,1), Y-up file:
  // file bounds [10,11] x [0,3] x [5,6] -> world [10,11] x [-6,-5] x [0,3].
  const Mesh mesh = loadMesh(kMeshes / "nodes_translated_scaled.gltf");
  EXPECT_EQ(triangles(mesh), 8u);
  EXPECT_TRUE(boundsAre(mesh, {10, -6, 0}, {11, -5, 3}, 1e-6));
  EXPECT_TRUE(normalsAreUnit(mesh));
  EXPECT_TRUE(flatShaded(mesh));  // the slanted face's normal stays perpendicular under the scale
  EXPECT_TRUE(closedAndOutward(mesh));
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_FALSE(mesh.parts[0].color.has_value());
}

TEST(LoadMesh, MirroringNodeKeepsTrianglesCounterClockwiseFromOutside) {
  const Mesh mesh = loadMesh(kMeshes / "mirrored_node.gltf");
  EXPECT_TRUE(boundsAre(mesh, {-1, -3, 0}, {0, 0, 2}, 1e-6));
  EXPECT_TRUE(flatShaded(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
}

TEST(LoadMesh, MeshUsedByTwoNodesIsBakedTwiceIntoOnePart) {
  const Mesh mesh = loadMesh(kMeshes / "instanced_mesh.gltf");
  ASSERT_EQ(mesh.parts.size(), 1u);
  EXPECT_EQ(triangles(mesh), 24u);
  EXPECT_TRUE(boundsAre(mesh, {0, -3, 0}, {6, 0, 2}, 1e-6));
}

// ---- Bad files
// --------------------------------------------------------------------------------------

struct BadFile {
  const char* file;
  const char* reason;  // a part of the message after the path: assimp's own text where it has one
};

void PrintTo(const BadFile& b, std::ostream* os) {
  *os << b.file;
}

class LoadBadMesh : public ::testing::TestWithParam<BadFile> {};

TEST_P(LoadBadMesh, IsInputErrorNamingTheFileAndTheReason) {
  const std::filesystem::path file = kMeshes / GetParam().file;
  try {
    loadMesh(file);
    FAIL() << "no InputError for " << file;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith(file.string() + ": "));
    EXPECT_THAT(e.what(), HasSubstr(GetParam().reason));
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, LoadBadMesh,
    ::testing::Values(
        BadFile{"missing.stl", "cannot read mesh: No such file or directory"},
        BadFile{"truncated.stl",
                "not an STL file: as binary STL its header announces 12 triangles, which take 684 "
                "bytes, but the file has 659 (truncated?); an ASCII STL starts with 'solid'"},
        BadFile{"truncated_solid_header.stl",
                "not a readable STL file: it starts with 'solid', so it was read as ASCII STL, "
                "and no facet was found; if it is a binary STL, its header announces 12 "
                "triangles, which take 684 bytes, but the file has 659 (truncated?)"},
        BadFile{"garbage.stl", "not an STL file: as binary STL its header announces"},
        BadFile{"garbage.glb", "assimp cannot import it: No suitable reader found"},
        BadFile{"garbage.obj", "assimp cannot import it: OBJ: Invalid face index."},
        BadFile{"empty.stl", "assimp cannot import it: File is empty"},
        BadFile{"zero_triangles.stl",
                "assimp cannot import it: STL: file is empty. There are no facets defined"},
        BadFile{"lines_only.obj", "no triangles (empty mesh): the file holds only points or lines"},
        BadFile{"zero_area_only.obj", "no triangles (empty mesh)"},
        BadFile{"nan_vertex.obj",
                "vertex 1 of mesh 'defaultobject' has a non-finite coordinate (NaN or infinity)"},
        BadFile{"inf_vertex.stl", "has a non-finite coordinate (NaN or infinity)"},
        BadFile{"bad_fbx_axes.fbx",
                "FBX axis system is inconsistent (UpAxis 1, FrontAxis 1, CoordAxis 0)"},
        BadFile{"unsupported_format.3ds",
                "unsupported mesh format '.3ds' (supported: .obj, .stl, .ply, .gltf, .glb, .dae, "
                ".fbx)"},
        // assimp 5.2.5 would never return on these, or crash: io refuses them first.
        BadFile{"ply_without_end_header.ply", "PLY header has no 'end_header' line"},
        BadFile{"ply_huge_list_length.ply",
                "PLY list length '9999999999' in element 'face' 0 (line 19) is not a valid count"},
        BadFile{"collada_non_integer_index.dae",
                "line 13: Collada index list <p> holds something other than digits"},
        BadFile{"collada_array_without_count.dae",
                "line 11: Collada <accessor> of 'nor-a' reads 72 values, but the array holds 0 "
                "(its count attribute)"},
        BadFile{"collada_accessor_overruns_array.dae",
                "line 11: Collada <accessor> of 'nor-a' reads 72 values, but the array holds 6 "
                "(its count attribute)"},
        BadFile{"collada_accessor_count_hex.dae",
                "line 11: Collada <accessor> count='0x18' is not a whole number"},
        BadFile{"collada_accessor_stride_zero.dae",
                "line 11: Collada <accessor> of 'nor-a' has stride 0"},
        BadFile{"collada_instance_node_cycle.dae",
                "Collada nodes instance themselves (a cycle of <instance_node>)"},
        BadFile{"fbx_connection_cycle.fbx", "FBX object connections form a cycle"},
        BadFile{"fbx_binary_connection_cycle.fbx", "FBX object connections form a cycle"},
        BadFile{"glb_chunk_length_too_large.glb",
                "binary glTF chunk of 4294967040 bytes exceeds the file"}),
    [](const ::testing::TestParamInfo<BadFile>& p) { return testName(p.param.file); });

TEST(LoadMesh, DirectoryIsInputError) {
  try {
    loadMesh(kMeshes);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith(kMeshes.string() + ": cannot read mesh: is a directory"));
  }
}

TEST(LoadMesh, UnreadableFileIsInputError) {
  if (::geteuid() == 0) GTEST_SKIP() << "root reads files without read permission";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("articula_io_unreadable_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "box.stl";
  std::filesystem::copy_file(kMeshes / "box_ascii.stl", file,
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::permissions(file, std::filesystem::perms::none);
  EXPECT_THROW(
      {
        try {
          loadMesh(file);
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(),
                      StartsWith(file.string() + ": cannot read mesh: Permission denied"));
          throw;
        }
      },
      InputError);
  std::filesystem::remove_all(dir);
}

// ---- Cache
// ------------------------------------------------------------------------------------------

TEST(MeshCache, LoadsEachFileOnceWhateverThePathSpelling) {
  MeshCache cache;
  const Mesh& a = cache.load(kMeshes / "box_ascii.stl");
  const Mesh& b = cache.load(kMeshes / ".." / "meshes" / "." / "box_ascii.stl");
  EXPECT_EQ(&a, &b);
  EXPECT_EQ(cache.size(), 1u);
  const Mesh& c = cache.load(kMeshes / "box_no_normals.stl");
  EXPECT_NE(&a, &c);
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(&cache.load(kMeshes / "box_ascii.stl"), &a);  // still valid after another insertion
  EXPECT_EQ(triangles(a), 12u);
}

TEST(MeshCache, ReadsTheFileOnlyOnce) {
  // Replace the file after the first load: the cache must still hand out the first mesh.
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("articula_io_cache_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "part.obj";
  std::filesystem::copy_file(kMeshes / "two_materials.obj", file,
                             std::filesystem::copy_options::overwrite_existing);
  MeshCache cache;
  EXPECT_EQ(triangles(cache.load(file)), 24u);
  std::filesystem::copy_file(kMeshes / "zero_area_only.obj", file,
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(triangles(cache.load(file)), 24u);
  EXPECT_THROW(loadMesh(file), InputError);  // what a second read would have given
  std::filesystem::remove_all(dir);
}

TEST(MeshCache, DoesNotRememberFailures) {
  MeshCache cache;
  EXPECT_THROW(cache.load(kMeshes / "missing.stl"), InputError);
  EXPECT_THROW(cache.load(kMeshes / "garbage.glb"), InputError);
  EXPECT_EQ(cache.size(), 0u);
}

// ---- The project's own assets
// -----------------------------------------------------------------------

struct Asset {
  const char* file;
  std::size_t triangles;
  std::size_t parts;
  bool colored;
  Eigen::Vector3d min, max;  // in the units loadMesh returns (mm for the STL files)
};

void PrintTo(const Asset& a, std::ostream* os) {
  *os << a.file;
}

class LoadAsset : public ::testing::TestWithParam<Asset> {};

TEST_P(LoadAsset, HasItsDocumentedShapeFrameAndColours) {
  const Asset& asset = GetParam();
  const Mesh mesh = loadMesh(kAssets / asset.file);
  EXPECT_EQ(triangles(mesh), asset.triangles);
  EXPECT_EQ(mesh.parts.size(), asset.parts);
  const double size = (asset.max - asset.min).maxCoeff();
  EXPECT_TRUE(boundsAre(mesh, asset.min, asset.max, 1e-5 * size));
  EXPECT_TRUE(normalsAreUnit(mesh));
  EXPECT_TRUE(closedAndOutward(mesh));
  for (const MeshPart& part : mesh.parts) EXPECT_EQ(part.color.has_value(), asset.colored);
}

// The numbers follow scripts/make-assets (and assets/README.md).
INSTANTIATE_TEST_SUITE_P(
    Assets, LoadAsset,
    ::testing::Values(
        Asset{"arm_base.stl", 808, 1, false, {-150, -150, 0}, {150, 150, 100}},
        Asset{"arm_upper.obj", 1156, 2, true, {-0.062, -0.062, -0.045}, {0.412, 0.062, 0.045}},
        Asset{"arm_forearm.gltf", 1092, 2, true, {-0.052, -0.052, -0.04}, {0.338, 0.052, 0.04}},
        Asset{"arm_wrist.glb", 632, 2, true, {-0.046, -0.046, 0.0}, {0.046, 0.046, 0.066}},
        Asset{"arm_finger.stl", 132, 1, false, {-12, -8, 0}, {12, 8, 80}},
        Asset{"figure_torso.dae", 448, 2, true, {-0.18, -0.11, 0.0}, {0.18, 0.11, 0.56}},
        Asset{"figure_limb.ply", 640, 1, true, {-0.042, -0.042, -0.32}, {0.042, 0.042, 0.02}},
        Asset{"figure_foot.fbx", 520, 2, true, {-0.075, -0.05, -0.09}, {0.19, 0.05, 0.012}}),
    [](const ::testing::TestParamInfo<Asset>& p) { return testName(p.param.file); });

TEST(LoadAsset, SameDisplayColourFromEveryFormat) {
  // Graphite is stored as Kd in OBJ, as linear baseColorFactor in glTF, as <diffuse> in Collada and
  // as DiffuseColor in FBX: all must load as the same linear colour.
  const Eigen::Vector3f graphite(srgbToLinear(0.22f), srgbToLinear(0.23f), srgbToLinear(0.25f));
  for (const char* file :
       {"arm_upper.obj", "arm_forearm.gltf", "figure_torso.dae", "figure_foot.fbx"}) {
    SCOPED_TRACE(file);
    const Mesh mesh = loadMesh(kAssets / file);
    bool found = false;
    for (const MeshPart& part : mesh.parts)
      found = found || (part.color && (*part.color - graphite).cwiseAbs().maxCoeff() < 2e-6f);
    EXPECT_TRUE(found);
  }
}

}  // namespace
}  // namespace articula::io
