#include "pipeline/sequence.hpp"

#include "pipeline/stage.hpp"

namespace articula::pipeline {

int renderSequence(const scene::Scene& scene, render::Renderer& renderer,
                   const geometry::Camera& camera, const std::vector<int>& frames,
                   const std::function<std::filesystem::path(int)>& pathOf, Encoder& encoder,
                   const std::function<int()>& stop) {
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  for (const int f : frames) {
    if (const int signal = stop(); signal != 0) return signal;
    poseAt(scene, scene.frameTime(f), q, X_WL);
    image::Image frame = encoder.takeSpare();  // a written frame's storage: no page faults
    renderer.draw(X_WL, camera, frame);
    encoder.push(f, std::move(frame), pathOf(f));
  }
  return 0;
}

}  // namespace articula::pipeline
