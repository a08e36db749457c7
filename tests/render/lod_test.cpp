// Levels of detail (render/lod.hpp): what the simplifier makes of a mesh, checked against a
// brute-force measure of the distance between the surfaces (no grid), and what the renderer draws
// with them.
#include "render/lod.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

#include "geometry/closest_point.hpp"
#include "geometry/frame_setup.hpp"
#include "geometry/mesh.hpp"
#include "render/renderer.hpp"
#include "render/render_test_support.hpp"

namespace articula::render {
namespace {

// The largest distance from every third vertex of `part` to the surface of the triangles `level`
// (brute force, a third of the vertices to keep it quick under the sanitizers).
double farthestVertex(const geometry::MeshPart& part, const std::vector<std::uint32_t>& level) {
  double farthest = 0;
  for (std::size_t v = 0; v < part.positions.size(); v += 3) {
    const Eigen::Vector3d p = part.positions[v].cast<double>();
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t + 2 < level.size(); t += 3) {
      const Eigen::Vector3d q = geometry::closestOnTriangle(p, part.positions[level[t]].cast<double>(),
                                                  part.positions[level[t + 1]].cast<double>(),
                                                  part.positions[level[t + 2]].cast<double>());
      nearest = std::min(nearest, (q - p).norm());
    }
    farthest = std::max(farthest, nearest);
  }
  return farthest;
}

std::vector<LodLevel> levelsOf(const geometry::MeshPart& part, std::vector<std::uint32_t>& indices) {
  indices = part.indices;
  return buildLods(part.positions, part.normals, 0, indices, 0, static_cast<std::uint32_t>(part.indices.size()));
}

TEST(Lod, ADenseSphereThinsLevelByLevelWithinTheErrorEachLevelReports) {
  const geometry::Mesh sphere = geometry::makeSphere(0.5, 64, 32);  // 3,968 triangles
  const geometry::MeshPart& part = sphere.parts[0];
  std::vector<std::uint32_t> indices;
  const std::vector<LodLevel> levels = levelsOf(part, indices);
  ASSERT_GE(levels.size(), 3u);
  EXPECT_EQ(levels[0].firstIndex, 0u);
  EXPECT_EQ(levels[0].indexCount, part.indices.size());
  EXPECT_EQ(levels[0].error, 0.0f);
  for (std::size_t k = 1; k < levels.size(); ++k) {
    SCOPED_TRACE("level " + std::to_string(k));
    const LodLevel& level = levels[k];
    // About kLodStep of the triangles of the level before, and never fewer than the floor.
    EXPECT_LE(level.indexCount, levels[k - 1].indexCount * 85 / 100);
    EXPECT_GE(level.indexCount, levels[k - 1].indexCount * 55 / 100);
    EXPECT_GE(level.indexCount / 3, kMinLodTriangles);
    EXPECT_GT(level.error, levels[k - 1].error);
    ASSERT_LE(level.firstIndex + level.indexCount, indices.size());
    const std::vector<std::uint32_t> triangles(indices.begin() + level.firstIndex,
                                               indices.begin() + level.firstIndex + level.indexCount);
    // Every vertex is one of the sphere's: a level is an index list over the same vertex buffer.
    for (const std::uint32_t i : triangles) ASSERT_LT(i, part.positions.size());
    // Measured independently, by brute force: no vertex of the sphere is farther from the level's
    // surface than the error the level reports (the simplifier's estimate alone was 2.5 times too
    // small here), and the error is not much more than that (it also samples the level's
    // triangles, whose middles lie inside the sphere).
    const double measured = farthestVertex(part, triangles);
    EXPECT_LE(measured, static_cast<double>(level.error) * (1 + 1e-5)) << "reported " << level.error;
    EXPECT_GE(measured * 2, static_cast<double>(level.error));
    EXPECT_LE(level.normalDeviation, kMaxLodNormalDeviation);
  }
}

TEST(Lod, ACoarseCapsuleWithSmoothNormalsKeepsEveryTriangle) {
  // 16 sides with smooth normals 22.5 degrees apart: any collapse moves the interpolated normals
  // by more than kMaxLodNormalDeviation (the darker band an early version drew down the walker's
  // arms).
  const geometry::Mesh capsule = geometry::makeCapsule(0.05, 1.0, 16, 4);
  const geometry::MeshPart& part = capsule.parts[0];
  std::vector<std::uint32_t> indices;
  const std::vector<LodLevel> levels = levelsOf(part, indices);
  EXPECT_EQ(levels.size(), 1u);
}

// A cube whose faces are each an n x n grid of squares, with its own vertices and normal (split
// at the edges, as CAD files come).
geometry::MeshPart gridCube(int n) {
  geometry::MeshPart part;
  for (int axis = 0; axis < 3; ++axis)
    for (const float side : {-1.0f, 1.0f}) {
      Eigen::Vector3f normal = Eigen::Vector3f::Zero();
      normal[axis] = side;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      const auto first = static_cast<std::uint32_t>(part.positions.size());
      for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
          Eigen::Vector3f p = normal;
          p[u] = -1 + 2.0f * static_cast<float>(i) / static_cast<float>(n);
          p[v] = -1 + 2.0f * static_cast<float>(j) / static_cast<float>(n);
          part.positions.push_back(p);
          part.normals.push_back(normal);
        }
      const auto at = [&](int i, int j) { return first + static_cast<std::uint32_t>(j * (n + 1) + i); };
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          // Wound counter-clockwise seen from outside: u x v is +normal on the + side.
          const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
          if (side > 0)
            part.indices.insert(part.indices.end(), {a, b, c, a, c, d});
          else
            part.indices.insert(part.indices.end(), {a, c, b, a, d, c});
        }
    }
  return part;
}

TEST(Lod, AFlatShadedCubeSimplifiesItsFacesAndKeepsItsEdges) {
  // The faces are flat, so a level can drop most of their inner vertices with no error at all;
  // at the edges each corner has three copies with normals 90 degrees apart, and the nearest
  // triangle to a sample there may be the other face's by a hair, which is not a deviation.
  const geometry::MeshPart part = gridCube(16);  // 3,072 triangles
  std::vector<std::uint32_t> indices;
  const std::vector<LodLevel> levels = levelsOf(part, indices);
  ASSERT_GE(levels.size(), 3u);
  EXPECT_LT(levels.back().indexCount, part.indices.size() / 4);
  for (std::size_t k = 1; k < levels.size(); ++k) {
    EXPECT_LT(levels[k].error, 1e-5f) << "level " << k;
    EXPECT_LT(levels[k].normalDeviation, 1e-3f) << "level " << k;
  }
}

TEST(Lod, ASmallPartHasOneLevel) {
  const geometry::Mesh box = geometry::makeBox({1, 1, 1});  // 12 triangles
  std::vector<std::uint32_t> indices;
  const std::vector<LodLevel> levels = levelsOf(box.parts[0], indices);
  ASSERT_EQ(levels.size(), 1u);
  EXPECT_EQ(indices.size(), box.parts[0].indices.size());  // nothing appended
}

TEST(Lod, ChoosesTheCoarsestLevelWithinThePixels) {
  const std::vector<LodLevel> levels{{0, 300, 0.0f, 0.0f}, {300, 150, 0.001f, 0.0f}, {450, 75, 0.004f, 0.0f}};
  EXPECT_EQ(chooseLod(levels, 100, 0.25), 1u);   // 0.1 and 0.4 pixels
  EXPECT_EQ(chooseLod(levels, 1000, 0.25), 0u);  // 1 and 4 pixels
  EXPECT_EQ(chooseLod(levels, 10, 0.25), 2u);    // 0.01 and 0.04 pixels
  EXPECT_EQ(chooseLod(levels, std::numeric_limits<double>::infinity(), 0.25), 0u);
  EXPECT_EQ(chooseLod(levels, 10, 0), 0u);
}

TEST(Lod, PixelsPerUnitIsTheProjectionAtTheSpheresNearestPoint) {
  // A camera at the origin looking down -z with a 60 degree vertical field of view onto 640x480:
  // at distance d a metre spans 240 / (d tan 30 deg) pixels.
  const double f = 1 / std::tan(std::numbers::pi / 6);
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = f * 480.0 / 640.0;
  P(1, 1) = f;
  P(2, 2) = -1.02;
  P(2, 3) = -0.2;
  P(3, 2) = -1;
  EXPECT_NEAR(pixelsPerUnit(P, 640, 480, Eigen::Vector3d(0, 0, -5), 1.0), 240 * f / 4, 1e-9);
  EXPECT_NEAR(pixelsPerUnit(P, 640, 480, Eigen::Vector3d(3, 0, -5), 0.0), 240 * f / 5, 1e-9);
  // The sphere reaches the camera's plane: no finite scale, so level 0.
  EXPECT_TRUE(std::isinf(pixelsPerUnit(P, 640, 480, Eigen::Vector3d(0, 0, -1), 1.5)));
  // Orthographic, 4 m tall on 480 pixels: 120 pixels a metre at any distance.
  Eigen::Matrix4d O = Eigen::Matrix4d::Identity();
  O(0, 0) = 2.0 / (4.0 * 640.0 / 480.0);
  O(1, 1) = 2.0 / 4.0;
  O(2, 2) = -0.1;
  EXPECT_NEAR(pixelsPerUnit(O, 640, 480, Eigen::Vector3d(0, 0, -50), 2.0), 120, 1e-9);
}

// The renderer: a dense sphere (9,024 triangles) near and far, with and without levels of detail.
struct SphereScene {
  std::vector<Eigen::Isometry3d> X_WL{Eigen::Isometry3d::Identity()};
  static geometry::Mesh mesh() { return geometry::makeSphere(0.3, 96, 48); }

  static Renderer make(double lodPixels) {
    Settings s;
    s.width = 320;
    s.height = 240;
    s.gl = test::requestedGl();
    s.lodPixels = lodPixels;
    Renderer r(s);
    const int sphere = r.addMesh(mesh());
    Instance instance;
    instance.mesh = sphere;
    instance.attachment.X_LM = Eigen::Translation3d(0, 0, 0.3);
    r.setInstances({instance});
    geometry::Bounds stage;
    stage.extend(Eigen::Vector3d(-1, -1, 0));
    stage.extend(Eigen::Vector3d(1, 1, 0.6));
    r.setStageBounds(stage);
    return r;
  }
  static geometry::Camera cameraAt(double distance) {
    geometry::Camera camera;
    camera.position = Eigen::Vector3d(distance, 0, 0.3);
    camera.target = Eigen::Vector3d(0, 0, 0.3);
    return camera;
  }
};

TEST(Lod, TheRendererDrawsFewerTrianglesFarAwayAndTheSamePicture) {
  Renderer exact = SphereScene::make(0);
  Renderer lod = SphereScene::make(0.5);
  SphereScene scene;
  const std::size_t triangles = SphereScene::mesh().triangleCount();
  const geometry::Camera far = SphereScene::cameraAt(4.0);
  const image::Image a = exact.draw(scene.X_WL, far);
  EXPECT_EQ(exact.drawnTriangles(), triangles);
  const image::Image b = lod.draw(scene.X_WL, far);
  EXPECT_LE(lod.drawnTriangles(), triangles / 2);
  // The same picture: at most 0.25% of the pixels more than 3/255 apart. (Those are on the
  // outline, which may move by up to the half pixel asked for: an edge pixel against the
  // background can change by half the contrast.)
  int over = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4)
    for (std::size_t k = 0; k < 3; ++k)
      if (std::abs(int{a.rgba[i + k]} - int{b.rgba[i + k]}) > 3) {
        ++over;
        break;
      }
  EXPECT_LE(over, a.width * a.height / 400) << test::writeImage(a, "lod_exact") << " " << test::writeImage(b, "lod_levels");
  // Close up (0.1 m from the sphere, 3,300 pixels a metre) the first level's error would show:
  // every triangle is drawn.
  lod.draw(scene.X_WL, SphereScene::cameraAt(0.4));
  EXPECT_EQ(lod.drawnTriangles(), triangles);
}

}  // namespace
}  // namespace articula::render
