#include "pipeline/sequence.hpp"

#include "pipeline/stage.hpp"

namespace articula::pipeline {

int renderSequence(const scene::Scene& scene, render::Renderer& renderer, const CameraRig& rig,
                   const std::vector<std::size_t>& cameras, const std::vector<int>& frames, Encoder& encoder,
                   const std::function<int()>& stop, const std::optional<Still>& still) {
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  for (const int f : frames) {
    if (const int signal = stop(); signal != 0) return signal;
    const double t = still ? still->time : scene.frameTime(f);
    poseAt(scene, t, q, X_WL);
    if (still && still->q) {
      poseWithJoints(scene, t, *still->q, X_WL);
      q = *still->q;
      kinematics::applyMimics(scene.figure, q);
    }
    for (std::size_t view = 0; view < cameras.size(); ++view) {
      RenderedFrame frame = encoder.takeSpare();  // a written frame's storage: no page faults
      frame.frame = f;
      frame.time = t;
      frame.view = view;
      frame.q = q;
      frame.X_WL = X_WL;
      frame.camera = rig.at(cameras[view], t, X_WL);
      renderer.draw(frame.X_WL, frame.camera, frame.images);
      encoder.push(std::move(frame));
    }
  }
  return 0;
}

}  // namespace articula::pipeline
