// The meshes section: colours, mesh files confined to the allowed folders, built-in shapes and
// their placement on links.
#include <cmath>
#include <numbers>

#include "image/color.hpp"
#include "scene/names.hpp"
#include "scene/reader_context.hpp"

namespace articula::scene::detail {
namespace {

constexpr auto kShapeNames = namesOf(kShapes);

// Whether the shape has a length along its z axis, so that 'from' and 'to' can place it.
bool isLengthwise(MeshSpec::Kind kind) {
  switch (kind) {
    case MeshSpec::Kind::Cylinder:
    case MeshSpec::Kind::Capsule: return true;
    case MeshSpec::Kind::File:
    case MeshSpec::Kind::Box:
    case MeshSpec::Kind::Sphere: return false;
  }
  return false;  // not reached: the switch covers every kind
}

class MeshReader : SectionReader {
 public:
  explicit MeshReader(ReaderContext& context) : SectionReader(context) {}

  void readMeshes();
  std::optional<Eigen::Vector3f> readColor(const YAML::Node& node, const std::string& what);

 private:
  void readMesh(const YAML::Node& node, int link, const std::string& what);
  // `color` and `default_color`; false after an error.
  bool readColors(const YAML::Node& node, geometry::MeshAttachment& attachment, const std::string& what);
};

std::optional<Eigen::Vector3f> MeshReader::readColor(const YAML::Node& node, const std::string& what) {
  // Colours are written as people pick them (sRGB display values); lighting works in linear RGB.
  Eigen::Vector3d srgb;
  if (node.IsScalar() && !node.Scalar().empty() && node.Scalar()[0] == '#') {
    const std::string& s = node.Scalar();
    if (s.size() != 7 || s.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos) {
      yaml_.error(node, what + " must be '#rrggbb' or [r, g, b] in 0..1, not " + quote(s));
      return std::nullopt;
    }
    for (int c = 0; c < 3; ++c) srgb[c] = std::stoi(s.substr(static_cast<std::size_t>(1 + 2 * c), 2), nullptr, 16) / 255.0;
  } else {
    const auto v = yaml_.vector3(node, what + " [r, g, b]");
    if (!v) return std::nullopt;
    if ((v->array() < 0).any() || (v->array() > 1).any()) {
      yaml_.error(node, what + " components must lie in 0..1");
      return std::nullopt;
    }
    srgb = *v;
  }
  return Eigen::Vector3f(static_cast<float>(image::srgbToLinear(srgb[0])),
                         static_cast<float>(image::srgbToLinear(srgb[1])),
                         static_cast<float>(image::srgbToLinear(srgb[2])));
}

bool MeshReader::readColors(const YAML::Node& node, geometry::MeshAttachment& attachment, const std::string& what) {
  for (const auto& [key, color] : {std::pair{"color", &attachment.color}, std::pair{"default_color", &attachment.defaultColor}})
    if (const auto c = YamlReader::child(node, key)) {
      *color = readColor(*c, what + " " + key);
      if (!*color) return false;
    }
  return true;
}

void MeshReader::readMesh(const YAML::Node& node, int link, const std::string& what) {
  if (!yaml_.expectMap(node, what, {"file", "shape", "size", "radius", "length", "from", "to", "origin", "rpy", "axes", "scale", "color", "default_color"}))
    return;
  MeshSpec mesh;
  mesh.attachment.link = link;
  mesh.where = yaml_.at(node);
  const auto file = YamlReader::child(node, "file");
  const auto shape = YamlReader::child(node, "shape");
  if (file && shape) {
    yaml_.error(*shape, what + " gives both a 'file' and a 'shape': give one");
    return;
  }
  if (!file && !shape) {
    yaml_.error(node, what + " needs a 'file' or a built-in 'shape' (" + nameList(kShapeNames, ", ") + ")");
    return;
  }
  auto positive = [&](const char* key, double& out) {
    if (const auto n = YamlReader::child(node, key)) {
      const auto v = yaml_.number(*n, what + " " + key);
      if (v && *v <= 0) yaml_.error(*n, what + " " + key + " must be positive");
      if (v) out = *v * units_.length;
    }
  };
  if (file) {
    const auto path = yaml_.string(*file, what + " file");
    if (!path) return;
    const auto resolved = resolveInputFile(context_, *file, *path, "mesh file");
    if (!resolved) return;
    mesh.kind = MeshSpec::Kind::File;
    mesh.file = *resolved;
    mesh.reference = *path;
    mesh.where = yaml_.at(*file);
  } else {
    const auto index = yaml_.oneOf(*shape, {.what = "shape", .label = what + " shape"}, kShapeNames);
    if (!index) return;
    mesh.kind = kShapes[*index].kind;
    if (const auto size = YamlReader::child(node, "size")) {
      const auto v = yaml_.vector3(*size, what + " size");
      if (v && (v->array() <= 0).any()) yaml_.error(*size, what + " size must be positive");
      if (v) mesh.size = *v * units_.length;
    }
    positive("radius", mesh.radius);
    positive("length", mesh.length);
  }
  // A cylinder or capsule may be given by its end points instead of a placement: the natural way
  // to draw a link between two joints of a DH table.
  const auto from = YamlReader::child(node, "from");
  const auto to = YamlReader::child(node, "to");
  if (from || to) {
    if (!isLengthwise(mesh.kind) || !from || !to) {
      yaml_.error(from ? *from : *to, what + ": 'from' and 'to' go together, on a cylinder or a capsule");
      return;
    }
    for (const char* key : {"origin", "rpy", "axes", "length"})
      if (const auto n = YamlReader::child(node, key)) {
        yaml_.error(*n, what + " gives 'from' and 'to', which already place it: '" + key + "' is not needed");
        return;
      }
    const auto a = yaml_.vector3(*from, what + " from");
    const auto b = yaml_.vector3(*to, what + " to");
    if (!a || !b) return;
    const Eigen::Vector3d d = (*b - *a) * units_.length;
    if (d.norm() < 1e-12) {
      yaml_.error(*to, what + ": 'from' and 'to' are the same point");
      return;
    }
    mesh.length = d.norm();  // a capsule's from/to are the centres of its round ends
    mesh.attachment.X_LM = Eigen::Affine3d::Identity();
    mesh.attachment.X_LM.translation() = 0.5 * (*a + *b) * units_.length;
    mesh.attachment.X_LM.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
    if (!readColors(node, mesh.attachment, what)) return;
    if (const auto sc = YamlReader::child(node, "scale")) {
      yaml_.error(*sc, what + ": 'scale' applies to mesh files");
      return;
    }
    scene_.meshes.push_back(std::move(mesh));
    return;
  }
  YAML::Node frame;
  for (const char* key : {"origin", "rpy", "axes"})
    if (const auto n = YamlReader::child(node, key)) frame[key] = *n;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (frame.size() > 0) {
    // Reuse the frame reader on the placement keys of the mesh entry.
    const auto placed = readFrame(context_, frame, what);
    if (!placed) return;
    X = *placed;
  }
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  if (const auto s = YamlReader::child(node, "scale")) {
    if (s->IsSequence()) {
      const auto v = yaml_.vector3(*s, what + " scale");
      if (!v) return;
      scale = *v;
    } else {
      const auto v = yaml_.number(*s, what + " scale");
      if (!v) return;
      scale = Eigen::Vector3d::Constant(*v);
    }
    if ((scale.array() <= 0).any()) {
      yaml_.error(*s, what + " scale must be positive");
      return;
    }
  }
  // File coordinates are in the scene's length unit, times scale.
  if (mesh.kind == MeshSpec::Kind::File) scale *= units_.length;
  mesh.attachment.X_LM = Eigen::Affine3d(X.matrix());
  mesh.attachment.X_LM.linear() = mesh.attachment.X_LM.linear() * scale.asDiagonal();
  if (!readColors(node, mesh.attachment, what)) return;
  scene_.meshes.push_back(std::move(mesh));
}

void MeshReader::readMeshes() {
  for (std::size_t d = 0; d < context_.links.size(); ++d) {
    const LinkNodes& l = context_.links[d];
    if (!l.meshesNode) continue;
    const std::string what = "the meshes of link " + quote(l.name);
    if (!yaml_.expectSequence(*l.meshesNode, what)) continue;
    for (std::size_t m = 0; m < l.meshesNode->size(); ++m)
      readMesh((*l.meshesNode)[m], context_.tree.figureIndex[d], "mesh " + std::to_string(m + 1) + " of link " + quote(l.name));
  }
}



}  // namespace

std::optional<std::filesystem::path> resolveInputFile(ReaderContext& context, const YAML::Node& node,
                                                      const std::string& value, const std::string& what) {
  const PathRules rules{.folder = std::filesystem::absolute(context.file).parent_path(),
                        .folderName = "the scene's folder",
                        .rule = "scenes may read files only under their own folder",
                        .allowedPaths = context.options.allowedPaths,
                        .packages = context.packages};
  auto resolved = resolveFileReference(value, what, rules);
  if (auto* problem = std::get_if<PathProblem>(&resolved)) {
    context.yaml.error(node, problem->message, problem->notes);
    return std::nullopt;
  }
  return std::get<std::filesystem::path>(resolved);
}

void readMeshes(ReaderContext& context) { MeshReader(context).readMeshes(); }

std::optional<Eigen::Vector3f> readColor(ReaderContext& context, const YAML::Node& node, const std::string& what) {
  return MeshReader(context).readColor(node, what);
}


}  // namespace articula::scene::detail
