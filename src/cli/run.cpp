#include "cli/run.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <csignal>
#include <cstdint>
#include <exception>
#include <iostream>
#include <new>
#include <ostream>
#include <streambuf>
#include <system_error>
#include <vector>

#include "cli/commands.hpp"
#include "cli/option_checks.hpp"
#include "common/error.hpp"
#include "io/mesh_loader.hpp"
#include "io/subprocess.hpp"
#include "pipeline/frames.hpp"
#include "scene/diagnostics.hpp"

namespace articula::cli {
namespace {

constexpr const char* kUsage = "usage: articula COMMAND [OPTIONS] ARGS (articula --help lists the commands)\n";

// What an allocation that failed says: out of memory, and the address-space limit when there is
// one (ulimit -v), since that, not the machine, is the usual cause.
std::string outOfMemory() {
  std::string text = "memory: an allocation failed (out of memory";
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
    text += "; the address space is limited to " + std::to_string(limit.rlim_cur >> 20) + " MiB (ulimit -v)";
  return text + ")";
}

// stdout for the commands' results: buffered, written with write(2) (io::writeAll, so that a
// closed pipe is EPIPE and never a signal), remembering the first write error, which stdio would
// lose once its buffer is dropped. On a terminal nothing is kept back, so that results and the
// messages on stderr keep their order there.
class StdoutBuffer : public std::streambuf {
 public:
  StdoutBuffer() : terminal_(::isatty(STDOUT_FILENO) == 1) { reset(); }
  // 0, or the errno of the first write that failed.
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (drain() != 0) return traits_type::eof();
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    if (terminal_) return put(&ch, 1) == 0 ? c : traits_type::eof();
    *pptr() = ch;
    pbump(1);
    return c;
  }
  std::streamsize xsputn(const char* text, std::streamsize n) override {
    if (!terminal_) return std::streambuf::xsputn(text, n);
    return put(text, static_cast<std::size_t>(n)) == 0 ? n : 0;
  }
  int sync() override { return drain() == 0 ? 0 : -1; }

 private:
  int put(const char* data, std::size_t size) {
    if (error_ == 0 && size > 0) error_ = io::writeAll(STDOUT_FILENO, reinterpret_cast<const std::uint8_t*>(data), size);
    return error_;
  }
  int drain() {
    put(pbase(), static_cast<std::size_t>(pptr() - pbase()));
    reset();
    return error_;
  }
  void reset() { setp(buffer_, terminal_ ? buffer_ : buffer_ + sizeof buffer_); }

  bool terminal_;
  char buffer_[1 << 16];
  int error_ = 0;
};

}  // namespace

int run(std::span<const std::string> args, std::ostream& out, std::ostream& err) {
  CLI::App app{"articula: renders key-framed articulated figures to PNG frames, off-screen.\n"
               "Exit codes: 0 success, 1 images differ, 2 bad input or usage, 3 environment failure.",
               "articula"};
  app.set_version_flag("--version", std::string("articula ") + ARTICULA_VERSION);
  app.require_subcommand(1, 1);
  app.fallthrough(false);

  RenderOptions render;
  std::string size = "1280x720";
  CLI::App* renderCmd = app.add_subcommand("render", "render a scene's animation to PNG frames, a video or stdout");
  // Not required() here: `--show-frames SCENE` gives the scene to --show-frames, handed back below.
  renderCmd->add_option("scene", render.scene, "scene file (YAML or JSON), or a robot (.urdf)");
  renderCmd->add_option("-o,--output", render.output,
                        "output: a pattern with a run of # (or %04d) for the frame number, one video or "
                        "animated file (.mp4 .webm .gif .apng, or .png without #), or - for stdout "
                        "[out/<scene>/frame_####.png]");
  renderCmd->add_option("--frames", render.frames, "frames to render: A-B, A-BxS, N, or a comma list [all]");
  renderCmd->add_option("--size", size, "image size WxH [1280x720]");
  renderCmd->add_option("--aa", render.aa, "anti-aliasing [msaa]")->check(CLI::IsMember({"none", "msaa", "fxaa"}));
  renderCmd->add_option("--lod", render.lod,
                        "levels of detail: draw each mesh part simplified as far as its shape stays within PIXELS "
                        "of the image; 0 draws every triangle [0]")
      ->type_name("PIXELS")
      ->check(finiteRange(0, 16, "must be a number of pixels from 0 to 16"));
  renderCmd->add_option("--png-level", render.pngLevel, "zlib level 0-9 [measured default]")->check(CLI::Range(0, 9));
  renderCmd->add_option("--background", render.background, "background [default]")
      ->check(CLI::IsMember({"default", "transparent"}));
  renderCmd->add_option("--show-frames", render.showFrames,
                        "draw each link's body frame as an RGB axis triad, and its joint axis; LINK,... for those links only")
      ->expected(0, 1);
  renderCmd->add_option("--pass", render.passes,
                        "what to write of each frame, comma-separated: color, depth, ids, normals [color]");
  renderCmd->add_option("--depth-scale", render.depthScale,
                        "metres per unit of the 16-bit depth PNGs [0.0001, i.e. 0.1 mm]");
  renderCmd->add_option("--depth-format", render.depthFormat, "depth as 16-bit PNG or 32-bit float EXR metres [png]")
      ->check(CLI::IsMember({"png", "exr"}));
  renderCmd->add_flag("--sidecar", render.sidecar,
                      "write a JSON file beside each frame: camera K and pose, link poses, joint values");
  renderCmd->add_option("--pass-output", render.passOutputs,
                        "KIND=PATTERN: name a pass's or the sidecars' files (depth, ids, normals, sidecar) "
                        "[beside each frame]")
      ->allow_extra_args(false);
  renderCmd->add_option("--camera", render.camera, "which of the scene's cameras, or all (each its own sequence: {camera} in -o) [the first]");
  renderCmd->add_option("--camera-position", render.cameraPosition, "put the camera at X,Y,Z (metres, world, z up)");
  renderCmd->add_option("--camera-target", render.cameraTarget, "point the camera at X,Y,Z (metres)");
  renderCmd->add_option("--fov", render.fov, "vertical field of view, degrees")
      ->check(finiteRange(1, 170, "must be a number of degrees from 1 to 170"));
  renderCmd->add_flag("--orbit", render.orbit, "circle the figure once over the clip (a still scene: a 4 s turn)");
  renderCmd->add_option("--time", render.time, "render one still at this time, seconds");
  renderCmd->add_option("--joints", render.joints, "render one still with these joint values: NAME=V,... or one per joint, scene units");
  renderCmd->add_option("--crf", render.crf, "quality of an .mp4 (0-51) or .webm (0-63), lower is better [18, 31]");
  renderCmd->add_option("--stream-format", render.streamFormat, "what -o - writes: raw rgba, raw rgb or png files [rgba]")
      ->check(CLI::IsMember({"rgba", "rgb", "png"}));
  renderCmd->add_flag("--skip-existing", render.skipExisting, "keep frames that already exist (resume a run)");
  renderCmd->add_flag("-q,--quiet", render.quiet, "print nothing but errors");
  renderCmd->add_flag("--strict", render.strict, "a mesh file's feature that is not drawn (a texture, lines, ...) is an error");
  addSceneInputOptions(*renderCmd, render.input);
  auto* shardOpt = renderCmd->add_option("--shard", render.shard, "render only shard K of N (K/N, contiguous chunks)");
  renderCmd->add_flag("--shard-from-env", render.shardFromEnv,
                      "take K and N from SLURM_ARRAY_TASK_ID/COUNT or JOB_COMPLETION_INDEX")
      ->excludes(shardOpt);
  renderCmd->add_option("--shard-count", render.shardCount, "number of shards, with --shard-from-env (Kubernetes)")
      ->check(CLI::Range(1, 1000000));
  renderCmd->add_option("--reference", render.reference,
                        "compare each frame with DIR/<its file name> instead of writing it; write only the frames "
                        "that differ, with their diffs (exit 1 if any)");
  renderCmd->add_flag("--update-reference", render.updateReference, "write the frames into --reference's folder instead");
  addMetricOptions(*renderCmd, render.metric);
  addGlOptions(*renderCmd, render.gl);

  PoseOptions pose;
  CLI::App* poseCmd = app.add_subcommand("pose", "print link poses and the end effector's state vector as JSON");
  poseCmd->add_option("scene", pose.scene, "scene file, or a robot (.urdf)")->required();
  poseCmd->add_option("--time", pose.time, "time in seconds [0]");
  poseCmd->add_option("--joints", pose.joints, "NAME=V,... or one value per joint that is not a mimic, in order; in the scene's units (a URDF: rad, m)");
  addSceneInputOptions(*poseCmd, pose.input);

  CurvesOptions curves;
  std::string curvesSize = "1600x900";
  CLI::App* curvesCmd = app.add_subcommand("curves", "plot every animated channel against time into a PNG");
  curvesCmd->add_option("scene", curves.scene, "scene file, or a robot (.urdf)")->required();
  curvesCmd->add_option("-o,--output", curves.output, "PNG file [curves.png]");
  curvesCmd->add_option("--size", curvesSize, "image size WxH [1600x900]");
  addSceneInputOptions(*curvesCmd, curves.input);

  ImportOptions import;
  CLI::App* importCmd = app.add_subcommand("import", "write a URDF robot as the equivalent, editable YAML scene");
  importCmd->add_option("robot", import.robot, "robot file (.urdf)")->required();
  importCmd->add_option("-o,--output", import.output, "YAML scene to write [stdout]");
  addSceneInputOptions(*importCmd, import.input);

  CompareOptions compare;
  CLI::App* compareCmd =
      app.add_subcommand("compare", "compare two PNG images, or two folders of them, by a metric (exit 1 if they differ)");
  compareCmd->add_option("reference", compare.reference, "reference PNG, or a folder of them")->required();
  compareCmd->add_option("actual", compare.actual, "PNG to check, or a folder of them")->required();
  compareCmd->add_option("--diff", compare.diff, "write a difference image here (folders: a folder for them)");
  addMetricOptions(*compareCmd, compare.metric);

  PreviewOptions preview;
  CLI::App* previewCmd = app.add_subcommand("preview", "render a contact sheet (or turntables) of mesh files");
  previewCmd->add_option("assets", preview.assets,
                         "mesh files (" + io::meshFormatList(" ") + "), folders of them (recursive), or robots (.urdf)");
  previewCmd->add_option("-o,--output", preview.output, "contact sheet PNG [preview.png]");
  previewCmd->add_option("--views", preview.views, "turntable views per file on the sheet [3]")->check(CLI::Range(1, 64));
  previewCmd->add_option("--cell-size", preview.cellSize, "pixels per square view [256]")->check(CLI::Range(32, 2048));
  previewCmd->add_option("--turntable", preview.turntable,
                         "instead of a sheet, write DIR/<file stem>/frame_####.png for each file");
  previewCmd->add_option("--frames", preview.frames, "frames per turntable [36]")->check(CLI::Range(1, 100000));
  previewCmd->add_flag("--strict", preview.strict, "a file with a feature that is not drawn (a texture, lines, ...) fails");
  addSceneInputOptions(*previewCmd, preview.input);
  addGlOptions(*previewCmd, preview.gl);

  VisualizeOptions visualize;
  CLI::App* visualizeCmd =
      app.add_subcommand("visualize", "write 8-bit pictures of depth, ids or normals images that render wrote");
  visualizeCmd->add_option("files", visualize.files, "*.depth.png, *.depth.exr, *.ids.png or *.normals.png files")
      ->required();
  visualizeCmd->add_option("-o,--output", visualize.output, "the picture, with one file [FILE with .vis.png]");

  GlInfoOptions glInfo;
  CLI::App* glInfoCmd =
      app.add_subcommand("gl-info", "list the OpenGL back ends this build has and which of them work here");
  addGlOptions(*glInfoCmd, glInfo.gl, false);
  glInfoCmd->add_flag("--json", glInfo.json, "print JSON instead of text");

  // CLI11 reads an unknown word as a positional argument; name it as a command instead.
  if (args.size() > 1 && !args[1].empty() && args[1][0] != '-') {
    const auto subs = app.get_subcommands([](CLI::App*) { return true; });
    const bool known = std::any_of(subs.begin(), subs.end(), [&](CLI::App* s) { return s->get_name() == args[1]; });
    if (!known) {
      err << "articula: error: unknown command '" << args[1] << "'\n" << kUsage;
      return kBadInput;
    }
  }

  std::vector<std::string> reversed(args.begin() + (args.empty() ? 0 : 1), args.end());
  std::reverse(reversed.begin(), reversed.end());  // CLI11 parses a reversed vector
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return kOk;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return kOk;
  } catch (const CLI::CallForVersion&) {
    out << app.version() << '\n';
    return kOk;
  } catch (const CLI::ParseError& e) {
    // A subcommand's --help also arrives here in CLI11 2.1.
    if (e.get_exit_code() == 0) {
      for (CLI::App* sub : app.get_subcommands()) out << sub->help();
      if (app.get_subcommands().empty()) out << app.help();
      return kOk;
    }
    err << "articula: error: " << e.what() << '\n' << kUsage;
    return kBadInput;
  }

  try {
    if (renderCmd->parsed()) {
      // An optional value takes the next word: in `render --show-frames scene.yaml`, the scene.
      if (render.scene.empty() && render.showFrames && !render.showFrames->empty()) {
        render.scene = *render.showFrames;
        render.showFrames = "";
      }
      if (render.scene.empty()) {
        err << "articula: error: scene is required\n" << kUsage;
        return kBadInput;
      }
      pipeline::parseSize(size, render.width, render.height);
      return renderCommand(render, out, err);
    }
    if (poseCmd->parsed()) return poseCommand(pose, out);
    if (curvesCmd->parsed()) {
      pipeline::parseSize(curvesSize, curves.width, curves.height);
      return curvesCommand(curves, out, err);
    }
    if (importCmd->parsed()) return importCommand(import, out);
    if (compareCmd->parsed()) return compareCommand(compare, out, err);
    if (previewCmd->parsed()) {
      if (preview.assets.empty()) {
        err << "articula: error: preview: give at least one mesh file or folder\n" << kUsage;
        return kBadInput;
      }
      return previewCommand(preview, out, err);
    }
    if (visualizeCmd->parsed()) return visualizeCommand(visualize, out);
    if (glInfoCmd->parsed()) return glInfoCommand(glInfo, out, err);
    err << "articula: error: no command\n" << kUsage;
    return kBadInput;
  } catch (const scene::SceneError& e) {
    err << e.what();
    return kBadInput;
  } catch (const FileError& e) {
    err << e.path().string() << ": error: " << e.reason() << '\n';
    return kBadInput;
  } catch (const InputError& e) {
    err << "articula: error: " << e.what() << '\n';
    return kBadInput;
  } catch (const EnvironmentError& e) {
    err << "articula: error: " << e.what() << '\n';
    return kEnvironment;
  } catch (const std::bad_alloc&) {
    err << "articula: error: " << outOfMemory() << '\n';
    return kEnvironment;
  } catch (const std::exception& e) {
    err << "articula: internal error: " << e.what() << '\n';
    return kEnvironment;
  } catch (...) {
    err << "articula: internal error: an unknown exception\n";
    return kEnvironment;
  }
}

int runProcess(std::span<const std::string> args) {
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  ::sigaction(SIGPIPE, &ignore, nullptr);
  ::sigaction(SIGXFSZ, &ignore, nullptr);
  StdoutBuffer buffer;
  std::ostream out(&buffer);
  const int code = run(args, out, std::cerr);
  // The results are delivered only once stdout has taken them: a full disk or a closed pipe
  // shows at this flush if not before.
  out.flush();
  const int error = buffer.error();
  if (error == 0 || (code != kOk && code != kNegative)) return code;
  if (error == EPIPE) return kInterrupted + SIGPIPE;
  std::cerr << "articula: error: stdout: " << std::system_category().message(error) << '\n';
  return kEnvironment;
}

}  // namespace articula::cli
