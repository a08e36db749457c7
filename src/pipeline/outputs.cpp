#include "pipeline/outputs.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

#include "common/error.hpp"

namespace articula::pipeline {
namespace {

std::string_view describe(FileKind kind) {
  switch (kind) {
    case FileKind::Sidecar: return "the sidecars";
    case FileKind::Depth: return "the depth pass";
    case FileKind::Ids: return "the ids pass";
    case FileKind::Normals: return "the normals pass";
    case FileKind::Color: return "the colour frames";
  }
  return "";  // unreachable: every kind is listed above
}

}  // namespace

render::Pass passOf(FileKind kind) {
  switch (kind) {
    case FileKind::Depth: return render::Pass::Depth;
    case FileKind::Ids: return render::Pass::Ids;
    case FileKind::Normals: return render::Pass::Normals;
    case FileKind::Color:
    case FileKind::Sidecar: break;
  }
  return render::Pass::Color;
}

std::string_view name(FileKind kind) {
  switch (kind) {
    case FileKind::Sidecar: return "sidecar";
    case FileKind::Depth: return "depth";
    case FileKind::Ids: return "ids";
    case FileKind::Normals: return "normals";
    case FileKind::Color: return "color";
  }
  return "";  // unreachable: every kind is listed above
}

std::string_view name(DepthFormat format) {
  switch (format) {
    case DepthFormat::Png16: return "png";
    case DepthFormat::Exr: return "exr";
  }
  return "";  // unreachable: every format is listed above
}

FrameOutputs::FrameOutputs(const OutputPattern& pattern, const OutputSettings& settings) : settings_(settings) {
  using render::Pass;
  if (settings.passes.empty()) throw std::invalid_argument("FrameOutputs: no pass to write");
  const bool exr = settings.depthFormat == DepthFormat::Exr;
  for (const auto& entry : settings.patterns)
    if (entry.first == FileKind::Color || (entry.first == FileKind::Sidecar && !settings.sidecar) ||
        (entry.first != FileKind::Sidecar && !settings.passes.has(passOf(entry.first))))
      throw std::invalid_argument("FrameOutputs: a pattern for a file that is not written");
  // Each kind: its own --pass-output pattern, checked for the format's extension, or the colour
  // pattern with the kind's tail.
  auto add = [&](FileKind kind, std::string_view tail) {
    const auto own = settings.patterns.find(kind);
    if (own == settings.patterns.end()) {
      patterns_.emplace_back(kind, pattern.beside(tail));
      return;
    }
    const std::string_view extension = tail.substr(tail.rfind('.'));
    const std::string& text = own->second;
    if (text.size() < extension.size() || text.compare(text.size() - extension.size(), extension.size(), extension) != 0)
      throw InputError("--pass-output " + std::string(name(kind)) + "=" + text + ": " +
                       std::string(describe(kind)) + " is written as " + std::string(extension) +
                       " files, so the pattern ends in " + std::string(extension));
    patterns_.emplace_back(kind, OutputPattern(text));
  };
  if (settings.sidecar) add(FileKind::Sidecar, ".json");
  if (settings.passes.has(Pass::Depth)) add(FileKind::Depth, exr ? ".depth.exr" : ".depth.png");
  if (settings.passes.has(Pass::Ids)) add(FileKind::Ids, ".ids.png");
  if (settings.passes.has(Pass::Normals)) add(FileKind::Normals, ".normals.png");
  if (settings.passes.has(Pass::Color)) patterns_.emplace_back(FileKind::Color, pattern);
  for (std::size_t i = 0; i < patterns_.size(); ++i)
    for (std::size_t j = i + 1; j < patterns_.size(); ++j)
      if (patterns_[i].second.path(0) == patterns_[j].second.path(0))
        throw InputError("output pattern '" + pattern.text() + "': " + std::string(describe(patterns_[i].first)) +
                         " and " + std::string(describe(patterns_[j].first)) + " would both be named '" +
                         patterns_[i].second.path(0) + "' (use a pattern ending in .png)");
}

std::vector<FrameFile> FrameOutputs::files(int frame) const {
  std::vector<FrameFile> files;
  files.reserve(patterns_.size());
  for (const auto& [kind, pattern] : patterns_) files.push_back({kind, pattern.path(frame)});
  return files;
}

std::filesystem::path FrameOutputs::path(int frame, FileKind kind) const {
  for (const auto& [k, pattern] : patterns_)
    if (k == kind) return pattern.path(frame);
  throw std::invalid_argument("FrameOutputs: this render writes no such file");
}

std::filesystem::path FrameOutputs::last(int frame) const {
  return patterns_.back().second.path(frame);
}

Output parseOutput(const std::string& text) {
  Output out;
  if (text == "-") {
    out.kind = OutputKind::Stream;
    return out;
  }
  const std::filesystem::path path(text);
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const bool field = text.find_first_of("#%") != std::string::npos;
  const std::optional<io::VideoFormat> format = io::videoFormatForExtension(extension);
  if (format && field)
    throw InputError("output '" + text + "': a ." + std::string(io::formatInfo(*format).name) +
                     " video is one file, so its name has no frame-number field ('#' or '%'); for one PNG per "
                     "frame use e.g. out/frame_####.png");
  if (format || (extension == ".png" && !field)) {
    out.kind = OutputKind::Video;
    out.file = path;
    out.format = format.value_or(io::VideoFormat::Apng);
    out.pngName = !format;
    return out;
  }
  if (!field)
    throw InputError("output '" + text +
                     "' has no frame-number field and is no video: for one PNG per frame use a run of '#' or "
                     "%04d, e.g. out/frame_####.png; for one file .mp4, .webm, .gif, .apng or .png; - for stdout");
  out.pattern.emplace(text);
  return out;
}

void addPassOutput(std::string_view spec, std::map<FileKind, std::string>& patterns) {
  const std::size_t equals = spec.find('=');
  const std::string kindName(spec.substr(0, equals));
  auto bad = [&](const std::string& why) {
    return InputError("--pass-output '" + std::string(spec) + "': " + why +
                      " (KIND=PATTERN, KIND one of depth, ids, normals, sidecar; e.g. depth=out/depth/frame_####.png)");
  };
  if (equals == std::string_view::npos) throw bad("no '='");
  std::optional<FileKind> kind;
  for (const FileKind k : {FileKind::Depth, FileKind::Ids, FileKind::Normals, FileKind::Sidecar})
    if (name(k) == kindName) kind = k;
  if (!kind)
    throw bad(kindName == "color" ? "the colour frames are named by -o" : "'" + kindName + "' is no kind of file");
  if (patterns.count(*kind) != 0) throw bad("'" + kindName + "' is named twice");
  const std::string text(spec.substr(equals + 1));
  try {
    OutputPattern{text};  // throws for a pattern without a frame-number field
  } catch (const InputError& e) {
    throw InputError("--pass-output " + std::string(spec) + ": " + e.what());
  }
  patterns[*kind] = text;
}

}  // namespace articula::pipeline
