// The camera maths (no GL): view and projection conventions, the lights (framing_test.cpp: the
// automatic camera).
#include "geometry/camera.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

namespace articula::geometry {
namespace {

TEST(Camera, ViewMatrixLooksDownMinusZWithUpAsPlusY) {
  Camera c;
  c.position = {3, -3, 2};
  c.target = {0, 0, 0.5};
  const Eigen::Matrix4d v = viewMatrix(c);
  const Eigen::Vector4d target = v * c.target.homogeneous();
  EXPECT_NEAR(target.x(), 0, 1e-12);
  EXPECT_NEAR(target.y(), 0, 1e-12);
  EXPECT_NEAR(target.z(), -(c.target - c.position).norm(), 1e-12);
  const Eigen::Vector4d above = v * (c.target + Eigen::Vector3d::UnitZ()).homogeneous();
  EXPECT_GT(above.y(), 0.5);
  const Eigen::Matrix3d R = v.topLeftCorner<3, 3>();
  EXPECT_TRUE(R.isUnitary(1e-12));
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
}

TEST(Camera, LookingStraightDownStillHasAnUpVector) {
  Camera c;
  c.position = {0, 0, 5};
  c.target = {0, 0, 0};
  const Eigen::Matrix4d v = viewMatrix(c);
  const Eigen::Matrix3d R = v.topLeftCorner<3, 3>();
  EXPECT_TRUE(v.allFinite());
  EXPECT_TRUE(R.isUnitary(1e-12));
  EXPECT_TRUE(keyLightDirection(c).allFinite());
}

TEST(Camera, ProjectToImageHasTheTargetInTheMiddleAndRowsTopDown) {
  const Camera c;
  const Eigen::Vector2d middle = projectToImage(c, 320, 240, c.target);
  EXPECT_NEAR(middle.x(), 160, 1e-9);
  EXPECT_NEAR(middle.y(), 120, 1e-9);
  EXPECT_LT(projectToImage(c, 320, 240, c.target + Eigen::Vector3d(0, 0, 0.3)).y(), 120);
  Camera ortho = c;
  ortho.projection = Camera::Projection::Orthographic;
  ortho.orthoHeight = 2;
  // One metre above the target is half the view's height above the middle: a quarter of the image
  // up, foreshortened by the view's tilt.
  const Eigen::Vector2d up = projectToImage(ortho, 320, 240, c.target + Eigen::Vector3d(0, 0, 1));
  const double tilt = std::asin((c.position - c.target).normalized().z());
  EXPECT_NEAR(up.y(), 120 - 120 * std::cos(tilt), 1e-9);
}

TEST(Camera, KeyLightIsHighOverTheViewersLeftShoulderAndFillFromTheRight) {
  const Camera c;
  const Eigen::Vector3d key = keyLightDirection(c), fill = fillLightDirection(c);
  EXPECT_NEAR(key.norm(), 1, 1e-12);
  EXPECT_NEAR(std::asin(key.z()) * 180 / std::numbers::pi, 50, 1e-9);
  const Eigen::Matrix4d v = viewMatrix(c);
  const Eigen::Matrix3d R = v.topLeftCorner<3, 3>();
  const Eigen::Vector3d keyEye = R * key, fillEye = R * fill;
  EXPECT_LT(keyEye.x(), 0);  // left
  EXPECT_GT(keyEye.z(), 0);  // from the camera's side
  EXPECT_GT(fillEye.x(), 0);
  EXPECT_LT(fill.z(), key.z());
}

// The sidecar's camera: OpenCV axes (x right, y down, z forward) and pixel centres at integers.
TEST(Camera, CameraPoseHasZAlongTheViewXToTheRightAndYDownTheImage) {
  Camera c;
  c.position = {3, -3, 2};
  c.target = {0, 0, 0.5};
  const Eigen::Isometry3d X_WC = cameraPose(c);
  EXPECT_TRUE(X_WC.translation().isApprox(c.position, 1e-12));
  const Eigen::Matrix3d R = X_WC.linear();
  EXPECT_TRUE(R.isUnitary(1e-12));
  EXPECT_NEAR(R.determinant(), 1, 1e-12);
  EXPECT_TRUE(R.col(2).isApprox((c.target - c.position).normalized(), 1e-12));
  EXPECT_LT(R.col(1).z(), -0.5) << "y points down the image: against world up";
  // Right, seen from (3, -3, 2) looking towards the origin: towards +x, +y.
  EXPECT_GT(R.col(0).x(), 0.5);
  EXPECT_GT(R.col(0).y(), 0.5);
}

// For every pixel, projectToPixel with the intrinsics and pose lands where projectToImage (the
// GL projection, pixel (i, j) covering [i, i + 1)) does, half a pixel up and left.
TEST(Camera, IntrinsicsAndPoseProjectAsTheRenderersProjectionDoes) {
  for (const Camera::Projection projection : {Camera::Projection::Perspective, Camera::Projection::Orthographic}) {
    Camera c;
    c.projection = projection;
    c.fovYDegrees = 35;
    c.orthoHeight = 3;
    const int w = 320, h = 200;
    const Intrinsics k = intrinsics(c, w, h);
    EXPECT_EQ(k.orthographic, projection == Camera::Projection::Orthographic);
    EXPECT_DOUBLE_EQ(k.cx, 159.5);
    EXPECT_DOUBLE_EQ(k.cy, 99.5);
    EXPECT_DOUBLE_EQ(k.fx, k.fy);
    const Eigen::Isometry3d X_CW = cameraPose(c).inverse();
    for (const Eigen::Vector3d& p_W : {Eigen::Vector3d(0, 0, 0.5), Eigen::Vector3d(0.7, 0.2, 0.1),
                                       Eigen::Vector3d(-0.4, 0.9, 1.3)}) {
      const std::optional<Eigen::Vector2d> uv = projectToPixel(k, X_CW * p_W);
      ASSERT_TRUE(uv);
      const Eigen::Vector2d edge = projectToImage(c, w, h, p_W);
      EXPECT_NEAR(uv->x(), edge.x() - 0.5, 1e-9) << p_W.transpose();
      EXPECT_NEAR(uv->y(), edge.y() - 0.5, 1e-9) << p_W.transpose();
    }
  }
  const Camera c;
  const Intrinsics k = intrinsics(c, 320, 240);
  EXPECT_NEAR(k.fy, 120 / std::tan(20 * std::numbers::pi / 180), 1e-9);
  EXPECT_TRUE(k.matrix().isApprox((Eigen::Matrix3d() << k.fx, 0, 159.5, 0, k.fy, 119.5, 0, 0, 1).finished()));
  EXPECT_EQ(projectToPixel(k, Eigen::Vector3d(0.1, 0.1, -1)), std::nullopt) << "behind the camera";
  EXPECT_EQ(projectToPixel(k, Eigen::Vector3d(0.1, 0.1, 0)), std::nullopt) << "on its plane";
}

}  // namespace
}  // namespace articula::geometry
