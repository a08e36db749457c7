#include "geometry/camera.hpp"

#include <cmath>
#include <numbers>

namespace articula::geometry {
namespace {

constexpr double kDegree = std::numbers::pi / 180;

struct Basis {
  Eigen::Vector3d forward, right, up;  // unit, right-handed: right x up = -forward
};

Basis cameraBasis(const Camera& camera) {
  Basis b;
  b.forward = camera.target - camera.position;
  if (b.forward.norm() < 1e-12) b.forward = Eigen::Vector3d(0, 1, 0);  // degenerate: look along +y
  b.forward.normalize();
  Eigen::Vector3d up = camera.up.norm() > 1e-12 ? camera.up.normalized() : Eigen::Vector3d::UnitZ();
  if (b.forward.cross(up).norm() < 1e-9)
    up = std::abs(b.forward.y()) < 0.9 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  b.right = b.forward.cross(up).normalized();
  b.up = b.right.cross(b.forward);
  return b;
}

// A light placed relative to the camera: `azimuth` radians around z from the direction back
// towards the camera (positive: to the camera's right), `elevation` above the horizon.
Eigen::Vector3d cameraRelativeLight(const Camera& camera, double azimuth, double elevation) {
  const Basis b = cameraBasis(camera);
  Eigen::Vector3d back(-b.forward.x(), -b.forward.y(), 0);
  if (back.norm() < 1e-6)
    back = Eigen::Vector3d(-b.up.x(), -b.up.y(), 0);  // looking straight down or up
  back.normalize();
  const Eigen::Vector3d right =
      Eigen::Vector3d::UnitZ().cross(back);  // the camera's right, horizontal
  const Eigen::Vector3d horizontal = std::cos(azimuth) * back + std::sin(azimuth) * right;
  return (std::cos(elevation) * horizontal + std::sin(elevation) * Eigen::Vector3d::UnitZ())
      .normalized();
}

}  // namespace

Eigen::Matrix4d viewMatrix(const Camera& camera) {
  const Basis b = cameraBasis(camera);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = b.right.transpose();
  m.block<1, 3>(1, 0) = b.up.transpose();
  m.block<1, 3>(2, 0) = -b.forward.transpose();
  m.block<3, 1>(0, 3) = -m.block<3, 3>(0, 0) * camera.position;
  return m;
}

Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect, double near, double far) {
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (camera.projection == Camera::Projection::Perspective) {
    const double f = 1 / std::tan(0.5 * camera.fovYDegrees * kDegree);
    p(0, 0) = f / aspect;
    p(1, 1) = f;
    p(2, 2) = (far + near) / (near - far);
    p(2, 3) = 2 * far * near / (near - far);
    p(3, 2) = -1;
  } else {
    const double h = camera.orthoHeight, w = h * aspect;
    p(0, 0) = 2 / w;
    p(1, 1) = 2 / h;
    p(2, 2) = -2 / (far - near);
    p(2, 3) = -(far + near) / (far - near);
    p(3, 3) = 1;
  }
  return p;
}

Eigen::Vector2d projectToImage(const Camera& camera, int width, int height,
                               const Eigen::Vector3d& p_W) {
  const double aspect = static_cast<double>(width) / height;
  const Eigen::Vector4d clip =
      projectionMatrix(camera, aspect, 0.01, 100) * viewMatrix(camera) * p_W.homogeneous();
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  return {0.5 * (ndc.x() + 1) * width, 0.5 * (1 - ndc.y()) * height};
}

Eigen::Isometry3d cameraPose(const Camera& camera) {
  Eigen::Isometry3d X_EW = Eigen::Isometry3d::Identity();
  X_EW.matrix() = viewMatrix(camera);
  Eigen::Isometry3d X_EC = Eigen::Isometry3d::Identity();  // OpenCV's axes in OpenGL's eye frame
  X_EC.linear() = Eigen::Vector3d(1, -1, -1).asDiagonal();
  return X_EW.inverse() * X_EC;
}

Eigen::Matrix3d Intrinsics::matrix() const {
  Eigen::Matrix3d K;
  K << fx, 0, cx, 0, fy, cy, 0, 0, 1;
  return K;
}

Intrinsics intrinsics(const Camera& camera, int width, int height) {
  Intrinsics k;
  k.orthographic = camera.projection == Camera::Projection::Orthographic;
  // projectionMatrix maps the view's height (fovY, or orthoHeight) onto the image's height.
  const double f = k.orthographic ? height / camera.orthoHeight
                                  : 0.5 * height / std::tan(0.5 * camera.fovYDegrees * kDegree);
  k.fx = k.fy = f;
  k.cx = 0.5 * width - 0.5;
  k.cy = 0.5 * height - 0.5;
  return k;
}

std::optional<Eigen::Vector2d> projectToPixel(const Intrinsics& k, const Eigen::Vector3d& p_C) {
  if (k.orthographic) return Eigen::Vector2d(k.fx * p_C.x() + k.cx, k.fy * p_C.y() + k.cy);
  if (!(p_C.z() > 0)) return std::nullopt;
  return Eigen::Vector2d(k.fx * p_C.x() / p_C.z() + k.cx, k.fy * p_C.y() / p_C.z() + k.cy);
}

Eigen::Vector3d keyLightDirection(const Camera& camera) {
  return cameraRelativeLight(camera, -45 * kDegree, 50 * kDegree);
}

Eigen::Vector3d fillLightDirection(const Camera& camera) {
  return cameraRelativeLight(camera, 60 * kDegree, 15 * kDegree);
}

}  // namespace articula::geometry
