#pragma once
// Writes every file of a rendered frame (pipeline/outputs.hpp names them): the sidecar, the
// depth, ids and normals passes and the colour frame, each encoded and written to a temporary
// name, then renamed, in that order, on the encoder's worker threads.
#include <mutex>
#include <string>

#include "io/png.hpp"
#include "pipeline/outputs.hpp"
#include "pipeline/rendered_frame.hpp"
#include "pipeline/sidecar.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// The tEXt keyword (and EXR attribute) naming the pass an image holds: "depth", "ids", "normals".
inline constexpr const char* kPassKeyword = "articula_pass";
// The tEXt keywords (and EXR attributes) of a depth image: "planar", and the metres per unit.
inline constexpr const char* kDepthKindKeyword = "depth_kind";
inline constexpr const char* kDepthScaleKeyword = "depth_metres_per_unit";

// Frames whose depth did not fit in 16 bits at the render's scale.
struct DepthSaturation {
  int frames = 0;       // frames with a saturated pixel
  double maxDepth = 0;  // metres, the largest depth in those frames
};

class FrameWriter {
 public:
  // png: the options of every PNG (level, filter; alpha for colour); their text is replaced by
  // the stamp (pipeline/render_stamp.hpp) and what the image holds. width and height: the
  // render's image size. camera: the camera's name, for the sidecar.
  FrameWriter(const scene::Scene& scene, FrameOutputs outputs, io::PngOptions png, std::string stamp, int width,
              int height, std::string camera = "default");

  const FrameOutputs& outputs() const { return outputs_; }
  const std::string& stamp() const { return stamp_; }

  // Writes the files of frame.frame from frame; may run on several threads at once. Throws
  // EnvironmentError as io::writePng (a full disk, an unwritable folder).
  void write(const RenderedFrame& frame);

  // The frames written so far whose depth saturated (16-bit PNG only).
  DepthSaturation saturation() const;

 private:
  FrameOutputs outputs_;
  Sidecar sidecar_;
  io::PngOptions color_, depth_, ids_, normals_;
  std::string stamp_;
  mutable std::mutex mutex_;
  DepthSaturation saturation_;
};

// The one warning a render gives when its depth saturated: the largest depth, the scale and what
// --depth-scale would hold it, e.g. "depth up to 9.82 m does not fit the 16-bit depth PNGs at
// --depth-scale 0.0001 (at most 6.5535 m): 3 frames have pixels saturated at 65535; --depth-scale
// 0.00015 would hold it".
std::string depthSaturationWarning(const DepthSaturation& saturation, double depthScale);

}  // namespace articula::pipeline
