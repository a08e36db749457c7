#pragma once
// The camera: where it is, what it looks at, how it projects. World is Z-up, metres.
#include <Eigen/Geometry>
#include <optional>

namespace articula::geometry {

struct Camera {
  enum class Projection { Perspective, Orthographic } projection = Projection::Perspective;
  Eigen::Vector3d position{3, -3, 2};
  Eigen::Vector3d target{0, 0, 0.5};
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // need not be orthogonal to the view direction
  double fovYDegrees = 40;                        // perspective: full vertical field of view
  double orthoHeight = 2;                         // orthographic: world height of the view, metres
};

// World-to-eye transform (OpenGL eye space: x right, y up, looking down -z). If `up` is parallel to
// the view direction, +y (or +x when looking along y) stands in for it.
Eigen::Matrix4d viewMatrix(const Camera& camera);

// Eye-to-clip projection (OpenGL conventions, depth -1..1) for the given aspect = width / height
// and the distances of the near and far planes, metres (orthographic: near may be negative).
Eigen::Matrix4d projectionMatrix(const Camera& camera, double aspect, double near, double far);

// Where the world point p_W lands in a width x height image: pixel coordinates with x to the
// right and y downwards (image rows top-down), pixel (i, j) covering [i, i+1) x [j, j+1).
Eigen::Vector2d projectToImage(const Camera& camera, int width, int height,
                               const Eigen::Vector3d& p_W);

// The camera frame C in OpenCV's convention, the one the render's sidecars use: origin at the
// camera's position, x to the right of the image, y down it, z forward along the view direction.
// X_WC is that frame in the world (camera to world); OpenGL's eye frame has y and z reversed.
Eigen::Isometry3d cameraPose(const Camera& camera);

// The pinhole intrinsics of a width x height image of the camera, OpenCV's convention: a point
// p_C = (x, y, z) in the camera frame C lands at pixel coordinates u = fx x / z + cx,
// v = fy y / z + cy (orthographic: u = fx x + cx, v = fy y + cy, fx and fy in pixels per metre),
// where pixel (i, j)'s centre is at (i, j): the image spans [-0.5, width - 0.5] x
// [-0.5, height - 0.5], so the centre of the view is at ((width - 1) / 2, (height - 1) / 2).
// Pixels are square (fx = fy).
struct Intrinsics {
  bool orthographic = false;
  double fx = 1, fy = 1, cx = 0, cy = 0;
  // K = [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]
  Eigen::Matrix3d matrix() const;
};
Intrinsics intrinsics(const Camera& camera, int width, int height);

// Where p_C (camera frame C, metres) lands, in the pixel coordinates of Intrinsics; nothing for a
// point on or behind the camera's plane (z <= 0) of a perspective camera.
std::optional<Eigen::Vector2d> projectToPixel(const Intrinsics& k, const Eigen::Vector3d& p_C);

// The lights follow the camera, so every view is lit the same way: the key light comes from over
// the viewer's left shoulder (45 degrees left of the camera's direction, 50 degrees up), the fill
// from the right and low. Unit vectors in world, pointing from the scene towards the light.
Eigen::Vector3d keyLightDirection(const Camera& camera);
Eigen::Vector3d fillLightDirection(const Camera& camera);

}  // namespace articula::geometry
