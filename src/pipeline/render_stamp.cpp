#include "pipeline/render_stamp.hpp"

#include <cstdint>
#include <cstdio>
#include <vector>

namespace articula::pipeline {
namespace {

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

}  // namespace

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

bool isCurrentFrame(const std::filesystem::path& path, const std::string& stamp) {
  return io::readPngText(path, kStampKeyword) == stamp;
}

}  // namespace articula::pipeline
