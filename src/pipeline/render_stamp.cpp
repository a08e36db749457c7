#include "pipeline/render_stamp.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

#include "common/fingerprint.hpp"

namespace articula::pipeline {
std::string renderStamp(const scene::Scene& scene, const Stage& stage, const render::Settings& settings,
                        const io::PngOptions& png, const OutputSettings& outputs, const std::string& view) {
  // Continued from the scene text's fingerprint: the same value as hashing the text itself here.
  Fingerprint f(scene.textFingerprint);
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
  // Levels of detail change the pixels; without them (--lod 0) a render keeps the stamp that
  // versions before levels of detail wrote.
  if (settings.lodPixels != 0) f.add(&settings.lodPixels, sizeof settings.lodPixels);
  // Only with frames shown, so that every other render keeps the stamp earlier versions wrote.
  if (settings.showFrames) {
    f.add(static_cast<std::int64_t>(settings.frameLinks.size()));
    for (const int link : settings.frameLinks) f.add(std::int64_t{link});
  }
  // Only what differs from colour alone: those renders keep the stamps they had before.
  if (outputs != OutputSettings{}) {
    double scale = outputs.depthScale;
    std::int64_t scaleBits = 0;
    std::memcpy(&scaleBits, &scale, sizeof scale);
    for (const std::int64_t v : {std::int64_t{outputs.passes.bits()}, std::int64_t(outputs.depthFormat), scaleBits,
                                 std::int64_t{outputs.sidecar}})
      f.add(v);
  }
  if (!view.empty()) f.add(view);
  return "articula " ARTICULA_VERSION " render " + f.hex();
}

bool isCurrentFrame(const std::filesystem::path& path, const std::string& stamp) {
  // The stamp comes before the image data: a frame cut short keeps it, so the whole file is
  // checked too (every chunk's CRC and the closing IEND chunk; no decoding).
  return io::readPngText(path, kStampKeyword) == stamp && io::isWholePng(path);
}

bool isCurrentFrame(const FrameOutputs& outputs, int frame, const std::string& stamp) {
  for (const FrameFile& file : outputs.files(frame)) {
    const bool png = file.kind != FileKind::Sidecar &&
                     !(file.kind == FileKind::Depth && outputs.settings().depthFormat == DepthFormat::Exr);
    if (png ? !isCurrentFrame(file.path, stamp) : !std::filesystem::exists(file.path)) return false;
  }
  return true;
}

}  // namespace articula::pipeline
