#pragma once
// Where each of a scene's cameras is at a time: the one place that turns scene::CameraSpec (and
// the command line's overrides) into a geometry::Camera. A pure function of the scene, the stage
// (the figure's framing over the clip), the image's shape, the time and the frame's link poses, so
// any frame's camera comes out the same whichever frames a run renders.
#include <Eigen/Geometry>
#include <optional>
#include <span>
#include <vector>

#include "geometry/camera.hpp"
#include "pipeline/stage.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// `render`'s --camera-position, --camera-target and --fov: they replace what the scene's camera
// says, at every frame (metres, degrees).
struct CameraOverrides {
  std::optional<Eigen::Vector3d> position, target;
  std::optional<double> fovDegrees;
};

class CameraRig {
 public:
  // Frames the figure once for the automatic kinds: the whole clip, so no camera jitters, or for
  // the automatic kind each of the clip's shots (Stage::shots: a joint sweep's joints).
  CameraRig(const scene::Scene& scene, const Stage& stage, int width, int height, CameraOverrides overrides = {});

  std::size_t size() const { return cameras_.size(); }
  const scene::CameraSpec& spec(std::size_t camera) const { return cameras_[camera]; }
  // Camera `camera` (an index of scene.cameras) at time t, the links posed at X_WL (the root is
  // X_WL[0]; a link camera rides on its link, a follow camera with the root: both need X_WL, the
  // other kinds take an empty span).
  geometry::Camera at(std::size_t camera, double t, std::span<const Eigen::Isometry3d> X_WL) const;

 private:
  std::vector<scene::CameraSpec> cameras_;
  CameraOverrides overrides_;
  // Per camera: the whole clip framed from the three-quarter view with the camera's lens, and the
  // orbit's distance when the scene gives none.
  std::vector<geometry::Camera> automatic_;
  std::vector<double> orbitDistance_;
  // Stage::shots' starts, and per camera its framing in each (the automatic kind; the others hold
  // one, the clip's).
  std::vector<double> shotStarts_;
  std::vector<std::vector<geometry::Camera>> shotFraming_;
};

}  // namespace articula::pipeline
