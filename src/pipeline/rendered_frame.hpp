#pragma once
// What the render thread hands the encoder for one frame: its passes and everything a sidecar
// says about it, so that the files can be written on worker threads.
#include <Eigen/Geometry>
#include <vector>

#include "geometry/camera.hpp"
#include "render/renderer.hpp"

namespace articula::pipeline {

struct RenderedFrame {
  int frame = 0;
  double time = 0;              // seconds
  render::FrameImages images;   // the passes of the render's settings
  std::vector<double> q;        // joint variables, radians and metres (Figure's joint order)
  std::vector<Eigen::Isometry3d> X_WL;  // each link's pose in the world
  geometry::Camera camera;
  std::size_t view = 0;  // which of the render's cameras drew it (an index of its camera list)
};

}  // namespace articula::pipeline
