#pragma once
// The frame loop of `articula render`, shared with bench/render_stages.cpp so that the benchmark
// times exactly what the command does: each frame posed once and drawn from each camera on this
// thread (the one that owns the GL context), then queued on the encoder's worker threads.
#include <functional>
#include <optional>
#include <vector>

#include "pipeline/cameras.hpp"
#include "pipeline/encoder.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// A still (`render --time T --joints ...`): the time its one frame shows, and joint values that
// replace the animation's (radians, metres; a mimic's entry is ignored, it follows its source).
struct Still {
  double time = 0;
  std::optional<std::vector<double>> q;
};

// Renders `frames` in order (every pass of the renderer's settings), each from every camera in
// `cameras` (indices of the rig; RenderedFrame::view is the position in this list), into the
// encoder, which writes each frame's files. Before each frame it asks stop(); a non-zero answer (a
// signal number) ends the loop and is returned, else 0. Frames already queued are not waited for:
// call encoder.finish(). With a still, each frame shows the still's time and joints.
int renderSequence(const scene::Scene& scene, render::Renderer& renderer, const CameraRig& rig,
                   const std::vector<std::size_t>& cameras, const std::vector<int>& frames, Encoder& encoder,
                   const std::function<int()>& stop, const std::optional<Still>& still = std::nullopt);

}  // namespace articula::pipeline
