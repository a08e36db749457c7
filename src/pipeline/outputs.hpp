#pragma once
// What `render -o` names (PNG frames, one video file, or stdout) and which files a rendered frame
// produces and what they are called: the one place that knows. The
// colour frame is named by the output pattern; every other file of the frame sits beside it, its
// kind before the extension (frame_0042.png, frame_0042.depth.png, frame_0042.ids.png,
// frame_0042.normals.png, frame_0042.json). A new kind of output is a FileKind, a row in
// FrameOutputs' constructor and a branch in FrameWriter::write.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io/video_writer.hpp"
#include "pipeline/frames.hpp"
#include "render/passes.hpp"

namespace articula::pipeline {

// How the depth pass is stored.
enum class DepthFormat {
  Png16,  // 16-bit grey PNG, round(depth / depthScale), 0 = nothing drawn
  Exr,    // OpenEXR, 32-bit float metres in channel Z, 0 = nothing drawn
};
std::string_view name(DepthFormat format);  // "png", "exr", as --depth-format spells them

// The kinds of file a frame can produce, in the order a frame's files are written.
enum class FileKind { Sidecar, Depth, Ids, Normals, Color };
std::string_view name(FileKind kind);  // "sidecar", "depth", "ids", "normals", "color"
render::Pass passOf(FileKind kind);      // the pass a kind of image comes from (Color for the sidecar)

// What `articula render` writes besides the frame numbers and the pattern.
struct OutputSettings {
  render::PassSet passes{render::Pass::Color};
  DepthFormat depthFormat = DepthFormat::Png16;
  double depthScale = 1e-4;  // metres per unit of a 16-bit depth PNG (0.1 mm, as the BOP benchmark)
  bool sidecar = false;      // a JSON file of the frame's camera, poses and joint values
  // --pass-output: a pattern of its own for a kind other than colour (else beside the colour frame).
  std::map<FileKind, std::string> patterns;
  bool operator==(const OutputSettings&) const = default;
};

struct FrameFile {
  FileKind kind;
  std::filesystem::path path;
};

class FrameOutputs {
 public:
  // The files of `settings` named from `pattern` (the colour frames') or from the kind's own
  // pattern in settings.patterns (each of a kind that is written). Throws InputError when two
  // kinds would get the same name (e.g. a pattern ending in .json with the sidecar on) and for a
  // pattern whose extension is not its format's.
  FrameOutputs(const OutputPattern& pattern, const OutputSettings& settings);

  const OutputSettings& settings() const { return settings_; }
  // Every file frame f produces, in the order they are written: the sidecar, depth, ids, normals,
  // colour (those asked for). The last is always an image: a frame whose last file is in place
  // was written whole.
  std::vector<FrameFile> files(int frame) const;
  // The file of one kind for frame f (a kind that `settings` produces).
  std::filesystem::path path(int frame, FileKind kind) const;
  // The last file written of frame f (see files).
  std::filesystem::path last(int frame) const;

 private:
  OutputSettings settings_;
  std::vector<std::pair<FileKind, OutputPattern>> patterns_;  // in writing order
};

// What `render -o` names: a PNG frame sequence (a pattern with a frame-number field), one video
// or animated-image file (by its extension), or the stream on stdout ("-").
enum class OutputKind { Frames, Video, Stream };

struct Output {
  OutputKind kind = OutputKind::Frames;
  std::optional<OutputPattern> pattern;  // Frames
  std::filesystem::path file;            // Video
  io::VideoFormat format = io::VideoFormat::Mp4;  // Video
  // Video: the name ends in .png (an animated PNG; one frame of it is a plain PNG file).
  bool pngName = false;
};

// "-": the stream. A name ending in .mp4, .webm, .gif or .apng (any case): that video, and so is a
// .png name without '#' or '%' (an animated PNG). Anything else is an OutputPattern.
// Throws InputError for a video name with '#' or '%' (a video is one file), for a name without a
// frame-number field that is no video, and as OutputPattern does.
Output parseOutput(const std::string& text);

// One --pass-output value, "KIND=PATTERN" (KIND: depth, ids, normals or sidecar), into `patterns`.
// Throws InputError for another kind, a kind given twice, or a pattern without a frame-number field.
void addPassOutput(std::string_view spec, std::map<FileKind, std::string>& patterns);

}  // namespace articula::pipeline
