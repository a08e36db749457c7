#pragma once
// The frame loop of `articula render`, shared with bench/render_stages.cpp so that the benchmark
// times exactly what the command does: each frame posed and drawn on this thread (the one that
// owns the GL context), then queued on the encoder's worker threads.
#include <functional>
#include <vector>

#include "pipeline/encoder.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::pipeline {

// Renders `frames` in order (every pass of the renderer's settings) into the encoder, which writes
// each frame's files. Before each frame it asks stop(); a non-zero answer (a signal number) ends
// the loop and is returned, else 0. Frames already queued are not waited for: call
// encoder.finish().
int renderSequence(const scene::Scene& scene, render::Renderer& renderer,
                   const geometry::Camera& camera, const std::vector<int>& frames, Encoder& encoder,
                   const std::function<int()>& stop);

}  // namespace articula::pipeline
