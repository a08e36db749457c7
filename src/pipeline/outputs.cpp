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
  if (settings.sidecar) patterns_.emplace_back(FileKind::Sidecar, pattern.beside(".json"));
  if (settings.passes.has(Pass::Depth))
    patterns_.emplace_back(FileKind::Depth,
                           pattern.beside(settings.depthFormat == DepthFormat::Exr ? ".depth.exr" : ".depth.png"));
  if (settings.passes.has(Pass::Ids)) patterns_.emplace_back(FileKind::Ids, pattern.beside(".ids.png"));
  if (settings.passes.has(Pass::Normals)) patterns_.emplace_back(FileKind::Normals, pattern.beside(".normals.png"));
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

}  // namespace articula::pipeline
