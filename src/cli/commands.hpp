#pragma once
// The commands behind `articula COMMAND`. Each returns an exit code (see run.hpp) and throws
// InputError / EnvironmentError / scene::SceneError for run() to report.
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "cli/gl_choice.hpp"
#include "cli/metric_choice.hpp"
#include "cli/scene_input.hpp"

namespace articula::cli {

struct PoseOptions {
  std::filesystem::path scene;
  double time = 0;
  std::optional<std::string> joints;  // "v1,v2,..." in the scene's units
  SceneInput input;  // --allow-path, --package-path, --collision
};
int poseCommand(const PoseOptions&, std::ostream& out);

struct CurvesOptions {
  std::filesystem::path scene;
  std::filesystem::path output = "curves.png";
  int width = 1600, height = 900;
  SceneInput input;  // --allow-path, --package-path, --collision
};
int curvesCommand(const CurvesOptions&, std::ostream& out, std::ostream& err);

struct ImportOptions {
  std::filesystem::path robot;                 // a .urdf
  std::optional<std::filesystem::path> output;  // the YAML scene; none: stdout
  SceneInput input;  // --allow-path, --package-path, --collision
};
// Writes the URDF robot as the equivalent YAML scene (scene::sceneYaml) to the output,
// atomically, creating its folder, and says on `out` what it wrote; without an output, prints the
// scene on `out`. Nothing is written when the URDF does not load.
int importCommand(const ImportOptions&, std::ostream& out);

struct CompareOptions {
  std::filesystem::path reference, actual;    // two PNG files, or two folders of them
  std::optional<std::filesystem::path> diff;  // files: the diff image; folders: a folder for them
  MetricChoice metric;                        // --metric, --threshold, --max-fraction, --report
};
// Two files: one verdict line, kNegative when they differ. Two folders: the PNG files under the
// reference folder (recursively, by relative name; STEM.altN.png are alternatives of STEM.png)
// against those under the actual one; a line per frame that differs or is on one side only, a
// summary; kNegative when one differs, kBadInput (after the report) when a frame is missing.
int compareCommand(const CompareOptions&, std::ostream& out, std::ostream& err);

struct RenderOptions {
  std::filesystem::path scene;
  std::optional<std::string> output;  // pattern, video file or "-"; default out/<scene name>/frame_####.png
  std::optional<std::string> frames;  // "A-B", "A-BxS", lists; default the whole clip
  int width = 1280, height = 720;
  std::string aa = "msaa";            // none | msaa | fxaa
  std::optional<double> lod;          // --lod: render::Settings::lodPixels; default 0 (off)
  int pngLevel = -1;                  // -1: the measured default
  std::string background = "default"; // default | transparent
  std::optional<std::string> showFrames;  // --show-frames: "" every link, else "LINK,..."
  std::string passes = "color";       // --pass: pass names, comma-separated
  std::optional<std::string> depthScale;  // --depth-scale: metres per unit of 16-bit depth
  std::string depthFormat = "png";    // png | exr
  bool sidecar = false;
  std::vector<std::string> passOutputs;  // --pass-output KIND=PATTERN, each
  std::optional<std::string> camera;          // --camera NAME | all; default the scene's first
  std::optional<std::string> cameraPosition;  // "x,y,z", metres
  std::optional<std::string> cameraTarget;    // "x,y,z", metres
  std::optional<double> fov;                  // degrees
  bool orbit = false;                         // the camera circles the figure once over the clip
  std::optional<double> time;                 // a still at this time (s)
  std::optional<std::string> joints;          // a still with these joint values (as pose --joints)
  std::optional<int> crf;                   // .mp4 and .webm
  std::optional<std::string> streamFormat;  // with -o -: rgba | rgb | png
  bool skipExisting = false;
  bool quiet = false;   // also hides the warnings
  bool strict = false;  // a warning (a mesh file's feature that is not drawn) is an error
  SceneInput input;  // --allow-path, --package-path, --collision
  std::optional<std::string> shard;   // "K/N"
  bool shardFromEnv = false;
  int shardCount = 0;                 // with --shard-from-env; needed for JOB_COMPLETION_INDEX
  std::optional<std::filesystem::path> reference;  // --reference DIR: compare instead of writing
  bool updateReference = false;       // write the frames into --reference's folder instead
  MetricChoice metric;                // with --reference
  GlOptions gl;
};
int renderCommand(const RenderOptions&, std::ostream& out, std::ostream& err);

struct PreviewOptions {
  std::vector<std::filesystem::path> assets;  // mesh files, folders of them, robots; at least one
  std::filesystem::path output = "preview.png";
  int views = 3;                              // turntable views per asset on the sheet
  int cellSize = 256;                         // pixels, each view is cellSize x cellSize
  std::optional<std::filesystem::path> turntable;  // instead: DIR/<stem>/frame_####.png per asset
  int frames = 36;                            // turntable frames per asset
  bool strict = false;                        // a file with a feature that is not drawn fails
  SceneInput input;                           // for a robot (.urdf) among the assets
  GlOptions gl;
};
// A contact sheet (or turntable sequences) of mesh files; a folder among them stands for the mesh
// files under it (recursively, the extensions io::kMeshFormats lists, in path order; none is an
// InputError naming it), a robot (.urdf) for the mesh files on its links, labelled by link. A file
// that fails to load gets a cell that says why; the command then returns kNegative and names the
// files on err.
int previewCommand(const PreviewOptions&, std::ostream& out, std::ostream& err);

struct VisualizeOptions {
  std::vector<std::filesystem::path> files;    // depth, ids or normals images that render wrote
  std::optional<std::filesystem::path> output;  // with one file; default: beside it, .vis.png
};
// Writes an 8-bit picture of each depth (16-bit PNG or EXR), ids or normals image for people to
// look at (image/passes.hpp): FILE's name with its extension replaced by .vis.png, or -o.
int visualizeCommand(const VisualizeOptions&, std::ostream& out);

struct GlInfoOptions {
  GlOptions gl;  // only the device: gl-info tries every back end
  bool json = false;
};
// Tries every back end this build has (and says which it has not) and prints, for each, whether
// it works here and its device, GL_RENDERER and GL_VERSION, or why it fails; then what auto takes.
// kOk if at least one works, kEnvironment if none does.
int glInfoCommand(const GlInfoOptions&, std::ostream& out, std::ostream& err);

}  // namespace articula::cli
