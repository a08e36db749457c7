// `articula render`: the main job. Frames are rendered on this thread (one OSMesa context per
// process) and encoded to PNG on worker threads; every frame is a pure function of (scene, f).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <exception>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <mutex>
#include <ostream>
#include <sstream>

#include "cli/commands.hpp"
#include "cli/encoder.hpp"
#include "cli/frames.hpp"
#include "cli/run.hpp"
#include "cli/sequence.hpp"
#include "cli/stage.hpp"
#include "common/error.hpp"
#include "io/png.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"

namespace articula::cli {
namespace {

constexpr const char* kStampKeyword = "articula";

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

void removeTemporaries(const std::filesystem::path& folder) {
  // The PNG writer names its temporaries ".<name>.tmp-<pid>"; a stopped run removes its own.
  std::error_code ec;
  const std::string suffix = ".tmp-" + std::to_string(::getpid());
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      std::filesystem::remove(entry.path(), ec);
  }
}

// FNV-1a, 64 bits: a fingerprint, not a defence against forgery.
class Fingerprint {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash_ = (hash_ ^ bytes[i]) * 0x100000001b3ULL;
  }
  template <class T>
  void add(const std::vector<T>& values) {
    add(values.data(), values.size() * sizeof(T));
  }
  void add(const std::string& text) { add(text.data(), text.size()); }
  void add(std::int64_t value) { add(&value, sizeof value); }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash_));
    return text;
  }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

// What every frame of this run is made from, besides its number: articula's version, the scene
// file's text (its fingerprint), the meshes as loaded, and the render and PNG settings. It goes into each PNG (tEXt
// "articula") so that --skip-existing keeps a frame only if it would come out the same.
std::string renderStamp(const scene::Scene& scene, const Stage& stage, const render::Settings& settings,
                        const io::PngOptions& png) {
  Fingerprint f;
  f.add(static_cast<std::int64_t>(scene.textFingerprint));
  for (const geometry::Mesh& mesh : stage.meshes)
    for (const geometry::MeshPart& part : mesh.parts) {
      f.add(part.positions);
      f.add(part.normals);
      f.add(part.indices);
      f.add(part.color ? std::vector<float>{part.color->x(), part.color->y(), part.color->z()} : std::vector<float>{});
    }
  for (const std::int64_t v : {std::int64_t{settings.width}, std::int64_t{settings.height}, std::int64_t(settings.aa),
                               std::int64_t{settings.transparentBackground}, std::int64_t{settings.showFrames},
                               std::int64_t{settings.shadows}, std::int64_t{settings.ground},
                               std::int64_t{settings.backFaceCulling}, std::int64_t{png.level}, std::int64_t(png.filter),
                               std::int64_t{png.alpha}})
    f.add(v);
  return "articula " ARTICULA_VERSION " render " + f.hex();
}

// Whether the PNG at path is a frame this run would write as it is (see renderStamp).
bool isCurrentFrame(const std::filesystem::path& path, const std::string& stamp) {
  return io::readPngText(path, kStampKeyword) == stamp;
}

}  // namespace

int renderCommand(const RenderOptions& options, std::ostream& out, std::ostream& err) {
  (void)out;
  const scene::Scene scene = scene::loadScene(options.scene, {options.allowedPaths});
  const OutputPattern pattern(options.output.value_or("out/" + scene.name + "/frame_####.png"));
  const int frameCount = scene.frameCount();
  std::vector<int> frames =
      options.frames ? parseFrameList(*options.frames, frameCount) : parseFrameList("0-" + std::to_string(frameCount - 1), frameCount);
  std::optional<Shard> shard;
  if (options.shard) shard = parseShard(*options.shard);
  if (options.shardFromEnv) shard = shardFromEnvironment([](const char* n) -> const char* { return std::getenv(n); }, options.shardCount);
  if (shard) frames = shardFrames(frames, *shard);
  const auto started = std::chrono::steady_clock::now();

  const Stage stage = buildStage(scene);
  render::Settings settings;
  settings.width = options.width;
  settings.height = options.height;
  settings.aa = parseAa(options.aa);
  settings.transparentBackground = options.background == "transparent";
  settings.showFrames = options.showFrames;
  render::Renderer renderer(settings);
  for (const geometry::Mesh& m : stage.meshes) renderer.addMesh(m);
  renderer.setInstances(stage.instances);
  renderer.setStageBounds(stage.bounds);
  if (options.showFrames) {
    std::vector<render::JointAxis> axes;
    for (int l = 0; l < scene.figure.linkCount(); ++l) {
      if (scene.figure.jointIndex(l) < 0) continue;
      const kinematics::JointPlacement& j = scene.figure.joint(l);
      const Eigen::Isometry3d X_LJ = j.X_JL.inverse();  // the joint frame, seen from the link
      axes.push_back({l, X_LJ.translation(), X_LJ.linear() * j.axis});
    }
    renderer.setJointAxes(std::move(axes));
  }
  const geometry::Camera camera = cameraFor(scene, stage, options.width, options.height);

  // The output folder is created only once everything that can fail on bad input (the scene,
  // its meshes, the frame list, the pattern) or on a missing GL context has passed: a failed
  // run leaves no trace behind.
  const std::filesystem::path folder = std::filesystem::absolute(pattern.path(0)).parent_path();
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) throw EnvironmentError("output: cannot create the folder '" + folder.string() + "': " + ec.message());
  if (::access(folder.c_str(), W_OK) != 0)
    throw EnvironmentError("output: cannot write into the folder '" + folder.string() + "'");

  io::PngOptions png;
  if (options.pngLevel >= 0) png.level = options.pngLevel;
  png.alpha = settings.transparentBackground;
  const std::string stamp = renderStamp(scene, stage, settings, png);
  png.text = {{kStampKeyword, stamp}};

  // --skip-existing keeps a frame only if it carries this run's stamp: a frame left by a render
  // of another version of the scene, its meshes or other settings is rendered again.
  std::vector<int> todo;
  std::size_t stale = 0;
  for (const int f : frames) {
    if (options.skipExisting && std::filesystem::exists(pattern.path(f))) {
      if (isCurrentFrame(pattern.path(f), stamp)) continue;
      ++stale;
    }
    todo.push_back(f);
  }

  Progress progress(err, options.quiet, ::isatty(STDERR_FILENO) != 0, todo.size());
  progress.line("articula: " + scene.file.string() + ": " + std::to_string(todo.size()) + " of " +
                std::to_string(frameCount) + " frames at " + std::to_string(options.width) + "x" +
                std::to_string(options.height) + " on " + renderer.glRenderer());
  const auto count = [](std::size_t n) { return std::to_string(n) + (n == 1 ? " frame" : " frames"); };
  if (todo.size() < frames.size())
    progress.line("articula: skipping " + count(frames.size() - todo.size()) + " already rendered");
  if (stale > 0)
    progress.line("articula: rendering " + count(stale) +
                  " again that exist but were not made from this scene, its meshes and these settings");

  StopSignals signals;
  int stopped = 0;
  std::exception_ptr failure;
  {
    Encoder encoder(kEncoderThreads, kEncoderQueue, png, [&](int f) { progress.written(f, pattern.path(f)); });
    try {
      stopped = renderSequence(
          scene, renderer, camera, todo, [&](int f) { return pattern.path(f); }, encoder, [] { return StopSignals::received(); });
      encoder.finish();
    } catch (...) {
      failure = std::current_exception();
    }
    if (!failure && !stopped) stopped = StopSignals::received();
  }  // the encoder's workers have stopped: no temporary is being written any more
  progress.finish();
  if (failure) {
    removeTemporaries(folder);
    std::rethrow_exception(failure);
  }
  if (stopped) {
    removeTemporaries(folder);
    err << "articula: stopped by signal " << stopped << "; frames written so far are complete, rerun with --skip-existing to finish\n";
    return 128 + stopped;
  }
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
