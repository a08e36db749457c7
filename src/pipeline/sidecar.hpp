#pragma once
// The per-frame sidecar (`--sidecar`): one JSON file beside each frame with what a frame's pixels
// are of: the frame number and time, the image size, the camera's intrinsics K and pose, every
// link's pose in the world and in the camera frame, where its origin lands in the image and the
// box it covers in the ids pass, the joint values, and what the passes' files hold. One file per
// frame, not one per clip, because any frame may be rendered alone, in any order, on any shard.
// docs/cli.md, "Depth, ids, normals and sidecars", documents every field.
#include <string>
#include <vector>

#include "pipeline/outputs.hpp"
#include "pipeline/rendered_frame.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

class Sidecar {
 public:
  // What is the same in every frame's sidecar: the scene's link and joint names and units, the
  // files' names and settings, the image size, the render's stamp and the camera's name (the
  // scene's, scene::CameraSpec::name).
  Sidecar(const scene::Scene& scene, const FrameOutputs& outputs, int width, int height, std::string stamp,
          std::string camera = "default");

  // One frame's sidecar, JSON text ending in a newline. The link boxes are measured on
  // frame.images.ids when the ids pass is on.
  std::string json(const RenderedFrame& frame) const;

 private:
  struct Joint {
    std::string name, unit;
  };
  std::vector<std::string> links_;
  std::vector<Joint> joints_;
  FrameOutputs outputs_;
  int width_, height_;
  std::string stamp_;
  std::string camera_;
};

}  // namespace articula::pipeline
