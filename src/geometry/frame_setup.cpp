#include "geometry/frame_setup.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "image/color.hpp"

namespace articula::geometry {

using image::linearToSrgb;
using image::toneMap;

namespace {

// A "nice" step (1, 2 or 5 times a power of ten) close to x.
double niceStep(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  const double m = x / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

}  // namespace

std::array<Eigen::Vector3d, 8> corners(const Bounds& b) {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i)
    c[static_cast<std::size_t>(i)] =
        Eigen::Vector3d((i & 1) ? b.max.x() : b.min.x(), (i & 2) ? b.max.y() : b.min.y(),
                        (i & 4) ? b.max.z() : b.min.z());
  return c;
}

Bounds transformedBounds(const Bounds& b_M, const Eigen::Affine3d& X_WM) {
  Bounds b_W;
  if (b_M.empty()) return b_W;
  for (const Eigen::Vector3d& c : corners(b_M)) b_W.extend(X_WM * c);
  return b_W;
}

FrameSetup setUpFrame(const Bounds& stage, const Camera& camera, const FrameOptions& options) {
  FrameSetup f;
  Bounds s = stage;
  if (s.empty()) {
    s.extend(Eigen::Vector3d(-0.5, -0.5, 0));
    s.extend(Eigen::Vector3d(0.5, 0.5, 1));
  }
  const double radius = std::max(0.5 * s.size().norm(), 1e-3);
  f.stageRadius = radius;

  // Ground: world z = 0 is the floor unless the figure reaches below it. A hair lower, so that
  // a box standing on z = 0 does not z-fight with it.
  f.ground =
      Eigen::Vector3d(s.center().x(), s.center().y(), std::min(0.0, s.min.z()) - 1e-4 * radius);
  f.groundFade = Eigen::Vector2d(1.6 * radius, 4.0 * radius);
  f.groundHalfSize = f.groundFade.y();
  f.gridFade = Eigen::Vector2d(1.0 * radius, 2.8 * radius);
  f.gridStep = niceStep(radius / 3);

  // Camera, with near and far planes around the stage and the ground.
  const Eigen::Matrix4d view = viewMatrix(camera);
  f.cameraPosition = camera.position;
  f.viewDirection = -view.block<1, 3>(2, 0).transpose();
  f.orthographic = camera.projection == Camera::Projection::Orthographic;
  double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
  auto depthOf = [&](const Eigen::Vector3d& p) { return -(view * p.homogeneous()).z(); };
  for (const Eigen::Vector3d& c : corners(s)) {
    nearest = std::min(nearest, depthOf(c));
    farthest = std::max(farthest, depthOf(c));
  }
  const double stageNearest = nearest;
  if (options.ground) {
    for (int i = 0; i < 4; ++i) {
      const Eigen::Vector3d c =
          f.ground + f.groundHalfSize * Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, 0);
      nearest = std::min(nearest, depthOf(c));
      farthest = std::max(farthest, depthOf(c));
    }
  }
  double near = 0, far = 0;
  if (f.orthographic) {
    near = nearest - 0.05 * radius;
    far = farthest + 0.05 * radius;
  } else {
    far = std::max(farthest * 1.02, 1e-3);
    near = std::max(0.3 * stageNearest, far * 1e-4);
  }
  f.nearDistance = near;
  f.farDistance = far;
  f.viewProjection = projectionMatrix(camera, options.aspect, near, far) * view;

  // Key light: orthographic shadow frustum fitted around the stage box, seen from the light.
  f.keyDirection = keyLightDirection(camera);
  f.fillDirection = fillLightDirection(camera);
  const Eigen::Vector3d zl = f.keyDirection;
  Eigen::Vector3d xl = Eigen::Vector3d::UnitZ().cross(zl);
  xl = xl.norm() > 1e-6 ? xl.normalized() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d yl = zl.cross(xl);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Eigen::Vector3d& c : corners(s)) {
    const Eigen::Vector3d l(xl.dot(c), yl.dot(c),
                            -zl.dot(c));  // x, y across the light, depth along it
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(l);
  }
  const double pad = 0.03 * radius;
  lo.head<2>() -= Eigen::Vector2d::Constant(pad);
  hi.head<2>() += Eigen::Vector2d::Constant(pad);
  lo.z() -= pad;
  hi.z() += pad;
  // Receivers beyond the far plane still compare correctly (the reference depth is clamped to
  // 1), but keep the ground under the stage inside for precision.
  for (const Eigen::Vector3d& c : corners(s))
    hi.z() = std::max(hi.z(), -zl.dot(Eigen::Vector3d(c.x(), c.y(), f.ground.z())) + pad);
  const Eigen::Vector3d extent = hi - lo;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.block<1, 3>(0, 0) = xl.transpose() / extent.x();
  T(0, 3) = -lo.x() / extent.x();
  T.block<1, 3>(1, 0) = yl.transpose() / extent.y();
  T(1, 3) = -lo.y() / extent.y();
  T.block<1, 3>(2, 0) = -zl.transpose() / extent.z();
  T(2, 3) = -lo.z() / extent.z();
  f.shadowTexture = T;
  Eigen::Matrix4d toClip = Eigen::Matrix4d::Identity();
  toClip.topLeftCorner<3, 3>() *= 2;
  toClip.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(-1);
  f.shadowClip = toClip * T;
  const double texel = std::max(extent.x(), extent.y()) / options.shadowMapSize;
  f.shadowNormalOffset = 1.5 * texel;

  // The shadow's footprint: the casters' box (or the stage's) pushed along the light onto the
  // ground, bounded by a rectangle aligned with the light's horizontal direction (that box is long
  // along it), padded by far more than the shadow filter's reach.
  const Bounds& casters = options.casters && !options.casters->empty() ? *options.casters : s;
  Eigen::Vector2d along(zl.x(), zl.y());
  along = along.norm() > 1e-6 ? along.normalized() : Eigen::Vector2d::UnitX();
  const Eigen::Vector2d across(-along.y(), along.x());
  Eigen::Vector2d flo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
                  fhi = -flo;
  const double lightZ = std::max(zl.z(), 0.05);  // a grazing light's shadow is long, not infinite
  for (const Eigen::Vector3d& c : corners(casters)) {
    for (const double height : {c.z() - f.ground.z(), 0.0}) {
      const Eigen::Vector2d q = c.head<2>() - zl.head<2>() * (height / lightZ);
      const Eigen::Vector2d uv(q.dot(along), q.dot(across));
      flo = flo.cwiseMin(uv);
      fhi = fhi.cwiseMax(uv);
    }
  }
  flo -= Eigen::Vector2d::Constant(2 * pad);
  fhi += Eigen::Vector2d::Constant(2 * pad);
  const Eigen::Vector3d a3(along.x(), along.y(), 0), b3(across.x(), across.y(), 0);
  f.footprintCorner = flo.x() * a3 + flo.y() * b3 + Eigen::Vector3d(0, 0, f.ground.z());
  f.footprintA = (fhi.x() - flo.x()) * a3;
  f.footprintB = (fhi.y() - flo.y()) * b3;

  // The bare ground: flat, matte, facing +z (see ground.frag).
  const auto nl = [](const Eigen::Vector3d& l) { return static_cast<float>(std::max(0.0, l.z())); };
  const GroundLighting& light = options.lighting;
  const Eigen::Vector3f shadowed = light.skyAmbient + nl(f.fillDirection) * light.fillRadiance;
  const Eigen::Vector3f lit = shadowed + nl(f.keyDirection) * light.keyRadiance;
  const auto display = [](const Eigen::Vector3f& radiance) {
    return Eigen::Vector3f(radiance.unaryExpr([](float c) { return linearToSrgb(toneMap(c)); }));
  };
  f.groundLit = display(lit.cwiseProduct(light.groundAlbedo));
  f.groundShadowed = display(shadowed.cwiseProduct(light.groundAlbedo));
  f.lineLit = display(lit.cwiseProduct(light.gridLineAlbedo));
  f.lineShadowed = display(shadowed.cwiseProduct(light.gridLineAlbedo));
  return f;
}

}  // namespace articula::geometry
