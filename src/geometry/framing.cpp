#include "geometry/framing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

namespace articula::geometry {
namespace {

constexpr double kDegree = std::numbers::pi / 180;
constexpr int kSupportDirections = 64;

std::array<Eigen::Vector3d, kSupportDirections> supportDirections() {
  std::array<Eigen::Vector3d, kSupportDirections> d;
  const double turn = std::numbers::pi * (3 - std::sqrt(5.0));  // the golden angle
  for (int i = 0; i < kSupportDirections; ++i) {
    const double z = 1 - (2 * i + 1) / static_cast<double>(kSupportDirections);
    const double r = std::sqrt(1 - z * z);
    d[static_cast<std::size_t>(i)] = Eigen::Vector3d(r * std::cos(i * turn), r * std::sin(i * turn), z);
  }
  return d;
}

// The points in a camera's axes: x to the right, y up the image, z forward (depth), relative to
// `origin`. The rows come from viewMatrix, so the framing and the projection agree on the basis.
struct ViewPoints {
  std::vector<Eigen::Vector3d> p;  // (x, y, z) per point
  Eigen::Vector3d right, up, forward;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
};

ViewPoints inView(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& origin,
                  const Eigen::Vector3d& forward, const Eigen::Vector3d& up) {
  Camera looking;
  looking.position = origin - forward;
  looking.target = origin;
  looking.up = up;
  const Eigen::Matrix4d view = viewMatrix(looking);
  ViewPoints v;
  v.right = view.block<1, 3>(0, 0).transpose();
  v.up = view.block<1, 3>(1, 0).transpose();
  v.forward = -view.block<1, 3>(2, 0).transpose();
  v.p.reserve(points.size());
  for (const Eigen::Vector3d& point : points) {
    const Eigen::Vector3d d = point - origin;
    v.p.emplace_back(d.dot(v.right), d.dot(v.up), d.dot(v.forward));
    v.lo = v.lo.cwiseMin(v.p.back());
    v.hi = v.hi.cwiseMax(v.p.back());
  }
  return v;
}

// How far in front of the camera the nearest point must stay: a camera inside the set, or at one
// of its points, frames nothing.
double clearance(const ViewPoints& v) { return std::max(1e-3, 0.1 * (v.hi - v.lo).norm()); }

// The tangents of the half-angles inside which the points must project: the field of view less
// the margin on each side, across (x) and up (y) the image.
Eigen::Vector2d halfAngles(const Camera& lens, double aspect) {
  const double ky = std::tan(0.5 * lens.fovYDegrees * kDegree) * (1 - 2 * kFramingMargin);
  return {aspect * ky, ky};
}

// The offset a along axis (0: x, 1: y) of a camera at depth -s that centres the points: their
// extreme projections (x - a) / (z + s) equally far from the middle. That sum is strictly
// decreasing in a, so bisection over [lo, hi] (inside which every point is in view) finds it.
double centred(const ViewPoints& v, int axis, double s, double lo, double hi) {
  const auto balance = [&](double a) {
    double most = -std::numeric_limits<double>::infinity(), least = -most;
    for (const Eigen::Vector3d& p : v.p) {
      const double t = (p[axis] - a) / (p.z() + s);
      most = std::max(most, t);
      least = std::min(least, t);
    }
    return most + least;
  };
  for (int i = 0; i < 60 && lo < hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (balance(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

std::vector<Eigen::Vector3d> supportPoints(const Mesh& mesh) {
  // In float, all 64 directions at once per vertex (vectorised): a mesh of a robot's link has tens
  // of thousands of vertices, and which one is farthest does not need double precision.
  using Heights = Eigen::Array<float, kSupportDirections, 1>;
  static const Eigen::Matrix<float, kSupportDirections, 3> directions = [] {
    Eigen::Matrix<float, kSupportDirections, 3> d;
    const std::array<Eigen::Vector3d, kSupportDirections> unit = supportDirections();
    for (int i = 0; i < kSupportDirections; ++i) d.row(i) = unit[static_cast<std::size_t>(i)].cast<float>().transpose();
    return d;
  }();
  Heights best = Heights::Constant(-std::numeric_limits<float>::infinity());
  Eigen::Array<int, kSupportDirections, 1> part = decltype(part)::Constant(-1), vertex = part;
  for (std::size_t m = 0; m < mesh.parts.size(); ++m) {
    const std::vector<Eigen::Vector3f>& positions = mesh.parts[m].positions;
    for (std::size_t v = 0; v < positions.size(); ++v) {
      const Heights h = (directions * positions[v]).array();
      const Eigen::Array<bool, kSupportDirections, 1> farther = h > best;
      if (!farther.any()) continue;
      best = farther.select(h, best);
      part = farther.select(static_cast<int>(m), part);
      vertex = farther.select(static_cast<int>(v), vertex);
    }
  }
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < kSupportDirections; ++i) {
    if (part[i] < 0) continue;  // no vertex (or none with a finite height)
    const Eigen::Vector3d p =
        mesh.parts[static_cast<std::size_t>(part[i])].positions[static_cast<std::size_t>(vertex[i])].cast<double>();
    if (std::find(points.begin(), points.end(), p) == points.end()) points.push_back(p);
  }
  return points;
}

Camera frameView(std::span<const Eigen::Vector3d> points, const Camera& lens, double azimuthDegrees,
                 double elevationDegrees, double aspect) {
  Camera camera;
  camera.projection = lens.projection;
  camera.fovYDegrees = lens.fovYDegrees;
  if (points.empty()) return camera;
  const double azimuth = azimuthDegrees * kDegree, elevation = elevationDegrees * kDegree;
  const Eigen::Vector3d back(std::cos(elevation) * std::cos(azimuth),
                             std::cos(elevation) * std::sin(azimuth), std::sin(elevation));
  const ViewPoints v = inView(points, Eigen::Vector3d::Zero(), -back, Eigen::Vector3d::UnitZ());
  double a = 0, b = 0, s = 0;  // the camera at a right + b up - s forward
  if (lens.projection == Camera::Projection::Orthographic) {
    a = 0.5 * (v.lo.x() + v.hi.x());
    b = 0.5 * (v.lo.y() + v.hi.y());
    const double width = v.hi.x() - v.lo.x(), height = v.hi.y() - v.lo.y();
    camera.orthoHeight = std::max(std::max(height, width / aspect) / (1 - 2 * kFramingMargin), 1e-3);
    s = -v.lo.z() + std::max(clearance(v), camera.orthoHeight);
  } else {
    // Point i is inside iff |x_i - a| <= kx (z_i + s) and |y_i - b| <= ky (z_i + s), so
    // max(x - kx z) - kx s <= a <= min(x + kx z) + kx s: the least s closes that interval in
    // the tighter dimension.
    const Eigen::Vector2d k = halfAngles(lens, aspect);
    Eigen::Vector2d low = Eigen::Vector2d::Constant(-std::numeric_limits<double>::infinity());
    Eigen::Vector2d high = -low;
    for (const Eigen::Vector3d& p : v.p) {
      for (int axis = 0; axis < 2; ++axis) {
        low[axis] = std::max(low[axis], p[axis] - k[axis] * p.z());
        high[axis] = std::min(high[axis], p[axis] + k[axis] * p.z());
      }
    }
    s = std::max({(low.x() - high.x()) / (2 * k.x()), (low.y() - high.y()) / (2 * k.y()),
                  clearance(v) - v.lo.z()});
    a = centred(v, 0, s, low.x() - k.x() * s, high.x() + k.x() * s);
    b = centred(v, 1, s, low.y() - k.y() * s, high.y() + k.y() * s);
  }
  const Eigen::Vector3d across = a * v.right + b * v.up;
  camera.position = across - s * v.forward;
  camera.target = across + 0.5 * (v.lo.z() + v.hi.z()) * v.forward;
  camera.up = Eigen::Vector3d::UnitZ();
  return camera;
}

double distanceToFit(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& target,
                     const Eigen::Vector3d& viewDirection, const Camera& lens, double aspect) {
  if (points.empty()) {
    const Camera fallback;
    return (fallback.target - fallback.position).norm();
  }
  const ViewPoints v = inView(points, target, viewDirection.normalized(), lens.up);
  double distance = clearance(v) - v.lo.z();
  if (lens.projection == Camera::Projection::Perspective) {
    const Eigen::Vector2d k = halfAngles(lens, aspect);
    for (const Eigen::Vector3d& p : v.p)
      distance = std::max({distance, std::abs(p.x()) / k.x() - p.z(), std::abs(p.y()) / k.y() - p.z()});
  }
  return std::max(distance, 1e-3);
}

}  // namespace articula::geometry
