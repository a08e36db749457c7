// libFuzzer target: any bytes as a scene file. The loader must either return a scene that the
// rest of the program can use or throw SceneError; anything else (another exception, a crash, a
// sanitizer report, a hang) is a bug. A loaded scene is also sampled, as `render` and `pose` do.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "scene/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  // Relative mesh paths resolve against the bad corpus, which holds real (and broken) meshes.
  static const char* kFile = ARTICULA_SOURCE_DIR "/tests/data/scenes/bad/fuzz.yaml";
  try {
    const articula::scene::Scene scene = articula::scene::parseScene(text, kFile);
    std::vector<double> q(static_cast<std::size_t>(scene.figure.dof()));
    Eigen::Isometry3d X_WR = Eigen::Isometry3d::Identity();
    const int frames = scene.frameCount();
    if (frames < 1) __builtin_trap();  // a loaded scene always has a frame to render
    for (const int f : {0, frames / 2, frames - 1}) {
      scene.sample(scene.frameTime(f), q, X_WR);
      for (const double v : q)
        if (!std::isfinite(v)) __builtin_trap();  // validated input must give finite poses
      if (!X_WR.matrix().allFinite()) __builtin_trap();
    }
    scene.sample(-1.0, q, X_WR);
    scene.sample(1e6, q, X_WR);
  } catch (const articula::scene::SceneError&) {
    // The expected outcome for bad input.
  }
  return 0;
}
