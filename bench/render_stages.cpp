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
//   bench_render_stages png SCENE WxH [ALLOW_DIR] [passes]
//     renders the clip's middle frame with 4x MSAA and prints, for several zlib levels and row
//     filters, the median single-thread encode time (of 5) and the PNG's size, as Markdown rows;
//     with `passes`, also for its 16-bit depth (0.1 mm) and ids images, a column naming the image.
//   bench_render_stages passes SCENE WxH AA FRAMES REPEATS [ALLOW_DIR] [PASSES]
//     the cost of the passes besides colour (docs/PERFORMANCE.md, "Passes (issue 15)"): two
//     renderers, colour alone and PASSES (default color,depth,ids), each with one untimed first
//     frame, then REPEATS rounds of render only and end to end (as in `stages`) for both, their
//     order alternated from round to round. Prints one line "key=value ...": medians of the
//     frames/s and of the per-round cost (time with passes / time of colour alone - 1), with
//     its min and max.
//   bench_render_stages video SCENE WxH AA FRAMES REPEATS [ALLOW_DIR] [FORMAT]
//     the cost of encoding a video behind the renderer (docs/PERFORMANCE.md, "Video (issue 15)"):
//     after one untimed first frame, REPEATS alternated pairs of render only (as in `stages`) and
//     to video: the CLI's loop into the encoder's one worker thread, which pipes the frames to
//     ffmpeg writing ALLOW_DIR/bench-video/clip.FORMAT (mp4 by default, at its default quality),
//     timed until ffmpeg has finished and the file is in place. Prints one line "key=value ...":
//     medians, the ratio to video / render only of each pair (median, min, max), the file's size.
//   Every command reads ARTICULA_BENCH_LOD (pixels, as `render --lod`; unset: 0, every triangle)
//   and ARTICULA_BENCH_LATE_DEPTH (1 or 0: the figure's late depth test on or off, as
//   render::Settings::lateDepthTest; unset: the renderer's choice).
//   bench_render_stages profile SCENE WxH AA FRAMES REPEATS [ALLOW_DIR]
//     where a frame's time goes (docs/PERFORMANCE.md, "Against MuJoCo (issue 20)"): renderers that
//     each leave a part out (shadows, ground, figure, anti-aliasing), render only as in `stages`,
//     REPEATS rounds in rotated order. Prints Markdown rows: variant, AA, median ms per frame, range,
//     and the median CPU ms per frame of the calling thread and of all the others (llvmpipe's
//     rasteriser threads).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "image/passes.hpp"
#include "io/png.hpp"
#include "io/video_writer.hpp"
#include "pipeline/cameras.hpp"
#include "pipeline/encoder.hpp"
#include "pipeline/frame_writer.hpp"
#include "pipeline/frames.hpp"
#include "pipeline/outputs.hpp"
#include "pipeline/renderer_setup.hpp"
#include "pipeline/sequence.hpp"
#include "pipeline/stage.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

using namespace articula;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

// CPU time so far, seconds: of the whole process, or of the calling thread alone.
double cpuSeconds(clockid_t clock) {
  timespec t{};
  clock_gettime(clock, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Setup {
  scene::Scene scene;
  pipeline::Stage stage;
  render::Renderer renderer;
  pipeline::CameraRig rig;
  geometry::Camera camera;  // the rig's first camera at t = 0, for the stages that draw one view
};

// What a variant of the profile leaves out (`profile`).
struct Without {
  bool shadows = false, ground = false, figure = false;
  bool lateDepthTest = false;  // the figure's depth tested before its shader (Settings::lateDepthTest)
};

Setup makeSetup(const std::string& file, int w, int h, render::AntiAliasing aa, const std::string& allow,
                render::PassSet passes = {render::Pass::Color}, Without without = {}) {
  scene::LoadOptions load;
  if (!allow.empty()) load.allowedPaths.push_back(allow);
  scene::Scene sc = scene::loadScene(file, load);
  pipeline::Stage stage = pipeline::buildStage(sc);
  render::Settings settings;
  settings.width = w;
  settings.height = h;
  settings.aa = aa;
  settings.passes = passes;
  settings.shadows = !without.shadows;
  settings.ground = !without.ground;
  // Levels of detail, as `render --lod` (off unless ARTICULA_BENCH_LOD names the pixels).
  if (const char* lod = std::getenv("ARTICULA_BENCH_LOD")) settings.lodPixels = std::atof(lod);
  // The figure's late depth test forced on (1) or off (0) instead of the renderer's choice.
  if (const char* late = std::getenv("ARTICULA_BENCH_LATE_DEPTH")) settings.lateDepthTest = std::atoi(late) != 0;
  if (without.lateDepthTest) settings.lateDepthTest = false;
  render::Renderer renderer = pipeline::makeRenderer(sc, stage, settings);
  if (without.figure) renderer.setInstances({});
  pipeline::CameraRig rig(sc, stage, w, h);
  const geometry::Camera camera = rig.at(0, 0.0, {});
  return Setup{std::move(sc), std::move(stage), std::move(renderer), std::move(rig), camera};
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

// Render only: what the CLI's loop does without the encoder (pose, draw every pass of the
// renderer's settings into a recycled frame). Returns seconds; calls keep(frame, f) after each.
template <class Keep>
double renderOnly(Setup& s, const std::vector<int>& sequence, pipeline::RenderedFrame& frame, Keep keep) {
  const auto a = Clock::now();
  for (const int f : sequence) {
    pipeline::poseAt(s.scene, s.scene.frameTime(f), frame.q, frame.X_WL);
    s.renderer.draw(frame.X_WL, s.camera, frame.images);
    keep(frame, f);
  }
  return seconds(a, Clock::now());
}

// End to end: the CLI's own loop, encoder and frame writer, files written (temporary, then
// renamed) into `folder`, from the first frame's start to the last file in place.
double endToEnd(Setup& s, const std::vector<int>& sequence, const io::PngOptions& png,
                const pipeline::OutputSettings& outputs, const std::filesystem::path& folder) {
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  const auto a = Clock::now();
  {
    pipeline::FrameWriter writer(s.scene, pipeline::FrameOutputs(pipeline::OutputPattern((folder / "frame_%d.png").string()), outputs),
                                 png, "bench", s.renderer.settings().width, s.renderer.settings().height);
    pipeline::Encoder encoder(pipeline::kEncoderThreads, pipeline::kEncoderQueue,
                              [&](const pipeline::RenderedFrame& frame) { writer.write(frame); }, nullptr);
    pipeline::renderSequence(s.scene, s.renderer, s.rig, {0}, sequence, encoder, [] { return 0; });
    encoder.finish();
  }
  const double t = seconds(a, Clock::now());
  std::filesystem::remove_all(folder);
  return t;
}

// The arguments `stages` and `passes` share: MODE SCENE WxH AA FRAMES REPEATS [ALLOW_DIR].
struct RunArgs {
  int w = 0, h = 0, frames = 0, repeats = 0;
  std::string allow;
};
bool parseRunArgs(int argc, char** argv, RunArgs& a) {
  if (argc < 7 || !parseSize(argv[3], a.w, a.h)) return false;
  a.frames = std::atoi(argv[5]);
  a.repeats = std::atoi(argv[6]);
  a.allow = argc > 7 ? argv[7] : "";
  return a.frames >= 1 && a.repeats >= 1;
}

int stages(int argc, char** argv) {
  RunArgs args;
  if (!parseRunArgs(argc, argv, args)) return 2;
  const int w = args.w, h = args.h, frames = args.frames, repeats = args.repeats;
  const std::string& allow = args.allow;
  io::PngOptions png;
  if (argc > 8) png.level = std::atoi(argv[8]);

  const auto t0 = Clock::now();
  Setup s = makeSetup(argv[2], w, h, parseAa(argv[4]), allow);
  const auto t1 = Clock::now();
  const int clip = s.scene.frameCount();
  std::vector<int> sequence;
  for (int i = 0; i < frames; ++i) sequence.push_back(i % clip);
  pipeline::RenderedFrame frame;

  // The first frame alone: shader compilation and first-use costs.
  pipeline::poseAt(s.scene, s.scene.frameTime(0), frame.q, frame.X_WL);
  s.renderer.draw(frame.X_WL, s.camera, frame.images);
  const auto t2 = Clock::now();

  std::vector<image::Image> kept;  // 8 frames spread over the clip, for the encode stage
  const auto renderOnlyStage = [&] {
    return renderOnly(s, sequence, frame, [&](const pipeline::RenderedFrame& rendered, int f) {
      if (kept.size() < 8 && f % std::max(1, std::min(frames, clip) / 8) == 0) kept.push_back(rendered.images.color);
    });
  };
  const std::filesystem::path folder =
      (allow.empty() ? std::filesystem::path(argv[2]).parent_path() : std::filesystem::path(allow)) / "bench-e2e";
  const auto endToEndStage = [&] { return endToEnd(s, sequence, png, {}, folder); };
  // Alternated, so that a change in the machine's load between them shows in the spread of the
  // ratios rather than biasing one side.
  std::vector<double> renderFps, e2eFps, ratios;
  for (int r = 0; r < repeats; ++r) {
    double render = 0, e2e = 0;
    if (r % 2 == 0) {
      render = renderOnlyStage();
      e2e = endToEndStage();
    } else {
      e2e = endToEndStage();
      render = renderOnlyStage();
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

int passes(int argc, char** argv) {
  RunArgs args;
  if (!parseRunArgs(argc, argv, args)) return 2;
  pipeline::OutputSettings withPasses;
  withPasses.passes = pipeline::parsePassList(argc > 8 ? argv[8] : "color,depth,ids");
  const io::PngOptions png;

  Setup colourRig = makeSetup(argv[2], args.w, args.h, parseAa(argv[4]), args.allow);
  Setup passRig = makeSetup(argv[2], args.w, args.h, parseAa(argv[4]), args.allow, withPasses.passes);
  const int clip = colourRig.scene.frameCount();
  std::vector<int> sequence;
  for (int i = 0; i < args.frames; ++i) sequence.push_back(i % clip);
  pipeline::RenderedFrame frame;
  for (Setup* s : {&colourRig, &passRig}) {  // first frames: shader compilation
    pipeline::poseAt(s->scene, s->scene.frameTime(0), frame.q, frame.X_WL);
    s->renderer.draw(frame.X_WL, s->camera, frame.images);
  }
  const std::filesystem::path folder =
      (args.allow.empty() ? std::filesystem::path(argv[2]).parent_path() : std::filesystem::path(args.allow)) / "bench-passes";
  const auto nothing = [](const pipeline::RenderedFrame&, int) {};
  std::vector<double> renderColour, renderPasses, e2eColour, e2ePasses, renderCost, e2eCost;
  for (int r = 0; r < args.repeats; ++r) {
    double rc = 0, rp = 0, ec = 0, ep = 0;
    if (r % 2 == 0) {
      rc = renderOnly(colourRig, sequence, frame, nothing);
      rp = renderOnly(passRig, sequence, frame, nothing);
      ec = endToEnd(colourRig, sequence, png, {}, folder);
      ep = endToEnd(passRig, sequence, png, withPasses, folder);
    } else {
      ep = endToEnd(passRig, sequence, png, withPasses, folder);
      ec = endToEnd(colourRig, sequence, png, {}, folder);
      rp = renderOnly(passRig, sequence, frame, nothing);
      rc = renderOnly(colourRig, sequence, frame, nothing);
    }
    renderColour.push_back(args.frames / rc);
    renderPasses.push_back(args.frames / rp);
    e2eColour.push_back(args.frames / ec);
    e2ePasses.push_back(args.frames / ep);
    renderCost.push_back(rp / rc - 1);
    e2eCost.push_back(ep / ec - 1);
  }
  const auto lo = [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); };
  const auto hi = [](const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); };
  std::printf(
      "render_color_fps=%.2f render_passes_fps=%.2f render_cost=%.3f render_cost_min=%.3f render_cost_max=%.3f "
      "e2e_color_fps=%.2f e2e_passes_fps=%.2f e2e_cost=%.3f e2e_cost_min=%.3f e2e_cost_max=%.3f\n",
      median(renderColour), median(renderPasses), median(renderCost), lo(renderCost), hi(renderCost),
      median(e2eColour), median(e2ePasses), median(e2eCost), lo(e2eCost), hi(e2eCost));
  return 0;
}

int video(int argc, char** argv) {
  RunArgs args;
  if (!parseRunArgs(argc, argv, args)) return 2;
  io::VideoSettings settings;
  settings.format = io::videoFormatForExtension(std::string(".") + (argc > 8 ? argv[8] : "mp4")).value_or(io::VideoFormat::Mp4);
  const char* path = std::getenv("PATH");
  settings.ffmpeg = io::findVideoEncoder(settings.format, path ? path : "");
  Setup s = makeSetup(argv[2], args.w, args.h, parseAa(argv[4]), args.allow);
  settings.width = args.w;
  settings.height = args.h;
  settings.fps = s.scene.timing.fps;
  const int clip = s.scene.frameCount();
  std::vector<int> sequence;
  for (int i = 0; i < args.frames; ++i) sequence.push_back(i % clip);
  pipeline::RenderedFrame frame;
  pipeline::poseAt(s.scene, s.scene.frameTime(0), frame.q, frame.X_WL);  // the first frame: shader compilation
  s.renderer.draw(frame.X_WL, s.camera, frame.images);
  const std::filesystem::path folder =
      (args.allow.empty() ? std::filesystem::path(argv[2]).parent_path() : std::filesystem::path(args.allow)) / "bench-video";
  const std::filesystem::path file = folder / ("clip." + std::string(io::formatInfo(settings.format).name));
  std::uintmax_t bytes = 0;
  // To video: what `articula render -o clip.mp4` does after its start-up (render_command.cpp's renderClip).
  const auto toVideo = [&] {
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    const auto a = Clock::now();
    {
      io::VideoWriter writer(file, settings);
      {
        pipeline::Encoder encoder(1, pipeline::kEncoderQueue,
                                  [&](const pipeline::RenderedFrame& f) { writer.write(f.images.color); }, nullptr);
        pipeline::renderSequence(s.scene, s.renderer, s.rig, {0}, sequence, encoder, [] { return 0; });
        encoder.finish();
      }
      writer.finish();
    }
    const double t = seconds(a, Clock::now());
    bytes = std::filesystem::file_size(file);
    std::filesystem::remove_all(folder);
    return t;
  };
  const auto nothing = [](const pipeline::RenderedFrame&, int) {};
  std::vector<double> renderFps, videoFps, ratios;
  for (int r = 0; r < args.repeats; ++r) {
    double render = 0, encoded = 0;
    if (r % 2 == 0) {
      render = renderOnly(s, sequence, frame, nothing);
      encoded = toVideo();
    } else {
      encoded = toVideo();
      render = renderOnly(s, sequence, frame, nothing);
    }
    renderFps.push_back(args.frames / render);
    videoFps.push_back(args.frames / encoded);
    ratios.push_back(render / encoded);
  }
  std::printf("render_fps=%.2f video_fps=%.2f ratio=%.3f ratio_min=%.3f ratio_max=%.3f video_kib=%.0f\n",
              median(renderFps), median(videoFps), median(ratios), *std::min_element(ratios.begin(), ratios.end()),
              *std::max_element(ratios.begin(), ratios.end()), static_cast<double>(bytes) / 1024.0);
  return 0;
}

int pngTable(int argc, char** argv) {
  int w = 0, h = 0;
  if (argc < 4 || !parseSize(argv[3], w, h)) return 2;
  Setup s = makeSetup(argv[2], w, h, render::AntiAliasing::Msaa, argc > 4 ? argv[4] : "",
                      {render::Pass::Color, render::Pass::Depth, render::Pass::Ids});
  pipeline::RenderedFrame frame;
  pipeline::poseAt(s.scene, s.scene.frameTime(s.scene.frameCount() / 2), frame.q, frame.X_WL);
  s.renderer.draw(frame.X_WL, s.camera, frame.images);
  image::Image16 depth;
  image::quantizeDepth(frame.images.depth, 1e-4, depth);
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
  // The colour frame, then (PASSES) the 16-bit depth (0.1 mm) and ids passes of the same frame.
  const bool passes = argc > 5 && std::string(argv[5]) == "passes";
  for (const char* image : {"colour", "depth", "ids"}) {
    if (!passes && std::string(image) != "colour") break;
    for (const Choice& c : choices) {
      io::PngOptions o;
      o.level = c.level;
      o.filter = c.filter;
      std::vector<double> ms;
      std::size_t size = 0;
      for (int r = 0; r < 5; ++r) {
        const auto a = Clock::now();
        size = std::string(image) == "colour" ? io::encodePng(frame.images.color, o).size()
               : std::string(image) == "depth" ? io::encodePng16(depth, o).size()
                                               : io::encodePng16(frame.images.ids, o).size();
        ms.push_back(1000.0 * seconds(a, Clock::now()));
      }
      std::sort(ms.begin(), ms.end());
      std::printf("| %s%dx%d | %d | %s | %.1f | %.0f |\n", passes ? (std::string(image) + " | ").c_str() : "", w, h,
                  c.level, c.name, ms[ms.size() / 2], static_cast<double>(size) / 1024.0);
    }
  }
  return 0;
}

}  // namespace

// Where a frame's time goes: renderers that each leave one part out, rendered in turn (each FRAMES
// frames of the clip, REPEATS rounds, the order rotated from round to round), after one untimed
// frame each. Prints Markdown rows: the median ms per frame of each and what the difference to
// the whole frame says.
int profile(int argc, char** argv) {
  RunArgs args;
  if (!parseRunArgs(argc, argv, args)) return 2;
  const render::AntiAliasing aa = parseAa(argv[4]);
  struct Variant {
    const char* name;
    render::AntiAliasing aa;
    Without without;
  };
  const std::vector<Variant> variants = {
      {"whole frame", aa, {}},
      {"whole frame, the figure's depth tested before its shader", aa, {.lateDepthTest = true}},
      {"no shadows (no shadow pass, no shadow lookups)", aa, {.shadows = true}},
      {"no ground", aa, {.ground = true}},
      {"no figure (shadow pass and ground still drawn)", aa, {.figure = true}},
      {"nothing but background and read-back (an empty figure layer)", aa, {true, true, true}},
      {"whole frame, no anti-aliasing", render::AntiAliasing::None, {}},
      {"whole frame, FXAA", render::AntiAliasing::Fxaa, {}},
      {"nothing but background and read-back, no anti-aliasing", render::AntiAliasing::None, {true, true, true}},
      // The floor: the figure's triangles drawn once, lit, and nothing else.
      {"the figure alone (no shadows, no ground)", aa, {.shadows = true, .ground = true}},
      {"the figure alone, no anti-aliasing", render::AntiAliasing::None, {.shadows = true, .ground = true}},
  };
  std::vector<Setup> setups;
  pipeline::RenderedFrame frame;
  for (const Variant& v : variants) {
    setups.push_back(makeSetup(argv[2], args.w, args.h, v.aa, args.allow, {render::Pass::Color}, v.without));
    pipeline::poseAt(setups.back().scene, 0.0, frame.q, frame.X_WL);
    setups.back().renderer.draw(frame.X_WL, setups.back().camera, frame.images);
  }
  std::vector<int> sequence;
  for (int i = 0; i < args.frames; ++i) sequence.push_back(i % setups[0].scene.frameCount());
  // Wall time, and the CPU time of this thread (posing, vertex shading, triangle setup and
  // binning: llvmpipe's draw module runs on the calling thread) and of the others (llvmpipe's
  // rasteriser threads: fragment shading, depth, blending), in ms per frame.
  std::vector<std::vector<double>> ms(variants.size()), mainCpu(variants.size()), otherCpu(variants.size());
  for (int r = 0; r < args.repeats; ++r)
    for (std::size_t k = 0; k < variants.size(); ++k) {
      const std::size_t i = (k + static_cast<std::size_t>(r)) % variants.size();
      const double process0 = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID), thread0 = cpuSeconds(CLOCK_THREAD_CPUTIME_ID);
      ms[i].push_back(1000.0 * renderOnly(setups[i], sequence, frame, [](const auto&, int) {}) / args.frames);
      const double thread = cpuSeconds(CLOCK_THREAD_CPUTIME_ID) - thread0;
      const double process = cpuSeconds(CLOCK_PROCESS_CPUTIME_ID) - process0;
      mainCpu[i].push_back(1000.0 * thread / args.frames);
      otherCpu[i].push_back(1000.0 * (process - thread) / args.frames);
    }
  for (std::size_t i = 0; i < variants.size(); ++i)
    std::printf("| %s | %s | %.1f | %.1f-%.1f | %.1f | %.1f |\n", variants[i].name,
                variants[i].aa == render::AntiAliasing::None   ? "none"
                : variants[i].aa == render::AntiAliasing::Msaa ? "msaa"
                                                               : "fxaa",
                median(ms[i]), *std::min_element(ms[i].begin(), ms[i].end()), *std::max_element(ms[i].begin(), ms[i].end()),
                median(mainCpu[i]), median(otherCpu[i]));
  return 0;
}

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  int rc = 2;
  if (mode == "stages") rc = stages(argc, argv);
  if (mode == "png") rc = pngTable(argc, argv);
  if (mode == "passes") rc = passes(argc, argv);
  if (mode == "video") rc = video(argc, argv);
  if (mode == "profile") rc = profile(argc, argv);
  if (rc == 2)
    std::fprintf(stderr, "usage: bench_render_stages stages SCENE WxH none|msaa|fxaa FRAMES REPEATS [ALLOW_DIR] [PNG_LEVEL]\n"
                         "       bench_render_stages png SCENE WxH [ALLOW_DIR] [passes]\n"
                         "       bench_render_stages passes SCENE WxH none|msaa|fxaa FRAMES REPEATS [ALLOW_DIR] [PASSES]\n"
                         "       bench_render_stages video SCENE WxH none|msaa|fxaa FRAMES REPEATS [ALLOW_DIR] [mp4|webm|gif|apng]\n"
                         "       bench_render_stages profile SCENE WxH none|msaa|fxaa FRAMES REPEATS [ALLOW_DIR]\n");
  return rc;
}
