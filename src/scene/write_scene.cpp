// The scene writer: a Scene as YAML text that the scene reader turns back into the same figure,
// double for double.
#include "scene/write_scene.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "image/color.hpp"
#include "kinematics/state_vector.hpp"
#include "scene/names.hpp"

namespace articula::scene {
namespace {

namespace fs = std::filesystem;

// The shortest text that reads back as the same double (std::to_chars' guarantee): 0.089159 where
// 17 significant digits would say 0.089158999999999997.
std::string number(double value) {
  if (value == 0.0) value = 0.0;  // -0 reads back equal, but looks like a sign error
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// A colour component, linear RGB, as the shortest sRGB value that the reader turns back into the
// same float (0.2, where the float inverse gives 0.19999999).
std::string srgbComponent(float linear) {
  const double encoded = image::linearToSrgb(linear);
  char buffer[32];
  for (int digits = 1; digits <= 17; ++digits) {
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, encoded, std::chars_format::general, digits);
    double parsed = 0;
    std::from_chars(buffer, result.ptr, parsed);
    if (static_cast<float>(image::srgbToLinear(parsed)) == linear) return std::string(buffer, result.ptr);
  }
  return number(encoded);
}

std::string list(std::initializer_list<double> values) {
  std::string text = "[";
  for (const double v : values) text += (text.size() > 1 ? ", " : "") + number(v);
  return text + "]";
}

std::string vector3(const Eigen::Vector3d& v) { return list({v.x(), v.y(), v.z()}); }

// A YAML scalar for a name or a path: plain when that cannot be misread, else double-quoted.
std::string scalar(std::string_view text) {
  const bool plain = !text.empty() && text.find_first_of(":#{}[],&*!|>'\"%@`\\ \t") == std::string_view::npos &&
                     text.find_first_not_of("0123456789.+-eE") != std::string_view::npos &&
                     text != "true" && text != "false" && text != "null" && text != "yes" && text != "no" &&
                     text != "on" && text != "off" && text != "~";
  if (plain) return std::string(text);
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

// rpy angles whose kinematics::rpyRotation is R to within `tolerance` per entry (0: bit for bit),
// or nullopt. The extracted angles, and their neighbouring doubles (atan2 may land one ulp off the
// angle a URDF wrote), are tried.
std::optional<Eigen::Vector3d> rpyOf(const Eigen::Matrix3d& R, double tolerance) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  const kinematics::StateVector s = kinematics::stateVector(X);
  const Eigen::Vector3d angles(s.psi_x, s.theta_y, s.phi_z);
  for (int step = 0; step < 27; ++step) {
    Eigen::Vector3d a = angles;
    for (int k = 0, code = step; k < 3; ++k, code /= 3) {
      if (code % 3 == 1) a[k] = std::nextafter(a[k], -INFINITY);
      if (code % 3 == 2) a[k] = std::nextafter(a[k], INFINITY);
    }
    const Eigen::Matrix3d candidate = kinematics::rpyRotation(a.x(), a.y(), a.z());
    if ((candidate - R).cwiseAbs().maxCoeff() <= tolerance) return a;
  }
  return std::nullopt;
}

// The placement keys of a frame (origin, then rpy or axes), without braces; empty for the identity.
std::string frameKeys(const Eigen::Vector3d& p, const Eigen::Matrix3d& R, double tolerance) {
  std::string text;
  if (!p.isZero(0.0)) text += "origin: " + vector3(p);
  if (R != Eigen::Matrix3d::Identity()) {
    if (!text.empty()) text += ", ";
    if (const auto rpy = rpyOf(R, tolerance)) text += "rpy: " + vector3(*rpy);
    else text += "axes: [" + vector3(R.col(0)) + ", " + vector3(R.col(1)) + ", " + vector3(R.col(2)) + "]";
  }
  return text;
}

std::string frame(const Eigen::Isometry3d& X) { return "{" + frameKeys(X.translation(), X.linear(), 0.0) + "}"; }

bool isIdentity(const Eigen::Isometry3d& X) { return X.matrix() == Eigen::Matrix4d::Identity(); }

class SceneWriter {
 public:
  SceneWriter(const Scene& scene, const fs::path& outputFile)
      : scene_(scene), figure_(scene.figure), folder_(fs::absolute(outputFile).parent_path()) {}

  std::string write() {
    out_ << "# Written by 'articula import' from " << scene_.file.filename().string()
         << ": an editable scene whose figure poses as that file's, bit for bit.\n"
            "# Metres and radians, as URDF has them; joints in paired joint coordinates (outer_frame =\n"
            "# the URDF joint's origin).\n"
            "articula: 1\n"
            "units: {length: m, angle: rad}\n";
    writeFigure();
    writeAnimation();
    return out_.str();
  }

 private:
  void writeFigure();
  void writeJoint(int link);
  void writeMesh(const MeshSpec& mesh);
  void writeAnimation();
  std::string meshPath(const MeshSpec& mesh) const;

  const Scene& scene_;
  const kinematics::Figure& figure_;
  fs::path folder_;
  std::ostringstream out_;
};

void SceneWriter::writeFigure() {
  out_ << "figure:\n";
  if (!scene_.rootPosition.isZero(0.0) || !scene_.rootRpy.isZero(0.0))
    out_ << "  root: {" << (scene_.rootPosition.isZero(0.0) ? "" : "origin: " + vector3(scene_.rootPosition) + ", ")
         << "rpy: " << vector3(scene_.rootRpy) << "}\n";
  out_ << "  links:\n";
  for (int l = 0; l < figure_.linkCount(); ++l) {
    out_ << "    - name: " << scalar(figure_.name(l)) << "\n";
    if (l > 0) {
      out_ << "      parent: " << scalar(figure_.name(figure_.parent(l))) << "\n";
      writeJoint(l);
    } else if (!isIdentity(figure_.joint(0).X_PJ * figure_.joint(0).X_JL)) {
      throw InputError("import: the root link " + quote(figure_.name(0)) +
                       " is mounted off its base, which a YAML scene cannot say");
    }
    bool first = true;
    for (const MeshSpec& mesh : scene_.meshes) {
      if (mesh.attachment.link != l) continue;
      if (first) out_ << "      meshes:\n";
      first = false;
      writeMesh(mesh);
    }
  }
  out_ << "  end_effector: {link: " << scalar(figure_.name(scene_.endEffectorLink));
  if (!isIdentity(scene_.X_LT)) out_ << ", tool: " << frame(scene_.X_LT);
  out_ << "}\n";
}

void SceneWriter::writeJoint(int link) {
  const kinematics::Joint& joint = figure_.joint(link);
  const int j = figure_.jointIndex(link);
  out_ << "      joint:\n";
  if (j >= 0 && figure_.jointName(j) != figure_.name(link)) out_ << "        name: " << scalar(figure_.jointName(j)) << "\n";
  const bool continuous = j >= 0 && scene_.continuousJoint[static_cast<std::size_t>(j)];
  out_ << "        type: " << (continuous ? std::string("continuous") : std::string(kinematics::jointTraits(joint.type).name))
       << "\n";
  if (j >= 0) out_ << "        axis: " << vector3(joint.axis) << "\n";
  // X_JL is the identity for a URDF joint; any other is written as the inner frame, exact only to
  // rounding (the reader inverts it).
  if (!isIdentity(joint.X_PJ)) out_ << "        outer_frame: " << frame(joint.X_PJ) << "\n";
  if (!isIdentity(joint.X_JL)) out_ << "        inner_frame: " << frame(joint.X_JL.inverse(Eigen::Isometry)) << "\n";
  if (joint.offset != 0.0) out_ << "        offset: " << number(joint.offset) << "\n";
  if (joint.type == kinematics::JointType::Helical) out_ << "        pitch: " << number(joint.pitch) << "\n";
  if (const auto& limits = figure_.limits(link); limits && !continuous)
    out_ << "        limits: " << list({limits->lower, limits->upper}) << "\n";
  if (j >= 0) {
    if (const auto& mimic = figure_.mimic(j))
      out_ << "        mimic: {joint: " << scalar(figure_.jointName(mimic->link))
           << ", multiplier: " << number(mimic->multiplier) << ", offset: " << number(mimic->offset) << "}\n";
  }
}

std::string SceneWriter::meshPath(const MeshSpec& mesh) const {
  if (mesh.reference.starts_with("package://") || mesh.reference.starts_with("file://")) return mesh.reference;
  return mesh.file.lexically_relative(folder_).generic_string();
}

void SceneWriter::writeMesh(const MeshSpec& mesh) {
  std::string text;
  switch (mesh.kind) {
    case MeshSpec::Kind::File: text = "file: " + scalar(meshPath(mesh)); break;
    case MeshSpec::Kind::Box: text = "shape: box, size: " + vector3(mesh.size); break;
    case MeshSpec::Kind::Cylinder:
      text = "shape: cylinder, radius: " + number(mesh.radius) + ", length: " + number(mesh.length);
      break;
    case MeshSpec::Kind::Sphere: text = "shape: sphere, radius: " + number(mesh.radius); break;
    case MeshSpec::Kind::Capsule:
      text = "shape: capsule, radius: " + number(mesh.radius) + ", length: " + number(mesh.length);
      break;
  }
  // X_LM's linear part is R * diag(scale): the scale is each column's length, 1 when it is 1 to
  // rounding, so that an unscaled placement keeps its exact rotation.
  const Eigen::Matrix3d L = mesh.attachment.X_LM.linear();
  Eigen::Vector3d scale;
  for (int c = 0; c < 3; ++c) {
    scale[c] = L.col(c).norm();
    if (std::abs(scale[c] - 1.0) <= 1e-12) scale[c] = 1.0;
  }
  const Eigen::Matrix3d R = L * scale.cwiseInverse().asDiagonal();
  if (R.determinant() < 0)
    throw InputError("import: a mesh of link " + quote(figure_.name(mesh.attachment.link)) +
                     " is mirrored (a negative scale), which a YAML scene cannot give");
  // A scaled placement's rotation is exact only to rounding: rpy within that is as good.
  const std::string placement = frameKeys(mesh.attachment.X_LM.translation(), R, scale == Eigen::Vector3d::Ones() ? 0.0 : 1e-15);
  if (!placement.empty()) text += ", " + placement;
  if (scale != Eigen::Vector3d::Ones())
    text += ", scale: " + (scale.x() == scale.y() && scale.y() == scale.z() ? number(scale.x()) : vector3(scale));
  for (const auto& [key, color] : {std::pair{"color", mesh.attachment.color}, std::pair{"default_color", mesh.attachment.defaultColor}})
    if (color)
      text += std::string(", ") + key + ": [" + srgbComponent(color->x()) + ", " + srgbComponent(color->y()) + ", " +
              srgbComponent(color->z()) + "]";
  out_ << "        - {" << text << "}\n";
}

void SceneWriter::writeAnimation() {
  const auto& tracks = scene_.clip.tracks();
  if (tracks.empty()) return;  // a still figure: a YAML scene without animation is one
  if (scene_.rootRotation) throw InputError("import: the root's rotation track cannot be written");
  if (scene_.timing.start != 0.0) throw InputError("import: a clip that does not start at 0 cannot be written");
  const bool loop = scene_.timing.loop && scene_.timing.duration > 0;
  out_ << "animation:  # " << (scene_.file.extension() == ".urdf" ? "the joint sweep articula gives a URDF alone"
                                                                  : "the source scene's channels")
       << "\n  fps: " << number(scene_.timing.fps) << "\n  duration: " << number(scene_.timing.duration)
       << "\n  loop: " << (loop ? "true" : "false") << "\n  channels:\n";
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    const AnimatedChannel& channel = scene_.channels[i];
    const animation::ChannelSpec& spec = tracks[i].channel.spec();
    out_ << "    - {";
    if (channel.target.kind == ChannelTarget::Kind::Joint) out_ << "joint: " << scalar(channel.name);
    else out_ << "root: " << channel.name.substr(std::string_view("root.").size());
    out_ << ", interpolation: " << animation::name(spec.interpolation)
         << ", extrapolation: " << animation::name(spec.extrapolation) << ", keys: [";
    for (std::size_t k = 0; k < spec.keys.size(); ++k) {
      const animation::Key& key = spec.keys[k];
      out_ << (k ? ", " : "");
      const bool plain = !key.interpolation && !key.in && !key.out && key.tension == 0 && key.continuity == 0 &&
                         key.bias == 0;
      if (plain) {
        out_ << list({key.t, key.v});
        continue;
      }
      out_ << "{t: " << number(key.t) << ", v: " << number(key.v);
      if (key.interpolation) out_ << ", interpolation: " << animation::name(*key.interpolation);
      if (key.in) out_ << ", in: " << list({key.in->dt, key.in->dv});
      if (key.out) out_ << ", out: " << list({key.out->dt, key.out->dv});
      if (key.tension != 0) out_ << ", tension: " << number(key.tension);
      if (key.continuity != 0) out_ << ", continuity: " << number(key.continuity);
      if (key.bias != 0) out_ << ", bias: " << number(key.bias);
      out_ << "}";
    }
    out_ << "]}\n";
  }
}

}  // namespace

std::string sceneYaml(const Scene& scene, const fs::path& outputFile) { return SceneWriter(scene, outputFile).write(); }

}  // namespace articula::scene
