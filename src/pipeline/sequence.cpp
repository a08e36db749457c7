#include "pipeline/sequence.hpp"

#include "pipeline/stage.hpp"

namespace articula::pipeline {
namespace {

// The loop itself, whichever encoder takes the frames: spare() gives storage to draw into,
// push(f, image) queues the drawn frame.
template <class Spare, class Push>
int renderLoop(const scene::Scene& scene, render::Renderer& renderer, const geometry::Camera& camera,
               const std::vector<int>& frames, Spare spare, Push push, const std::function<int()>& stop) {
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  for (const int f : frames) {
    if (const int signal = stop(); signal != 0) return signal;
    poseAt(scene, scene.frameTime(f), q, X_WL);
    image::Image frame = spare();  // a written frame's storage: no page faults
    renderer.draw(X_WL, camera, frame);
    push(f, std::move(frame));
  }
  return 0;
}

}  // namespace

int renderSequence(const scene::Scene& scene, render::Renderer& renderer,
                   const geometry::Camera& camera, const std::vector<int>& frames,
                   const std::function<std::filesystem::path(int)>& pathOf, Encoder& encoder,
                   const std::function<int()>& stop) {
  return renderLoop(
      scene, renderer, camera, frames, [&] { return encoder.takeSpare(); },
      [&](int f, image::Image image) { encoder.push(f, std::move(image), pathOf(f)); }, stop);
}

int renderSequence(const scene::Scene& scene, render::Renderer& renderer,
                   const geometry::Camera& camera, const std::vector<int>& frames, StreamEncoder& encoder,
                   const std::function<int()>& stop) {
  return renderLoop(
      scene, renderer, camera, frames, [&] { return encoder.takeSpare(); },
      [&](int f, image::Image image) { encoder.push(f, std::move(image)); }, stop);
}

}  // namespace articula::pipeline
