// The stages of `articula render`, in one process on one scene (a benchmark, not a test; see
// docs/PERFORMANCE.md, "Whole renders", and bench/render.sh, which runs it).
//
//   bench_render_stages stages SCENE WxH AA FRAMES REPEATS [ALLOW_DIR] [PNG_LEVEL]
//     after one untimed first frame, REPEATS alternated pairs of
//       render only: pose and Renderer::draw for frames 0..FRAMES-1 (cycling through the clip),
//         as the CLI's loop does it without the encoder;
//       end to end: the CLI's own loop (pipeline::renderSequence) and encoder, writing PNG files into
//         ALLOW_DIR/bench-e2e (or the scene's folder), timed until the last file is in place;
//     then encode only: io::encodePng to memory on the CLI's number of threads over FRAMES encodes
//     of 8 of the rendered frames, and on 1 thread for the per-frame cost. Prints one line
//     "key=value ...": medians over the repeats, and the ratio end-to-end / render-only of each
//     pair (median, min, max).
//   bench_render_stages png SCENE WxH [ALLOW_DIR]
//     renders the clip's middle frame with 4x MSAA and prints, for several zlib levels and row
//     filters, the median single-thread encode time (of 5) and the PNG's size, as Markdown rows.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "io/png.hpp"
#include "pipeline/encoder.hpp"
#include "pipeline/renderer_setup.hpp"
#include "pipeline/sequence.hpp"
#include "pipeline/stage.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

using namespace articula;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct Setup {
  scene::Scene scene;
  pipeline::Stage stage;
  render::Renderer renderer;
  geometry::Camera camera;
};

Setup makeSetup(const std::string& file, int w, int h, render::AntiAliasing aa, const std::string& allow) {
  scene::LoadOptions load;
  if (!allow.empty()) load.allowedPaths.push_back(allow);
  scene::Scene sc = scene::loadScene(file, load);
  pipeline::Stage stage = pipeline::buildStage(sc);
  render::Settings settings;
  settings.width = w;
  settings.height = h;
  settings.aa = aa;
  render::Renderer renderer = pipeline::makeRenderer(sc, stage, settings);
  geometry::Camera camera = pipeline::cameraFor(sc, stage, w, h);
  return Setup{std::move(sc), std::move(stage), std::move(renderer), camera};
}

render::AntiAliasing parseAa(const std::string& s) {
  if (s == "none") return render::AntiAliasing::None;
  if (s == "fxaa") return render::AntiAliasing::Fxaa;
  return render::AntiAliasing::Msaa;
}

bool parseSize(const std::string& s, int& w, int& h) { return std::sscanf(s.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

int stages(int argc, char** argv) {
  int w = 0, h = 0;
  if (argc < 7 || !parseSize(argv[3], w, h)) return 2;
  const int frames = std::atoi(argv[5]);
  const int repeats = std::atoi(argv[6]);
  if (frames < 1 || repeats < 1) return 2;
  const std::string allow = argc > 7 ? argv[7] : "";
  io::PngOptions png;
  if (argc > 8) png.level = std::atoi(argv[8]);

  const auto t0 = Clock::now();
  Setup s = makeSetup(argv[2], w, h, parseAa(argv[4]), allow);
  const auto t1 = Clock::now();
  const int clip = s.scene.frameCount();
  std::vector<int> sequence;
  for (int i = 0; i < frames; ++i) sequence.push_back(i % clip);
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  image::Image frame;

  // The first frame alone: shader compilation and first-use costs.
  pipeline::poseAt(s.scene, s.scene.frameTime(0), q, X_WL);
  s.renderer.draw(X_WL, s.camera, frame);
  const auto t2 = Clock::now();

  // Render only: what the CLI's loop does without the encoder (pose, draw into a recycled image).
  std::vector<image::Image> kept;  // 8 frames spread over the clip, for the encode stage
  const auto renderOnly = [&] {
    const auto a = Clock::now();
    for (const int f : sequence) {
      pipeline::poseAt(s.scene, s.scene.frameTime(f), q, X_WL);
      s.renderer.draw(X_WL, s.camera, frame);
      if (kept.size() < 8 && f % std::max(1, std::min(frames, clip) / 8) == 0) kept.push_back(frame);
    }
    return seconds(a, Clock::now());
  };
  // End to end: the CLI's own loop and encoder, PNG files written (temporary, then renamed) into
  // a folder next to the scene, from the first frame's start to the last file in place.
  const std::filesystem::path folder =
      (allow.empty() ? std::filesystem::path(argv[2]).parent_path() : std::filesystem::path(allow)) / "bench-e2e";
  const auto endToEnd = [&] {
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    const auto a = Clock::now();
    {
      pipeline::Encoder encoder(pipeline::kEncoderThreads, pipeline::kEncoderQueue, png, nullptr);
      pipeline::renderSequence(
          s.scene, s.renderer, s.camera, sequence,
          [&](int f) { return folder / ("frame_" + std::to_string(f) + ".png"); }, encoder, [] { return 0; });
      encoder.finish();
    }
    const double t = seconds(a, Clock::now());
    std::filesystem::remove_all(folder);
    return t;
  };
  // Alternated, so that a change in the machine's load between them shows in the spread of the
  // ratios rather than biasing one side.
  std::vector<double> renderFps, e2eFps, ratios;
  for (int r = 0; r < repeats; ++r) {
    double render = 0, e2e = 0;
    if (r % 2 == 0) {
      render = renderOnly();
      e2e = endToEnd();
    } else {
      e2e = endToEnd();
      render = renderOnly();
    }
    renderFps.push_back(frames / render);
    e2eFps.push_back(frames / e2e);
    ratios.push_back(render / e2e);
  }

  // Encode only: as many threads as the CLI's encoder, FRAMES encodes in all, to memory.
  std::atomic<int> next{0};
  std::atomic<std::size_t> bytes{0};
  const auto e0 = Clock::now();
  {
    std::vector<std::jthread> workers;
    for (int t = 0; t < pipeline::kEncoderThreads; ++t)
      workers.emplace_back([&] {
        for (int i; (i = next.fetch_add(1)) < frames;)
          bytes += io::encodePng(kept[static_cast<std::size_t>(i) % kept.size()], png).size();
      });
  }
  const double encodeSeconds = seconds(e0, Clock::now());
  // One thread, for the per-frame cost.
  const auto o0 = Clock::now();
  const int single = std::min(frames, 24);
  for (int i = 0; i < single; ++i) (void)io::encodePng(kept[static_cast<std::size_t>(i) % kept.size()], png);
  const double oneThreadMs = 1000.0 * seconds(o0, Clock::now()) / single;

  std::printf(
      "setup_s=%.3f first_frame_s=%.3f render_fps=%.2f e2e_fps=%.2f ratio=%.3f ratio_min=%.3f ratio_max=%.3f "
      "encoder_threads=%d encode_fps=%.2f encode1_ms=%.2f png_kib=%.0f\n",
      seconds(t0, t1), seconds(t1, t2), median(renderFps), median(e2eFps), median(ratios),
      *std::min_element(ratios.begin(), ratios.end()), *std::max_element(ratios.begin(), ratios.end()),
      pipeline::kEncoderThreads, frames / encodeSeconds, oneThreadMs, static_cast<double>(bytes) / frames / 1024.0);
  return 0;
}

int pngTable(int argc, char** argv) {
  int w = 0, h = 0;
  if (argc < 4 || !parseSize(argv[3], w, h)) return 2;
  Setup s = makeSetup(argv[2], w, h, render::AntiAliasing::Msaa, argc > 4 ? argv[4] : "");
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  pipeline::poseAt(s.scene, s.scene.frameTime(s.scene.frameCount() / 2), q, X_WL);
  const image::Image frame = s.renderer.draw(X_WL, s.camera);
  struct Choice {
    int level;
    io::PngFilter filter;
    const char* name;
  };
  const Choice choices[] = {
      {1, io::PngFilter::None, "None (default)"}, {1, io::PngFilter::Sub, "Sub"},   {1, io::PngFilter::Up, "Up"},
      {1, io::PngFilter::Paeth, "Paeth"},       {1, io::PngFilter::Adaptive, "adaptive"}, {0, io::PngFilter::None, "None"},
      {3, io::PngFilter::None, "None"},          {6, io::PngFilter::None, "None"},    {6, io::PngFilter::Adaptive, "adaptive (libpng default)"},
      {9, io::PngFilter::Adaptive, "adaptive"},
  };
  for (const Choice& c : choices) {
    io::PngOptions o;
    o.level = c.level;
    o.filter = c.filter;
    std::vector<double> ms;
    std::size_t size = 0;
    for (int r = 0; r < 5; ++r) {
      const auto a = Clock::now();
      size = io::encodePng(frame, o).size();
      ms.push_back(1000.0 * seconds(a, Clock::now()));
    }
    std::sort(ms.begin(), ms.end());
    std::printf("| %dx%d | %d | %s | %.1f | %.0f |\n", w, h, c.level, c.name, ms[ms.size() / 2], static_cast<double>(size) / 1024.0);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  int rc = 2;
  if (mode == "stages") rc = stages(argc, argv);
  if (mode == "png") rc = pngTable(argc, argv);
  if (rc == 2)
    std::fprintf(stderr, "usage: bench_render_stages stages SCENE WxH none|msaa|fxaa FRAMES REPEATS [ALLOW_DIR] [PNG_LEVEL]\n"
                         "       bench_render_stages png SCENE WxH [ALLOW_DIR]\n");
  return rc;
}
