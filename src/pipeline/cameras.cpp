#include "pipeline/cameras.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "geometry/frame_setup.hpp"

namespace articula::pipeline {
namespace {

using scene::CameraSpec;
using scene::CameraValue;

constexpr double kDegree = std::numbers::pi / 180.0;

// The unit vector from an orbit's target to its camera: azimuth from +x towards +y about z,
// elevation above the xy plane.
Eigen::Vector3d orbitDirection(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

// The least distance from target, looking along `view`, at which every point of `points` lies
// inside the field of view of `lens` with the automatic camera's margin.
double distanceToFit(std::span<const Eigen::Vector3d> points, const Eigen::Vector3d& target, const Eigen::Vector3d& view,
                     const geometry::Camera& lens, double aspect) {
  constexpr double kMargin = 0.08;
  const Eigen::Vector3d d = view.normalized();
  const Eigen::Vector3d r = d.cross(Eigen::Vector3d::UnitZ()).normalized();
  const Eigen::Vector3d u = r.cross(d);
  const double ky = std::tan(lens.fovYDegrees * kDegree / 2) * (1 - 2 * kMargin);
  const double kx = ky * aspect;
  double s = 1e-3;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d v = p - target;
    const double z = v.dot(d);
    s = std::max({s, std::abs(v.dot(r)) / kx - z, std::abs(v.dot(u)) / ky - z});
  }
  return s;
}

// A camera whose up is `up` turned by roll about its view direction.
void applyRoll(geometry::Camera& camera, double roll) {
  if (roll == 0) return;
  const Eigen::Vector3d forward = (camera.target - camera.position).normalized();
  camera.up = Eigen::AngleAxisd(roll, forward) * camera.up;
}

}  // namespace

CameraRig::CameraRig(const scene::Scene& scene, const Stage& stage, int width, int height, CameraOverrides overrides)
    : cameras_(scene.cameras), overrides_(std::move(overrides)) {
  const double aspect = static_cast<double>(width) / static_cast<double>(height);
  const std::array<Eigen::Vector3d, 8> corners = geometry::corners(stage.bounds);
  for (const CameraSpec& c : cameras_) {
    geometry::Camera automatic = geometry::frameBounds(stage.bounds, aspect, c.view.fovYDegrees);
    automatic.orthoHeight = 1.15 * std::max(stage.bounds.size().norm(), 1e-3);
    automatic_.push_back(automatic);
    // An orbit without a distance: the least at which the clip fits at every azimuth of the orbit
    // (sampled each degree; the elevation as at the start), so the distance never pumps.
    double distance = 0;
    if (c.kind == CameraSpec::Kind::Orbit && !c.orbitDistance) {
      const Eigen::Vector3d target = c.orbitTarget.value_or(automatic.target);
      for (int a = 0; a < 360; ++a) {
        const Eigen::Vector3d away = orbitDirection(a * kDegree, c.elevation);
        distance = std::max(distance, distanceToFit(corners, target, -away, c.view, aspect));
      }
    }
    orbitDistance_.push_back(distance);
  }
}

geometry::Camera CameraRig::at(std::size_t index, double t, std::span<const Eigen::Isometry3d> X_WL) const {
  const CameraSpec& spec = cameras_[index];
  const geometry::Camera& automatic = automatic_[index];
  std::array<double, scene::kCameraValueCount> v{};
  auto value = [&](CameraValue which) -> double& { return v[static_cast<std::size_t>(which)]; };
  for (int i = 0; i < 3; ++i) {
    v[static_cast<std::size_t>(CameraValue::PositionX) + static_cast<std::size_t>(i)] = spec.view.position[i];
    v[static_cast<std::size_t>(CameraValue::TargetX) + static_cast<std::size_t>(i)] =
        (spec.kind == CameraSpec::Kind::Orbit ? spec.orbitTarget.value_or(automatic.target) : spec.view.target)[i];
  }
  value(CameraValue::Fov) = spec.view.fovYDegrees * kDegree;
  value(CameraValue::Roll) = spec.roll;
  value(CameraValue::Azimuth) = spec.azimuth;
  value(CameraValue::Elevation) = spec.elevation;
  value(CameraValue::Distance) = spec.orbitDistance.value_or(orbitDistance_[index]);
  spec.keys.sampleRange(t, 0, v);

  geometry::Camera camera = spec.view;
  camera.fovYDegrees = value(CameraValue::Fov) / kDegree;
  const Eigen::Vector3d target(value(CameraValue::TargetX), value(CameraValue::TargetY), value(CameraValue::TargetZ));
  switch (spec.kind) {
    case CameraSpec::Kind::Automatic:
      camera.position = automatic.position;
      camera.target = automatic.target;
      camera.up = automatic.up;
      if (spec.view.projection == geometry::Camera::Projection::Orthographic) camera.orthoHeight = automatic.orthoHeight;
      break;
    case CameraSpec::Kind::Fixed:
      camera.position = {value(CameraValue::PositionX), value(CameraValue::PositionY), value(CameraValue::PositionZ)};
      camera.target = target;
      break;
    case CameraSpec::Kind::Orbit:
      camera.target = target;
      camera.position =
          target + value(CameraValue::Distance) * orbitDirection(value(CameraValue::Azimuth), value(CameraValue::Elevation));
      camera.up = Eigen::Vector3d::UnitZ();
      if (spec.view.projection == geometry::Camera::Projection::Orthographic) camera.orthoHeight = automatic.orthoHeight;
      break;
    case CameraSpec::Kind::Link: {
      // The camera frame C (OpenCV: x right, y down, z forward) on its link.
      const Eigen::Isometry3d X_WC = X_WL[static_cast<std::size_t>(spec.link)] * spec.X_LC;
      camera.position = X_WC.translation();
      camera.target = camera.position + X_WC.linear().col(2);
      camera.up = -X_WC.linear().col(1);
      break;
    }
  }
  applyRoll(camera, value(CameraValue::Roll));
  if (overrides_.position) camera.position = *overrides_.position;
  if (overrides_.target) camera.target = *overrides_.target;
  if (overrides_.fovDegrees) camera.fovYDegrees = *overrides_.fovDegrees;
  return camera;
}

}  // namespace articula::pipeline
