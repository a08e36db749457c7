// `articula render`: the main job. Frames are rendered on this thread (one GL context per
// process) and encoded on worker threads (colour PNGs, the other passes, sidecars), or handed in
// order to ffmpeg (a video) or to stdout by one worker thread; every frame is a pure function of
// (scene, f).
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <csignal>
#include <exception>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <future>
#include <iomanip>
#include <map>
#include <memory>
#include <set>
#include <mutex>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>
#include <string_view>
#include <system_error>

#include "cli/commands.hpp"
#include "cli/joint_values.hpp"
#include "cli/run.hpp"
#include "common/error.hpp"
#include "io/frame_stream.hpp"
#include "io/output_file.hpp"
#include "io/png.hpp"
#include "io/video_writer.hpp"
#include "pipeline/cameras.hpp"
#include "pipeline/encoder.hpp"
#include "pipeline/frame_writer.hpp"
#include "pipeline/frames.hpp"
#include "pipeline/outputs.hpp"
#include "pipeline/reference.hpp"
#include "pipeline/render_stamp.hpp"
#include "pipeline/renderer_setup.hpp"
#include "pipeline/sequence.hpp"
#include "pipeline/stage.hpp"
#include "render/renderer.hpp"
#include "scene/diagnostics.hpp"
#include "scene/scene.hpp"

namespace articula::cli {
namespace {

volatile std::sig_atomic_t gStopSignal = 0;

extern "C" void onStopSignal(int signal) { gStopSignal = signal; }

// Catches SIGINT and SIGTERM for the life of a render so the loop can stop between frames.
class StopSignals {
 public:
  StopSignals() {
    gStopSignal = 0;
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &oldInt_);
    sigaction(SIGTERM, &action, &oldTerm_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &oldInt_, nullptr);
    sigaction(SIGTERM, &oldTerm_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
  static int received() { return gStopSignal; }

 private:
  struct sigaction oldInt_ {};
  struct sigaction oldTerm_ {};
};

class Progress {
 public:
  Progress(std::ostream& err, bool quiet, bool terminal, std::size_t total)
      : err_(err), quiet_(quiet), terminal_(terminal), total_(total), start_(std::chrono::steady_clock::now()) {}

  void line(const std::string& text) {
    if (quiet_) return;
    std::lock_guard lock(mutex_);
    if (terminal_ && drawn_) err_ << "\r\033[K";
    err_ << text << '\n';
    drawn_ = false;
  }

  void written(int frame, const std::string& path) {
    if (quiet_) return;
    std::lock_guard lock(mutex_);
    ++done_;
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double fps = seconds > 0 ? static_cast<double>(done_) / seconds : 0.0;
    std::ostringstream s;
    s << std::fixed << std::setprecision(1);
    if (terminal_) {
      const int width = 30;
      const int filled = static_cast<int>(static_cast<double>(width * done_) / static_cast<double>(std::max<std::size_t>(total_, 1)));
      const double left = fps > 0 ? static_cast<double>(total_ - done_) / fps : 0.0;
      s << "\r\033[K[" << std::string(static_cast<std::size_t>(filled), '#') << std::string(static_cast<std::size_t>(width - filled), '.')
        << "] " << done_ << '/' << total_ << "  " << fps << " frames/s  " << left << " s left";
      err_ << s.str() << std::flush;
      drawn_ = true;
    } else {
      s << "frame " << frame << " -> " << path << " (" << done_ << '/' << total_ << ", " << fps << " frames/s)";
      err_ << s.str() << '\n';
    }
  }

  void finish() {
    if (quiet_ || !terminal_ || !drawn_) return;
    std::lock_guard lock(mutex_);
    err_ << '\n';
    drawn_ = false;
  }

 private:
  std::ostream& err_;
  bool quiet_, terminal_;
  std::size_t total_;
  std::size_t done_ = 0;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

render::AntiAliasing parseAa(const std::string& name) {
  if (name == "none") return render::AntiAliasing::None;
  if (name == "fxaa") return render::AntiAliasing::Fxaa;
  return render::AntiAliasing::Msaa;
}

// --pass, --depth-scale, --depth-format and --sidecar, checked together.
pipeline::OutputSettings readOutputSettings(const RenderOptions& options) {
  using render::Pass;
  pipeline::OutputSettings settings;
  settings.passes = pipeline::parsePassList(options.passes);
  settings.depthFormat = options.depthFormat == "exr" ? pipeline::DepthFormat::Exr : pipeline::DepthFormat::Png16;
  settings.sidecar = options.sidecar;
  for (const std::string& spec : options.passOutputs) pipeline::addPassOutput(spec, settings.patterns);
  for (const auto& [kind, pattern] : settings.patterns) {
    const std::string what = "--pass-output " + std::string(pipeline::name(kind)) + "=" + pattern + ": ";
    if (kind == pipeline::FileKind::Sidecar && !settings.sidecar)
      throw InputError(what + "the sidecars are not written (add --sidecar)");
    if (kind != pipeline::FileKind::Sidecar && !settings.passes.has(pipeline::passOf(kind)))
      throw InputError(what + "the " + std::string(pipeline::name(kind)) + " pass is not rendered (add it: --pass " +
                       options.passes + "," + std::string(pipeline::name(kind)) + ")");
  }
  const bool depth = settings.passes.has(Pass::Depth);
  if (settings.depthFormat == pipeline::DepthFormat::Exr && !depth)
    throw InputError("--depth-format exr: the depth pass is not rendered (add it: --pass " + options.passes +
                     ",depth)");
  if (options.depthScale) {
    const std::string& text = *options.depthScale;
    double scale = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), scale);
    if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(scale) || scale <= 0)
      throw InputError("--depth-scale '" + text +
                       "': not a positive number of metres per unit (e.g. 0.0001: a unit is 0.1 mm)");
    if (!depth)
      throw InputError("--depth-scale: the depth pass is not rendered (add it: --pass " + options.passes + ",depth)");
    if (settings.depthFormat == pipeline::DepthFormat::Exr)
      throw InputError("--depth-scale: EXR depth is in metres, without a scale (--depth-scale is for the 16-bit PNGs)");
    settings.depthScale = scale;
  }
  return settings;
}

// "color, depth (16-bit PNG, 0.0001 m per unit) and ids, and a JSON sidecar", for the header.
std::string describeOutputs(const pipeline::OutputSettings& settings) {
  std::ostringstream text;
  text.precision(15);
  std::size_t n = 0, count = 0;
  for (const render::Pass pass : render::kAllPasses) count += settings.passes.has(pass) ? 1u : 0u;
  for (const render::Pass pass : render::kAllPasses) {
    if (!settings.passes.has(pass)) continue;
    ++n;
    text << (n == 1 ? "" : n == count ? " and " : ", ") << render::name(pass);
    if (pass == render::Pass::Depth) {
      if (settings.depthFormat == pipeline::DepthFormat::Exr)
        text << " (32-bit float EXR, metres)";
      else
        text << " (16-bit PNG, " << settings.depthScale << " m per unit)";
    }
  }
  if (settings.sidecar) text << ", and a JSON sidecar";
  return text.str();
}

// The links `--show-frames LINK,...` names, in the order given; none for a plain --show-frames
// (every link). Throws InputError for a name that is no link (with a suggestion), a joint's name,
// or an empty one.
std::vector<int> frameLinks(const kinematics::Figure& figure, const std::string& list) {
  std::vector<int> links;
  if (list.empty()) return links;
  std::vector<std::string> names;
  for (int l = 0; l < figure.linkCount(); ++l) names.push_back(figure.name(l));
  for (std::size_t start = 0; start <= list.size();) {
    const std::size_t end = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, end - start);
    start = end + 1;
    if (name.empty()) throw InputError("--show-frames '" + list + "': an empty link name (use LINK,LINK,...)");
    const int link = figure.findLink(name);
    if (link >= 0) {
      links.push_back(link);
      continue;
    }
    const int joint = figure.findJoint(name);
    if (joint >= 0)
      throw InputError("--show-frames: " + scene::quote(name) + " is a joint; give the link it moves, " +
                       scene::quote(figure.name(figure.linkOfJoint(joint))));
    throw InputError("--show-frames: unknown link " + scene::quote(name) + scene::didYouMean(name, names));
  }
  return links;
}

// A stopped or failed run removes any temporary of its own that a writer left.
void removeTemporaries(const std::filesystem::path& folder) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (io::isOwnTemporary(entry.path())) std::filesystem::remove(entry.path(), ec);
}

// One video file or the stream on stdout: what -o names when it is not a frame pattern. The
// encoder's one worker thread hands the colour frames to the writer in order. Returns the exit
// code.
int renderClip(const RenderOptions& options, const pipeline::Output& output, std::unique_ptr<io::ClipWriter> writer,
               const scene::Scene& scene, render::Renderer& renderer, const pipeline::CameraRig& rig,
               const std::vector<std::size_t>& views, const std::optional<pipeline::Still>& still,
               const std::vector<int>& frames, Progress& progress, std::ostream& err,
               std::chrono::steady_clock::time_point started) {
  const bool video = output.kind == pipeline::OutputKind::Video;
  const std::string target = video ? std::filesystem::absolute(output.file).string() : "stdout";
  StopSignals signals;
  int stopped = 0;
  std::exception_ptr failure;
  {
    pipeline::Encoder encoder(
        1, pipeline::kEncoderQueue, [&](const pipeline::RenderedFrame& frame) { writer->write(frame.images.color); },
        [&](int f) { progress.written(f, target); });
    try {
      stopped = pipeline::renderSequence(scene, renderer, rig, views, frames, encoder,
                                         [] { return StopSignals::received(); }, still);
      encoder.finish();
      // A signal after the last frame still counts: the video is then not finished. Once it is
      // (ffmpeg writing its last frames), the clip is whole and the run a success.
      if (!stopped) stopped = StopSignals::received();
      if (!stopped) writer->finish();
    } catch (...) {
      failure = std::current_exception();
    }
  }
  writer.reset();  // not finished: the video is abandoned (ffmpeg killed, its partial file removed)
  progress.finish();
  if (failure) {
    try {
      std::rethrow_exception(failure);
    } catch (const io::OutputClosed&) {
      return kInterrupted + SIGPIPE;  // the reader has gone: nothing to report, nobody to tell
    }
  }
  if (stopped) {
    err << "articula: stopped by signal " << stopped
        << (video ? "; no video was written (its partial file is removed)\n" : "; the stream on stdout is cut short\n");
    return kInterrupted + stopped;
  }
  if (!options.quiet) {
    std::ostringstream summary;
    summary << "articula: " << (frames.empty() ? "no frames" : "frames " + std::to_string(frames.front()) + "-" + std::to_string(frames.back()))
            << ": " << frames.size() << " written in " << std::fixed << std::setprecision(1)
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() << " s -> " << target;
    progress.line(summary.str());
  }
  return kOk;
}

// The options that go with a video or the stream on stdout and with nothing else, and those that
// go with anything but them. Throws InputError naming the option and what to do instead.
void checkOutputOptions(const RenderOptions& options, const pipeline::Output& output,
                        const pipeline::OutputSettings& outputSettings) {
  using pipeline::OutputKind;
  const bool video = output.kind == OutputKind::Video;
  const bool stream = output.kind == OutputKind::Stream;
  const std::string name = video ? "'" + output.file.filename().string() + "'" : stream ? "-o -" : "PNG frames";
  if (video && (options.shard || options.shardFromEnv))
    throw InputError(std::string(options.shard ? "--shard" : "--shard-from-env") + ": a video is one file that one process writes (" +
                     name + "); render PNG frames per shard and encode them afterwards (docs/distributed.md, \"A video from shards\")");
  if ((video || stream) && (outputSettings.passes != render::PassSet{render::Pass::Color} || outputSettings.sidecar))
    throw InputError(std::string(outputSettings.sidecar ? "--sidecar" : "--pass " + options.passes) + ": " + name +
                     " holds the colour frames only; the passes and sidecars are files beside each PNG frame "
                     "(use e.g. -o out/frame_####.png)");
  if (options.skipExisting && (video || stream))
    throw InputError("--skip-existing resumes PNG frames; " + name + (video ? " is written whole or not at all" : " has nothing to resume"));
  const io::VideoFormatInfo& info = io::formatInfo(output.format);
  if (options.crf && (!video || info.maxCrf == 0))
    throw InputError("--crf applies to .mp4 and .webm outputs, not " + name);
  if (options.crf && (*options.crf < 0 || *options.crf > info.maxCrf))
    throw InputError("--crf " + std::to_string(*options.crf) + ": ." + std::string(info.name) + " takes 0-" +
                     std::to_string(info.maxCrf) + " (lower is better and larger; the default is " +
                     std::to_string(info.defaultCrf) + ")");
  if (options.streamFormat && !stream) throw InputError("--stream-format applies to -o - (stdout) only");
  if (video && options.pngLevel >= 0)
    throw InputError("--png-level applies to PNG frames and --stream-format png; ffmpeg compresses " + name);
  if (video && options.background == "transparent" && !info.alpha)
    throw InputError("--background transparent: ." + std::string(info.name) + " (" + std::string(info.what) +
                     ") has no alpha channel; use .webm, .gif, .apng, .png or PNG frames");
}


// "x,y,z" in metres, for --camera-position and --camera-target.
Eigen::Vector3d parsePoint(const std::string& text, const std::string& option) {
  Eigen::Vector3d p;
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? text.find(',', start) : text.size();
    const char* first = text.data() + start;
    const char* last = text.data() + (end == std::string::npos ? text.size() : end);
    double v = 0;
    const auto [stop, ec] = std::from_chars(first, last, v);
    if (end == std::string::npos || ec != std::errc() || stop != last || !std::isfinite(v))
      throw InputError(option + " '" + text + "': not three numbers x,y,z (metres, world frame, z up)");
    p[i] = v;
    start = end + 1;
  }
  if (text.find(',', start) != std::string::npos)
    throw InputError(option + " '" + text + "': not three numbers x,y,z (metres, world frame, z up)");
  return p;
}

// The cameras --camera picks: NAME, all (each in turn), or the scene's first.
std::vector<std::size_t> chooseCameras(const scene::Scene& scene, const std::optional<std::string>& choice) {
  std::vector<std::size_t> views;
  if (!choice) return {0};
  if (*choice == "all") {
    for (std::size_t c = 0; c < scene.cameras.size(); ++c) views.push_back(c);
    return views;
  }
  const int found = scene.findCamera(*choice);
  if (found < 0) {
    std::vector<std::string> names;
    for (const scene::CameraSpec& c : scene.cameras) names.push_back(c.name);
    std::string list;
    for (std::size_t i = 0; i < names.size(); ++i) list += (i == 0 ? "" : ", ") + names[i];
    throw InputError("--camera: the scene has no camera " + scene::quote(*choice) + scene::didYouMean(*choice, names) +
                     " (its cameras: " + list + "; or all)");
  }
  return {static_cast<std::size_t>(found)};
}

// --orbit: the chosen camera circles the figure once over the clip (a still scene becomes a 4 s
// turn), from the automatic camera's azimuth and elevation, around its target, at the distance at
// which the clip fits at every azimuth. The camera's lens is kept.
void makeOrbit(scene::Scene& scene, std::size_t camera) {
  if (scene.frameCount() == 1) {
    scene.timing.duration = 4.0;
    scene.timing.loop = true;
  }
  scene::CameraSpec& spec = scene.cameras[camera];
  scene::CameraSpec orbit;
  orbit.name = spec.name;
  orbit.kind = scene::CameraSpec::Kind::Orbit;
  orbit.view = spec.view;
  animation::ChannelSpec turn;
  turn.interpolation = animation::Interpolation::Linear;
  turn.extrapolation = animation::Extrapolation::Hold;
  turn.keys = {{.t = 0.0, .v = orbit.azimuth}, {.t = scene.timing.duration, .v = orbit.azimuth + 2 * std::numbers::pi}};
  orbit.keys = animation::Clip({{static_cast<int>(scene::CameraValue::Azimuth), animation::Channel(std::move(turn))}});
  spec = std::move(orbit);
}

// The text of -o (or a --pass-output pattern) for one camera: "{camera}" is its name.
std::string forCamera(std::string text, const std::string& camera) {
  for (std::size_t at = text.find("{camera}"); at != std::string::npos; at = text.find("{camera}", at + camera.size()))
    text.replace(at, 8, camera);
  return text;
}

// --reference and --update-reference: PNG frames only, colour only, nothing to resume; the metric
// (returned) from --metric, --threshold, --max-fraction.
image::MetricOptions checkReferenceOptions(const RenderOptions& options, const pipeline::Output& output,
                                           const pipeline::OutputSettings& outputSettings) {
  const image::MetricOptions metric = metricOptions(options.metric);
  const MetricChoice& m = options.metric;
  if (!options.reference) {
    if (options.updateReference) throw InputError("--update-reference writes into the folder --reference DIR names; give it");
    if (m.metric != "pixel" || m.threshold || m.maxFraction || m.report)
      throw InputError(std::string(m.report ? "--report" : m.metric != "pixel" ? "--metric" : m.threshold ? "--threshold" : "--max-fraction") +
                       " applies to a render with --reference DIR (or to articula compare)");
    return metric;
  }
  const std::string option = options.updateReference ? "--update-reference" : "--reference";
  if (output.kind != pipeline::OutputKind::Frames)
    throw InputError(option + ": references are PNG frames, one per frame; " +
                     (output.kind == pipeline::OutputKind::Stream ? std::string("-o -") : "'" + output.file.filename().string() + "'") +
                     " is not (use -o DIR/frame_####.png, or leave -o out)");
  if (outputSettings != pipeline::OutputSettings{})
    throw InputError(option + ": the references are the colour frames; --pass and --sidecar go without it");
  if (options.skipExisting) throw InputError("--skip-existing goes without " + option + ": every frame is compared");
  if (options.updateReference && m.report) throw InputError("--report goes with --reference, not --update-reference: nothing is compared");
  return metric;
}

// --update-reference keeps a reference whose pixels are already the frame's: references live in
// version control, and rewriting one for its text chunk (the render's stamp) alone would churn.
bool sameReference(const std::filesystem::path& reference, const image::Image& frame) {
  if (!std::filesystem::exists(reference)) return false;
  try {
    return io::readPng(reference) == frame;
  } catch (const std::exception&) {
    return false;  // unreadable: written again
  }
}

// With --update-reference the frames go into the reference folder, named as -o names them.
pipeline::Output referenceOutput(const RenderOptions& options, pipeline::Output output) {
  if (options.updateReference && options.reference && output.pattern)
    output.pattern.emplace((*options.reference / std::filesystem::path(output.pattern->text()).filename()).string());
  return output;
}

// The end of a --reference render: a line per frame that differs and the summary on stdout, the
// report; kNegative when a frame differs.
int finishReference(const pipeline::ReferenceRun& reference, const RenderOptions& options,
                    const image::MetricOptions& metric, const scene::Scene& scene,
                    const std::filesystem::path& folder, std::ostream& out) {
  const std::vector<pipeline::FrameCheck> checks = reference.results();
  for (const pipeline::FrameCheck& c : checks)
    if (pipeline::notable(c)) out << pipeline::describe(c, reference.folder()) << '\n';
  out << pipeline::summary(checks, reference.folder(), metric) << '\n';
  if (options.metric.report)
    pipeline::writeReport(*options.metric.report,
                          {.suite = "render " + scene.name, .reference = reference.folder(), .actual = folder, .options = metric},
                          checks);
  return pipeline::tally(checks).differ > 0 ? kNegative : kOk;
}

}  // namespace

int renderCommand(const RenderOptions& options, std::ostream& out, std::ostream& err) {
  const pipeline::OutputSettings outputSettings = readOutputSettings(options);
  scene::Scene scene = scene::loadScene(options.scene, loadOptions(options.input));
  const std::vector<int> shownFrames = options.showFrames ? frameLinks(scene.figure, *options.showFrames) : std::vector<int>{};
  const std::vector<std::size_t> views = chooseCameras(scene, options.camera);
  const bool several = views.size() > 1;
  if (options.orbit) {
    if (several) throw InputError("--orbit turns one camera: pick it with --camera NAME, not all");
    if (options.time || options.joints) throw InputError("--orbit turns the camera over the clip; --time and --joints make a still");
    makeOrbit(scene, views.front());
  }
  // A still: one frame at --time, the animation's joints or --joints' (their time too, for the root).
  std::optional<pipeline::Still> still;
  if (options.time || options.joints) {
    if (options.frames) throw InputError(std::string(options.time ? "--time" : "--joints") + " renders one still; --frames picks frames of the clip");
    still.emplace();
    still->time = options.time.value_or(0.0);
    if (!std::isfinite(still->time)) throw InputError("--time must be a finite number of seconds");
    if (options.joints) {
      std::vector<double> q;
      std::vector<Eigen::Isometry3d> X_WL;
      pipeline::poseAt(scene, still->time, q, X_WL);
      applyJointValues(*options.joints, scene, q);
      still->q = q;
    }
  }
  const std::string outputText = options.output.value_or("out/" + scene.name + (several ? "/{camera}" : "") + "/frame_####.png");
  if (several && outputText.find("{camera}") == std::string::npos)
    throw InputError("--camera all: -o '" + outputText + "' would give every camera the same files; put {camera} in it, "
                     "e.g. out/" + scene.name + "/{camera}/frame_####.png");
  const pipeline::Output output =
      referenceOutput(options, pipeline::parseOutput(forCamera(outputText, scene.cameras[views.front()].name)));
  checkOutputOptions(options, output, outputSettings);
  const image::MetricOptions metric = checkReferenceOptions(options, output, outputSettings);
  if (several && options.reference)
    throw InputError(std::string(options.updateReference ? "--update-reference" : "--reference") +
                     ": one reference folder holds one camera's frames; pick the camera with --camera NAME");
  if (several && output.kind != pipeline::OutputKind::Frames)
    throw InputError("--camera all writes one PNG sequence per camera; a video or the stream holds one camera's frames "
                     "(pick one with --camera NAME)");
  if (output.kind == pipeline::OutputKind::Stream && ::isatty(STDOUT_FILENO) == 1)
    throw InputError("-o -: stdout is a terminal; pipe the frames into a program (| ffplay ..., | python3 ...) or "
                     "redirect them to a file");
  const bool clip = output.kind != pipeline::OutputKind::Frames;  // a video or the stream
  // PNG frames: every file of each frame, per camera.
  std::vector<pipeline::FrameOutputs> frameFiles;
  if (!clip)
    for (const std::size_t view : views) {
      const std::string& name = scene.cameras[view].name;
      pipeline::OutputSettings settings = outputSettings;
      for (auto& [kind, pattern] : settings.patterns) pattern = forCamera(pattern, name);
      frameFiles.emplace_back(*referenceOutput(options, pipeline::parseOutput(forCamera(outputText, name))).pattern, settings);
    }
  if (outputSettings.passes.has(render::Pass::Ids) && scene.figure.linkCount() > 65535)
    throw InputError("--pass ids: the figure has " + std::to_string(scene.figure.linkCount()) +
                     " links, more than the 65535 ids of a 16-bit image");
  const int frameCount = scene.frameCount();
  std::vector<int> frames =
      still ? std::vector<int>{0} : pipeline::parseFrameList(options.frames.value_or("0-" + std::to_string(frameCount - 1)), frameCount);
  std::optional<pipeline::Shard> shard;
  if (options.shard) shard = pipeline::parseShard(*options.shard);
  if (options.shardFromEnv)
    shard = pipeline::shardFromEnvironment([](const char* n) -> const char* { return std::getenv(n); },
                                           options.shardCount);
  if (shard) frames = pipeline::shardFrames(frames, *shard);
  std::optional<pipeline::ReferenceRun> reference;  // --reference: compare, write what differs
  if (options.reference && !options.updateReference) {
    reference.emplace(*options.reference, *output.pattern, metric);
    reference->requireReferences(frames, options.width, options.height);
  }
  const auto started = std::chrono::steady_clock::now();

  render::Settings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.aa = parseAa(options.aa);
  if (options.lod) settings.lodPixels = *options.lod;
  settings.transparentBackground = options.background == "transparent";
  settings.showFrames = options.showFrames.has_value();
  settings.frameLinks = shownFrames;
  settings.passes = outputSettings.passes;
  settings.gl = glRequest(options.gl, processEnvironment);
  // The meshes load on a second thread while this one looks for ffmpeg, makes the GL context and
  // compiles the programs (on the benchmark arm about a tenth of a second each). What the stage
  // throws comes first, as when the two ran in turn: bad input is the user's to fix before the
  // machine's.
  std::future<pipeline::Stage> building;
  const auto buildTheStage = [&scene] { return pipeline::buildStage(scene); };
  try {
    building = std::async(std::launch::async, buildTheStage);
  } catch (const std::system_error&) {  // no thread to be had (ulimit -u): in turn
    building = std::async(std::launch::deferred, buildTheStage);
  }
  std::filesystem::path ffmpeg;
  std::optional<render::Renderer> made;
  std::exception_ptr cannotStart;  // thrown once the stage is known to be sound
  try {
    // ffmpeg, and its encoder, before a GL context is made and a frame drawn.
    if (output.kind == pipeline::OutputKind::Video) {
      const char* path = std::getenv("PATH");
      ffmpeg = io::findVideoEncoder(output.format, path ? path : "", "'" + output.file.filename().string() + "'");
    }
    made.emplace(settings);
  } catch (...) {
    cannotStart = std::current_exception();
  }
  pipeline::Stage stage = building.get();
  if (still) {
    std::vector<double> q;
    std::vector<Eigen::Isometry3d> X_WL;
    pipeline::poseAt(scene, still->time, q, X_WL);
    if (still->q) pipeline::poseWithJoints(scene, still->time, *still->q, X_WL);
    pipeline::frameOnePose(stage, X_WL);
  }
  if (options.strict && !stage.ignored.empty()) {
    const std::size_t more = stage.ignored.size() - 1;
    fileError(stage.ignored.front().file,
              stage.ignored.front().what() + " (an error with --strict" +
                  (more > 0 ? "; " + std::to_string(more) + " more files" : std::string()) + ")");
  }
  if (!options.quiet)
    for (const pipeline::Ignored& i : stage.ignored) err << i.warning() << '\n';
  if (cannotStart) std::rethrow_exception(cannotStart);
  render::Renderer& renderer = *made;
  pipeline::setUpForStage(renderer, scene, stage);
  pipeline::CameraOverrides overrides;
  if (options.cameraPosition) overrides.position = parsePoint(*options.cameraPosition, "--camera-position");
  if (options.cameraTarget) overrides.target = parsePoint(*options.cameraTarget, "--camera-target");
  overrides.fovDegrees = options.fov;
  const pipeline::CameraRig rig(scene, stage, options.width, options.height, overrides);

  // The output folder is created only once everything that can fail on bad input (the scene,
  // its meshes, the frame list, the pattern) or on a missing GL context has passed: a failed
  // run leaves no trace behind. The stream has none; --reference makes it for a frame that differs.
  const std::filesystem::path first = clip ? output.file : std::filesystem::path(frameFiles.front().last(0));
  const std::filesystem::path folder =
      output.kind == pipeline::OutputKind::Stream ? std::filesystem::path() : std::filesystem::absolute(first).parent_path();
  if (!folder.empty() && !reference) {
    io::createFolderFor(first);
    if (::access(folder.c_str(), W_OK) != 0)
      throw EnvironmentError("output: cannot write into the folder '" + folder.string() + "'");
  }

  io::PngOptions png;
  if (options.pngLevel >= 0) png.level = options.pngLevel;
  if (options.updateReference && options.pngLevel < 0) {  // references live in version control: smallest
    png.level = 9;
    png.filter = io::PngFilter::Adaptive;
  }
  png.alpha = settings.transparentBackground;
  // Each camera's frames carry a stamp of their own (renderStamp's `view`).
  std::string choice;
  if (options.cameraPosition) choice += " position " + *options.cameraPosition;
  if (options.cameraTarget) choice += " target " + *options.cameraTarget;
  if (options.fov) choice += " fov " + std::to_string(*options.fov);
  if (options.orbit) choice += " orbit";
  if (still) {
    std::ostringstream text;
    text.precision(17);
    text << " still " << still->time;
    if (still->q)
      for (const double v : *still->q) text << ' ' << v;
    choice += text.str();
  }
  std::vector<std::string> stamps;
  for (const std::size_t view : views) {
    const std::string& name = scene.cameras[view].name;
    const bool named = scene.cameras.size() > 1 || name != "default";
    stamps.push_back(pipeline::renderStamp(scene, stage, settings, png, outputSettings,
                                           (named ? "camera " + name : std::string()) + choice));
  }

  // --skip-existing keeps a frame only if all its files are there and carry this run's stamp: a
  // frame left by a render of another version of the scene, its meshes or other settings, or
  // one cut short, is rendered again.
  std::vector<int> todo;
  std::size_t stale = 0;
  for (const int f : frames) {
    if (options.skipExisting) {  // never with a clip (checkOutputOptions)
      bool any = false, current = true;
      for (std::size_t v = 0; v < frameFiles.size(); ++v) {
        const std::vector<pipeline::FrameFile> files = frameFiles[v].files(f);
        any = any || std::any_of(files.begin(), files.end(), [](const auto& file) { return std::filesystem::exists(file.path); });
        current = current && pipeline::isCurrentFrame(frameFiles[v], f, stamps[v]);
      }
      if (any) {
        if (current) continue;
        ++stale;
      }
    }
    todo.push_back(f);
  }
  // Nothing this render writes replaces what it reads (a JSON scene as --report or a sidecar, a
  // texture as a frame, a reference as a frame that differs from it), and what a killed run
  // left under temporary names for these frames is removed.
  io::InputFiles inputs;
  inputs.add(scene.file);
  for (const scene::MeshSpec& mesh : scene.meshes)
    if (mesh.kind == scene::MeshSpec::Kind::File) inputs.add(mesh.file);
  if (reference) {
    std::error_code ec;
    for (const auto& entry : std::filesystem::directory_iterator(reference->folder(), ec)) inputs.add(entry.path());
  }
  if (options.metric.report) inputs.refuse(*options.metric.report, "--report");
  if (output.kind == pipeline::OutputKind::Video) inputs.refuse(output.file, "-o");
  std::map<std::filesystem::path, std::set<std::string>> written;  // folder -> the names of its files
  for (const pipeline::FrameOutputs& files : frameFiles)
    for (const int f : todo)
      for (const pipeline::FrameFile& file : files.files(f)) {
        inputs.refuse(file.path, file.kind == pipeline::FileKind::Color ? "-o" : "--pass-output");
        const std::filesystem::path path = std::filesystem::absolute(file.path);
        written[path.parent_path()].insert(path.filename().string());
      }
  if (!reference)
    for (const auto& [where, names] : written) io::removeStaleTemporaries(where, names);

  if (!options.quiet) noteSkippedGlBackends(renderer.skippedGlBackends(), err);
  Progress progress(err, options.quiet, ::isatty(STDERR_FILENO) != 0, todo.size() * views.size());
  progress.line("articula: " + scene.file.string() + ": " + std::to_string(todo.size()) + " of " +
                std::to_string(frameCount) + " frames at " + std::to_string(options.width) + "x" +
                std::to_string(options.height) + (several ? " from " + std::to_string(views.size()) + " cameras" : "") + " on " +
                describe(renderer.context()));
  if (clip) {
    std::unique_ptr<io::ClipWriter> writer;
    if (output.kind == pipeline::OutputKind::Video) {
      io::VideoSettings video;
      video.format = output.format;
      video.width = options.width;
      video.height = options.height;
      video.fps = scene.timing.fps;
      video.crf = options.crf;
      video.alpha = settings.transparentBackground;
      video.ffmpeg = ffmpeg;
      writer = std::make_unique<io::VideoWriter>(output.file, video);
    } else {
      png.text = {{pipeline::kStampKeyword, stamps.front()}};
      writer = std::make_unique<io::FrameStream>(STDOUT_FILENO, "stdout",
                                                 *io::streamFormatNamed(options.streamFormat.value_or("rgba")), png);
    }
    return renderClip(options, output, std::move(writer), scene, renderer, rig, views, still, todo, progress, err, started);
  }
  if (outputSettings != pipeline::OutputSettings{})
    progress.line("articula: writing " + describeOutputs(outputSettings) + " of each frame");
  const auto count = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " frame" : " frames"); };
  if (todo.size() < frames.size())
    progress.line("articula: skipping " + count(frames.size() - todo.size()) + " already rendered");
  if (stale > 0)
    progress.line("articula: rendering " + count(stale) +
                  " again that exist but were not made from this scene, its meshes and these settings");

  StopSignals signals;
  int stopped = 0;
  std::exception_ptr failure;
  std::deque<pipeline::FrameWriter> writers;  // a deque: a FrameWriter does not move
  for (std::size_t v = 0; v < frameFiles.size(); ++v)
    writers.emplace_back(scene, frameFiles[v], png, stamps[v], options.width, options.height, scene.cameras[views[v]].name);
  {
    pipeline::Encoder encoder(
        pipeline::kEncoderThreads, pipeline::kEncoderQueue,
        [&](const pipeline::RenderedFrame& frame) {
          if (reference) {
            progress.written(frame.frame, reference->check(frame, writers[frame.view]));
          } else if (options.updateReference && sameReference(frameFiles[frame.view].last(frame.frame), frame.images.color)) {
            progress.written(frame.frame, frameFiles[frame.view].last(frame.frame).string() + " (unchanged)");
          } else {
            writers[frame.view].write(frame);
            progress.written(frame.frame, frameFiles[frame.view].last(frame.frame));
          }
        },
        nullptr);
    try {
      stopped = pipeline::renderSequence(scene, renderer, rig, views, todo, encoder,
                                         [] { return StopSignals::received(); }, still);
      encoder.finish();
    } catch (...) {
      failure = std::current_exception();
    }
    if (!failure && !stopped) stopped = StopSignals::received();
  }  // the encoder's workers have stopped: no temporary is being written any more
  progress.finish();
  // One warning for the whole render (-q hides it, as every warning).
  pipeline::DepthSaturation saturation;
  for (const pipeline::FrameWriter& writer : writers) {
    const pipeline::DepthSaturation s = writer.saturation();
    saturation.frames += s.frames;
    saturation.maxDepth = std::max(saturation.maxDepth, s.maxDepth);
  }
  if (!options.quiet && saturation.frames > 0)
    err << "articula: warning: " << pipeline::depthSaturationWarning(saturation, outputSettings.depthScale) << '\n';
  if (failure) {
    removeTemporaries(folder);
    std::rethrow_exception(failure);
  }
  if (stopped) {
    removeTemporaries(folder);
    err << "articula: stopped by signal " << stopped
        << (reference ? "; the comparison is incomplete (no summary, no report)\n"
                      : "; frames written so far are complete, rerun with --skip-existing to finish\n");
    return kInterrupted + stopped;
  }
  if (reference) return finishReference(*reference, options, metric, scene, folder, out);
  if (!options.quiet) {
    std::ostringstream summary;
    summary << "articula: " << (shard ? "shard " + std::to_string(shard->index) + "/" + std::to_string(shard->count) + ": " : "")
            << (frames.empty() ? "no frames" : "frames " + std::to_string(frames.front()) + "-" + std::to_string(frames.back()))
            << ": " << todo.size() << " written, " << frames.size() - todo.size() << " skipped in " << std::fixed
            << std::setprecision(1) << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count()
            << " s -> " << folder.string();
    progress.line(summary.str());
  }
  return kOk;
}

}  // namespace articula::cli
