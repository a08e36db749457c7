#include "pipeline/cameras.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "geometry/framing.hpp"

namespace articula::pipeline {
namespace {

using scene::CameraSpec;
using scene::CameraValue;

constexpr double kDegree = std::numbers::pi / 180.0;

// A time this close below a shot's start (seconds) is in that shot, as Stage counts frames.
constexpr double kShotTimeTolerance = 1e-9;

// The unit vector from an orbit's target to its camera: azimuth from +x towards +y about z,
// elevation above the xy plane.
Eigen::Vector3d orbitDirection(double azimuth, double elevation) {
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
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
  // A follow camera is carried at the root's mean height over the clip (over the frames
  // Stage::bounds samples), so a walker's bob stays in the picture instead of shaking the ground.
  double rootHeight = 0;
  if (std::any_of(cameras_.begin(), cameras_.end(), [](const CameraSpec& c) { return c.follow; })) {
    std::vector<double> q(static_cast<std::size_t>(scene.figure.dof()));
    Eigen::Isometry3d X_WR;
    const int frames = scene.frameCount();
    const int sampled = std::min(frames, kBoundsFrames);  // every frame of a clip that short
    for (int i = 0; i < sampled; ++i) {
      scene.sample(scene.frameTime(spreadFrame(i, sampled, frames)), q, X_WR);
      rootHeight += X_WR.translation().z() / sampled;
    }
  }
  const auto frame = [&](const CameraSpec& c, std::span<const Eigen::Vector3d> points) {
    geometry::Camera framed = geometry::frameView(points, c.view, geometry::kAutomaticAzimuthDegrees,
                                                  geometry::kAutomaticElevationDegrees, aspect);
    if (c.follow) {
      framed.position.z() += rootHeight;
      framed.target.z() += rootHeight;
    }
    return framed;
  };
  for (const Stage::Shot& shot : stage.shots) shotStarts_.push_back(shot.start);
  for (const CameraSpec& c : cameras_) {
    const geometry::Camera automatic = frame(c, c.follow ? stage.rootRelativeFramingPoints : stage.framingPoints);
    automatic_.push_back(automatic);
    // The automatic kind frames each shot on its own (one shot: the clip's framing).
    std::vector<geometry::Camera> shots;
    if (c.kind == CameraSpec::Kind::Automatic && stage.shots.size() > 1)
      for (std::size_t i = 0; i < stage.shots.size(); ++i)
        shots.push_back(frame(c, c.follow ? stage.shotRootRelativePoints(i) : stage.shotPoints(i)));
    else
      shots.push_back(automatic);
    shotFraming_.push_back(std::move(shots));
    // An orbit without a distance: the least at which the clip fits at every azimuth of the orbit
    // (each 5 degrees) and at each elevation it takes (sampled over the clip), so the distance
    // never pumps.
    double distance = 0;
    if (c.kind == CameraSpec::Kind::Orbit && !c.orbitDistance) {
      const Eigen::Vector3d target = c.orbitTarget.value_or(automatic.target);
      std::vector<double> elevations{c.elevation};
      if (c.keyed(CameraValue::Elevation)) {
        std::array<double, scene::kCameraValueCount> v{};
        for (int i = 0; i <= 20; ++i) {
          c.keys.sampleRange(scene.timing.duration * i / 20.0, 0, v);
          elevations.push_back(v[static_cast<std::size_t>(CameraValue::Elevation)]);
        }
      }
      geometry::Camera lens = c.view;
      lens.up = Eigen::Vector3d::UnitZ();
      for (const double elevation : elevations)
        for (int a = 0; a < 360; a += 5)
          distance = std::max(distance, geometry::distanceToFit(stage.framingPoints, target,
                                                                -orbitDirection(a * kDegree, elevation), lens, aspect));
    }
    orbitDistance_.push_back(distance);
  }
}

geometry::Camera CameraRig::at(std::size_t index, double t, std::span<const Eigen::Isometry3d> X_WL) const {
  const CameraSpec& spec = cameras_[index];
  const geometry::Camera& automatic = automatic_[index];
  const auto shot = static_cast<std::size_t>(
      std::max<std::ptrdiff_t>(0, std::upper_bound(shotStarts_.begin(), shotStarts_.end(), t + kShotTimeTolerance) -
                                      shotStarts_.begin() - 1));
  const std::vector<geometry::Camera>& shots = shotFraming_[index];
  const geometry::Camera& framed = shots[std::min(shot, shots.size() - 1)];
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
      camera.position = framed.position;
      camera.target = framed.target;
      camera.up = framed.up;
      if (spec.follow) {  // carried with the root's horizontal position (X_WL[0] is the root's pose)
        if (X_WL.empty()) throw std::invalid_argument("CameraRig::at: a follow camera needs the frame's link poses");
        const Eigen::Vector3d root(X_WL[0].translation().x(), X_WL[0].translation().y(), 0);
        camera.position += root;
        camera.target += root;
      }
      if (spec.view.projection == geometry::Camera::Projection::Orthographic) camera.orthoHeight = framed.orthoHeight;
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
