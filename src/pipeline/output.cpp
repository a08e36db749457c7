#include "pipeline/output.hpp"

#include <algorithm>
#include <cctype>

#include "common/error.hpp"

namespace articula::pipeline {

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
