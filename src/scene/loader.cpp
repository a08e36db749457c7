// The scene loader: YAML text -> validated Scene. Every error is located and collected; the load
// stops at the end of a section (units, figure, animation, meshes and camera) when that section
// had errors, so later checks never run on half-built data. The sections' readers are
// read_figure.cpp, read_animation.cpp and read_meshes.cpp.
#include <yaml-cpp/yaml.h>

#include <cctype>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "common/environment_limit.hpp"
#include "common/fingerprint.hpp"
#include "scene/input_text.hpp"
#include "scene/read_urdf.hpp"
#include "scene/reader_context.hpp"
#include "scene/scene.hpp"

namespace articula::scene {
namespace {

using detail::ReaderContext;
using detail::YamlReader;

[[noreturn]] void fail(ReaderContext& context, std::string_view text) {
  std::vector<Diagnostic>& diagnostics = context.yaml.diagnostics();
  throw SceneError(formatDiagnostics(diagnostics, SourceText{context.file.string(), text}),
                   diagnostics);
}

void stopIfFailed(ReaderContext& context, std::string_view text) {
  if (context.yaml.failed()) fail(context, text);
}

void readSections(ReaderContext& context, std::string_view text) {
  YamlReader& yaml = context.yaml;
  const std::optional<YAML::Node> parsed = yaml.parse(text);
  if (!parsed) fail(context, text);
  const YAML::Node& root = *parsed;
  if (!root.IsDefined() || root.IsNull()) {
    yaml.error(yaml.wholeFile(), "the file is empty: a scene needs at least 'articula: 1' and a 'figure'");
    fail(context, text);
  }
  if (!yaml.expectMap(root, "the scene", {"articula", "units", "figure", "animation", "camera", "cameras"}))
    fail(context, text);

  if (const auto version = yaml.required(root, "articula", "the scene")) {
    if (const auto v = yaml.number(*version, "'articula' (the format version)"); v && *v != 1.0)
      yaml.error(*version, "unsupported format version " + version->Scalar() + " (this articula reads version 1)");
  }
  detail::readUnits(context, root);
  stopIfFailed(context, text);
  Scene& scene = context.scene;
  scene.lengthUnit = context.units.lengthName;
  scene.angleUnit = context.units.angleName;
  scene.lengthScale = context.units.length;
  scene.angleScale = context.units.angle;

  scene.file = context.file;
  Fingerprint textFingerprint;
  textFingerprint.add(text);
  scene.textFingerprint = textFingerprint.value();
  scene.name = context.file.stem().string();
  if (const auto figure = yaml.required(root, "figure", "the scene")) detail::readFigure(context, *figure);
  stopIfFailed(context, text);

  const std::optional<YAML::Node> animation = YamlReader::child(root, "animation");
  detail::readAnimation(context, animation ? *animation : YAML::Node());
  stopIfFailed(context, text);

  detail::readMeshes(context);
  detail::readCameras(context, root);
  stopIfFailed(context, text);
}

// yaml-cpp's node tree takes 120 to 170 times the text's size (a 4.8 MB scene of keys took 746 MB),
// so the text is limited before it is parsed: 4 MiB by default (about 600 MB of nodes), up to
// 1 GiB with ARTICULA_MAX_SCENE_BYTES. Recorded motion belongs in a trajectory file, read without
// a node tree.
constexpr std::uint64_t kDefaultMaxSceneBytes = std::uint64_t{4} << 20;
constexpr std::uint64_t kMostSceneBytes = std::uint64_t{1} << 30;
constexpr const char* kMaxSceneBytesVariable = "ARTICULA_MAX_SCENE_BYTES";

void checkSceneSize(std::string_view text, const std::filesystem::path& fileName) {
  const std::uint64_t limit =
      limitFromEnvironment(kMaxSceneBytesVariable, kDefaultMaxSceneBytes, kMostSceneBytes, "bytes");
  if (text.size() <= limit) return;
  Diagnostic tooLarge;
  tooLarge.where.file = fileName.string();
  tooLarge.message = "the scene file is " + std::to_string(text.size()) + " bytes, over the limit of " +
                     std::to_string(limit) + " (" + kMaxSceneBytesVariable + " raises it, up to " +
                     std::to_string(kMostSceneBytes) + ")";
  tooLarge.notes = {"a scene's YAML takes over 100 times its size in memory to parse; a recorded motion "
                    "belongs in a trajectory file ('animation.trajectory', CSV or JSON)"};
  throw SceneError({std::move(tooLarge)});
}

}  // namespace

Scene parseScene(std::string_view text, const std::filesystem::path& fileName, const LoadOptions& options) {
  // A UTF-8 byte order mark is not part of the text: yaml-cpp skips it, so do the messages.
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
  checkSceneSize(text, fileName);
  ReaderContext context(fileName, options);
  try {
    readSections(context, text);
  } catch (const YamlReader::TooManyErrors&) {
    fail(context, text);
  }
  context.scene.readableFolders = detail::readableFolders(fileName, options.allowedPaths, options.packagePaths);
  return std::move(context.scene);
}

Scene loadScene(const std::filesystem::path& file, const LoadOptions& options) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (extension == ".urdf") return detail::loadUrdf(file, options);
  if (extension == ".xacro") {
    Diagnostic xacro;
    xacro.where.file = file.string();
    xacro.message = "a xacro file is a macro program that makes a URDF; articula reads the URDF: " +
                    detail::xacroAdvice(file);
    throw SceneError({std::move(xacro)});
  }
  return parseScene(detail::readSceneInput(file, "the scene file", "no such scene file"), file, options);
}

}  // namespace articula::scene
