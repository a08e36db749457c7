// The point of a triangle nearest a point, in each of the triangle's Voronoi regions, against
// hand-computed answers.
#include "geometry/closest_point.hpp"

#include <gtest/gtest.h>

namespace articula::geometry {
namespace {

// The right triangle (0,0,0), (2,0,0), (0,2,0) in the plane z = 0.
const Eigen::Vector3d a(0, 0, 0), b(2, 0, 0), c(0, 2, 0);

Eigen::Vector3d nearest(double x, double y, double z) { return closestOnTriangle({x, y, z}, a, b, c); }

TEST(ClosestOnTriangle, AboveTheFaceIsTheFootOfThePerpendicular) {
  EXPECT_TRUE(nearest(0.5, 0.5, 3).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
  EXPECT_TRUE(nearest(0.5, 0.5, -1).isApprox(Eigen::Vector3d(0.5, 0.5, 0)));
}

TEST(ClosestOnTriangle, BeyondACornerIsTheCorner) {
  EXPECT_EQ(nearest(-1, -1, 1), a);
  EXPECT_EQ(nearest(3, -1, 0), b);
  EXPECT_EQ(nearest(-0.5, 4, 2), c);
}

TEST(ClosestOnTriangle, BesideAnEdgeIsOnTheEdge) {
  EXPECT_TRUE(nearest(1, -2, 1).isApprox(Eigen::Vector3d(1, 0, 0)));     // beside ab
  EXPECT_TRUE(nearest(-3, 1.5, 0).isApprox(Eigen::Vector3d(0, 1.5, 0)));  // beside ac
  EXPECT_TRUE(nearest(2, 2, 5).isApprox(Eigen::Vector3d(1, 1, 0)));      // beside bc, its middle
}

}  // namespace
}  // namespace articula::geometry
