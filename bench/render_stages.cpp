// The stages of `articula render`, each alone, on a scene (a benchmark, not a test; see
// docs/PERFORMANCE.md, "Whole renders", and bench/render.sh, which runs it).
//
//   bench_render_stages stages SCENE WxH AA FRAMES [ALLOW_DIR] [PNG_LEVEL]
//     render-only: Renderer::draw for frames 0..FRAMES-1 (cycling through the clip), as the CLI
//     does it (recycled image, same camera and stage); encode-only: io::encodePng to memory on 2
//     threads (as the CLI's 2 workers, without the file write) over FRAMES encodes of 8 of the
//     rendered frames. Prints one line "key=value ...".
//   bench_render_stages png SCENE WxH [ALLOW_DIR]
//     renders the clip's middle frame with 4x MSAA and prints, for several zlib levels and row
//     filters, the median single-thread encode time (of 5) and the PNG's size, as Markdown rows.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "cli/stage.hpp"
#include "io/png.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

using namespace articula;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct Setup {
  scene::Scene scene;
  cli::Stage stage;
  render::Renderer renderer;
  render::Camera camera;
};

Setup makeSetup(const std::string& file, int w, int h, render::AntiAliasing aa, const std::string& allow) {
  scene::LoadOptions load;
  if (!allow.empty()) load.allowedPaths.push_back(allow);
  scene::Scene sc = scene::loadScene(file, load);
  cli::Stage stage = cli::buildStage(sc);
  render::Settings settings;
  settings.width = w;
  settings.height = h;
  settings.aa = aa;
  render::Renderer renderer(settings);
  for (const geometry::Mesh& m : stage.meshes) renderer.addMesh(m);
  renderer.setInstances(stage.instances);
  renderer.setStageBounds(stage.bounds);
  render::Camera camera = cli::cameraFor(sc, stage, w, h);
  return Setup{std::move(sc), std::move(stage), std::move(renderer), camera};
}

render::AntiAliasing parseAa(const std::string& s) {
  if (s == "none") return render::AntiAliasing::None;
  if (s == "fxaa") return render::AntiAliasing::Fxaa;
  return render::AntiAliasing::Msaa;
}

bool parseSize(const std::string& s, int& w, int& h) { return std::sscanf(s.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0; }

int stages(int argc, char** argv) {
  int w = 0, h = 0;
  if (argc < 6 || !parseSize(argv[3], w, h)) return 2;
  const int frames = std::atoi(argv[5]);
  const std::string allow = argc > 6 ? argv[6] : "";
  io::PngOptions png;
  if (argc > 7) png.level = std::atoi(argv[7]);

  const auto t0 = Clock::now();
  Setup s = makeSetup(argv[2], w, h, parseAa(argv[4]), allow);
  const auto t1 = Clock::now();
  const int clip = s.scene.frameCount();
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  image::Image frame;
  std::vector<image::Image> kept;  // 8 frames spread over the clip, for the encode stage

  // The first frame alone: shader compilation and first-use costs.
  cli::poseAt(s.scene, s.scene.frameTime(0), q, X_WL);
  s.renderer.draw(X_WL, s.camera, frame);
  const auto t2 = Clock::now();
  double poseSeconds = 0;
  for (int i = 0; i < frames; ++i) {
    const int f = i % clip;
    const auto a = Clock::now();
    cli::poseAt(s.scene, s.scene.frameTime(f), q, X_WL);
    poseSeconds += seconds(a, Clock::now());
    s.renderer.draw(X_WL, s.camera, frame);
    if (kept.size() < 8 && i % std::max(1, std::min(frames, clip) / 8) == 0) kept.push_back(frame);
  }
  const auto t3 = Clock::now();
  const double renderSeconds = seconds(t2, t3);

  // Encode only: 2 threads, as the CLI's encoder, FRAMES encodes in all.
  std::atomic<int> next{0};
  std::atomic<std::size_t> bytes{0};
  const auto e0 = Clock::now();
  {
    std::vector<std::jthread> workers;
    for (int t = 0; t < 2; ++t)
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

  std::printf("setup_s=%.3f first_frame_s=%.3f render_fps=%.2f render_ms=%.2f pose_ms=%.3f encode2_fps=%.2f encode1_ms=%.2f png_kib=%.0f\n",
              seconds(t0, t1), seconds(t1, t2), frames / renderSeconds, 1000.0 * renderSeconds / frames,
              1000.0 * poseSeconds / frames, frames / encodeSeconds, oneThreadMs,
              static_cast<double>(bytes) / frames / 1024.0);
  return 0;
}

int pngTable(int argc, char** argv) {
  int w = 0, h = 0;
  if (argc < 4 || !parseSize(argv[3], w, h)) return 2;
  Setup s = makeSetup(argv[2], w, h, render::AntiAliasing::Msaa, argc > 4 ? argv[4] : "");
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  cli::poseAt(s.scene, s.scene.frameTime(s.scene.frameCount() / 2), q, X_WL);
  const image::Image frame = s.renderer.draw(X_WL, s.camera);
  struct Choice {
    int level;
    io::PngFilter filter;
    const char* name;
  };
  const Choice choices[] = {
      {1, io::PngFilter::Sub, "Sub (default)"}, {1, io::PngFilter::None, "None"},   {1, io::PngFilter::Up, "Up"},
      {1, io::PngFilter::Paeth, "Paeth"},       {1, io::PngFilter::Adaptive, "adaptive"}, {0, io::PngFilter::Sub, "Sub"},
      {3, io::PngFilter::Sub, "Sub"},           {6, io::PngFilter::Sub, "Sub"},    {6, io::PngFilter::Adaptive, "adaptive (libpng default)"},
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
    std::fprintf(stderr, "usage: bench_render_stages stages SCENE WxH none|msaa|fxaa FRAMES [ALLOW_DIR] [PNG_LEVEL]\n"
                         "       bench_render_stages png SCENE WxH [ALLOW_DIR]\n");
  return rc;
}
