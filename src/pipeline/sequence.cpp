#include "pipeline/sequence.hpp"

#include "pipeline/stage.hpp"

namespace articula::pipeline {

int renderSequence(const scene::Scene& scene, render::Renderer& renderer,
                   const geometry::Camera& camera, const std::vector<int>& frames, Encoder& encoder,
                   const std::function<int()>& stop) {
  for (const int f : frames) {
    if (const int signal = stop(); signal != 0) return signal;
    RenderedFrame frame = encoder.takeSpare();  // a written frame's storage: no page faults
    frame.frame = f;
    frame.time = scene.frameTime(f);
    frame.camera = camera;
    poseAt(scene, frame.time, frame.q, frame.X_WL);
    renderer.draw(frame.X_WL, camera, frame.images);
    encoder.push(std::move(frame));
  }
  return 0;
}

}  // namespace articula::pipeline
