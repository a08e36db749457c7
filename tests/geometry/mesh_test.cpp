// Built-in shapes: counts, bounds, outward normals, counter-clockwise winding, watertightness.
#include "geometry/mesh.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <tuple>

namespace articula::geometry {
namespace {

using Key = std::tuple<float, float, float>;
Key key(const Eigen::Vector3f& p) {
  return {p.x(), p.y(), p.z()};
}

void expectBounds(const Mesh& mesh, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  const Bounds b = bounds(mesh);
  ASSERT_FALSE(b.empty());
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(b.min[i], min[i], 1e-6) << "axis " << i;
    EXPECT_NEAR(b.max[i], max[i], 1e-6) << "axis " << i;
  }
}

// Every part well-formed: parallel arrays, indices in range, unit normals.
void expectWellFormed(const Mesh& mesh) {
  for (const MeshPart& part : mesh.parts) {
    ASSERT_EQ(part.positions.size(), part.normals.size());
    ASSERT_EQ(part.indices.size() % 3, 0u);
    for (std::uint32_t i : part.indices) ASSERT_LT(i, part.positions.size());
    for (const Eigen::Vector3f& n : part.normals) EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
  }
}

// Each triangle's geometric normal (from its counter-clockwise winding) agrees with its vertex
// normals and has non-zero area.
void expectWindingMatchesNormals(const Mesh& mesh) {
  int bad = 0;
  for (const MeshPart& part : mesh.parts) {
    for (std::size_t t = 0; t < part.indices.size(); t += 3) {
      const auto i0 = part.indices[t], i1 = part.indices[t + 1], i2 = part.indices[t + 2];
      const Eigen::Vector3f& a = part.positions[i0];
      const Eigen::Vector3f face = (part.positions[i1] - a).cross(part.positions[i2] - a);
      const Eigen::Vector3f smooth = part.normals[i0] + part.normals[i1] + part.normals[i2];
      if (!(face.norm() > 0) || face.dot(smooth) <= 0) ++bad;
    }
  }
  EXPECT_EQ(bad, 0) << "triangles whose winding disagrees with their normals, or degenerate";
}

// Closed and consistently oriented: every directed edge a->b (by position) is matched by exactly
// one b->a.
void expectWatertight(const Mesh& mesh) {
  std::map<std::pair<Key, Key>, int> edges;
  for (const MeshPart& part : mesh.parts)
    for (std::size_t t = 0; t < part.indices.size(); t += 3)
      for (int e = 0; e < 3; ++e) {
        const Key a = key(part.positions[part.indices[t + static_cast<std::size_t>(e)]]);
        const Key b = key(part.positions[part.indices[t + static_cast<std::size_t>((e + 1) % 3)]]);
        ++edges[{a, b}];
      }
  int unmatched = 0;
  for (const auto& [edge, count] : edges) {
    const auto reverse = edges.find({edge.second, edge.first});
    if (count != 1 || reverse == edges.end() || reverse->second != 1) ++unmatched;
  }
  EXPECT_EQ(unmatched, 0) << "edges without exactly one opposite twin";
}

// Normals point away from the axis (or centre): dot(normal, position - centre) > 0, checked
// where the surface is curved.
void expectOutwardFrom(const Mesh& mesh,
                       const std::function<Eigen::Vector3f(const Eigen::Vector3f&)>& centreOf) {
  int bad = 0;
  for (const MeshPart& part : mesh.parts)
    for (std::size_t i = 0; i < part.positions.size(); ++i) {
      const Eigen::Vector3f d = part.positions[i] - centreOf(part.positions[i]);
      if (d.norm() > 1e-6f && part.normals[i].dot(d) <= 0) ++bad;
    }
  EXPECT_EQ(bad, 0);
}

TEST(MeshShapes, BoxHasTwelveFlatTrianglesAndItsSizeAsBounds) {
  const Mesh box = makeBox({1, 2, 3});
  EXPECT_EQ(box.triangleCount(), 12u);
  EXPECT_EQ(box.vertexCount(), 24u);
  expectBounds(box, {-0.5, -1, -1.5}, {0.5, 1, 1.5});
  expectWellFormed(box);
  expectWindingMatchesNormals(box);
  expectWatertight(box);
  // Flat faces: each normal is an axis, pointing to the side its vertex is on.
  for (std::size_t i = 0; i < box.parts[0].positions.size(); ++i) {
    const Eigen::Vector3f& n = box.parts[0].normals[i];
    const Eigen::Vector3f& p = box.parts[0].positions[i];
    EXPECT_FLOAT_EQ(n.cwiseAbs().sum(), 1.0f);
    EXPECT_GT(n.dot(p), 0.0f);
  }
}

TEST(MeshShapes, CylinderAlongZWithCaps) {
  const Mesh c = makeCylinder(0.5, 2, 24);
  EXPECT_EQ(c.triangleCount(), 4u * 24u);  // two caps of 24, a side of 48
  expectBounds(c, {-0.5, -0.5, -1}, {0.5, 0.5, 1});
  expectWellFormed(c);
  expectWindingMatchesNormals(c);
  expectWatertight(c);
  // Side normals are radial (those with no z component belong to the side).
  int side = 0;
  for (std::size_t i = 0; i < c.parts[0].positions.size(); ++i) {
    const Eigen::Vector3f& n = c.parts[0].normals[i];
    const Eigen::Vector3f& p = c.parts[0].positions[i];
    if (std::abs(n.z()) > 1e-6f) {
      EXPECT_NEAR(std::abs(n.z()), 1.0f, 1e-6f);
      EXPECT_GT(n.z() * p.z(), 0.0f);  // caps face away from the middle
      continue;
    }
    ++side;
    EXPECT_GT(n.dot(Eigen::Vector3f(p.x(), p.y(), 0)), 0.0f);
    EXPECT_NEAR(Eigen::Vector2f(p.x(), p.y()).norm(), 0.5f, 1e-6f);
  }
  EXPECT_EQ(side, 2 * 24);
}

TEST(MeshShapes, SphereNormalsAreRadial) {
  const Mesh s = makeSphere(2, 20, 10);
  EXPECT_EQ(s.triangleCount(), 20u * (2u * 10u - 2u));
  expectBounds(s, {-2, -2, -2}, {2, 2, 2});
  expectWellFormed(s);
  expectWindingMatchesNormals(s);
  expectWatertight(s);
  expectOutwardFrom(s, [](const Eigen::Vector3f&) { return Eigen::Vector3f::Zero(); });
  for (std::size_t i = 0; i < s.parts[0].positions.size(); ++i) {
    const Eigen::Vector3f& p = s.parts[0].positions[i];
    EXPECT_NEAR(p.norm(), 2.0f, 1e-5f);
    EXPECT_NEAR((p / 2.0f - s.parts[0].normals[i]).norm(), 0.0f, 1e-5f);
  }
}

TEST(MeshShapes, CapsuleIsACylinderWithHemisphericalEnds) {
  const Mesh c = makeCapsule(0.25, 1, 16, 6);
  EXPECT_EQ(c.triangleCount(), 4u * 6u * 16u);
  expectBounds(c, {-0.25, -0.25, -0.75}, {0.25, 0.25, 0.75});
  expectWellFormed(c);
  expectWindingMatchesNormals(c);
  expectWatertight(c);
  // Outward from the nearest point of the axis segment z in [-0.5, 0.5].
  expectOutwardFrom(c, [](const Eigen::Vector3f& p) {
    return Eigen::Vector3f(0, 0, std::clamp(p.z(), -0.5f, 0.5f));
  });
}

TEST(MeshShapes, CapsuleOfZeroLengthIsASphere) {
  const Mesh c = makeCapsule(1, 0, 12, 4);
  EXPECT_EQ(c.triangleCount(), 12u * (2u * 8u - 2u));
  expectWindingMatchesNormals(c);
  expectWatertight(c);
}

TEST(MeshShapes, ConeApexUpBaseDown) {
  const Mesh c = makeCone(0.5, 1, 16);
  EXPECT_EQ(c.triangleCount(), 2u * 16u);
  expectBounds(c, {-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5});
  expectWellFormed(c);
  expectWindingMatchesNormals(c);
  expectWatertight(c);
}

TEST(MeshShapes, CountsAndBoundsAddUpOverParts) {
  Mesh two = makeBox({1, 1, 1});
  Mesh moved = makeSphere(1, 8, 4);
  for (Eigen::Vector3f& p : moved.parts[0].positions) p += Eigen::Vector3f(3, 0, 0);
  two.parts.push_back(moved.parts[0]);
  EXPECT_EQ(two.triangleCount(), 12u + moved.triangleCount());
  EXPECT_EQ(two.vertexCount(), 24u + moved.vertexCount());
  expectBounds(two, {-0.5, -1, -1}, {4, 1, 1});
  EXPECT_TRUE(bounds(Mesh{}).empty());
}

}  // namespace
}  // namespace articula::geometry
