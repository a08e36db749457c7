#include "pipeline/sidecar.hpp"

#include <optional>
#include <sstream>

#include "image/passes.hpp"
#include "io/json.hpp"
#include "kinematics/joint_type.hpp"

namespace articula::pipeline {
namespace {

using io::json::number;
using io::json::string;

std::string_view unitOf(kinematics::JointVariable variable) {
  switch (variable) {
    case kinematics::JointVariable::Angle: return "rad";
    case kinematics::JointVariable::Length: return "m";
    case kinematics::JointVariable::None: break;  // a fixed joint has no variable
  }
  return "";
}

void pixel(std::ostream& out, const std::optional<Eigen::Vector2d>& p) {
  if (!p) {
    out << "null";
    return;
  }
  out << '[';
  number(out, p->x());
  out << ", ";
  number(out, p->y());
  out << ']';
}

}  // namespace

Sidecar::Sidecar(const scene::Scene& scene, const FrameOutputs& outputs, int width, int height, std::string stamp,
                 std::string camera)
    : outputs_(outputs), width_(width), height_(height), stamp_(std::move(stamp)), camera_(std::move(camera)) {
  const kinematics::Figure& figure = scene.figure;
  for (int l = 0; l < figure.linkCount(); ++l) links_.push_back(figure.name(l));
  for (int j = 0; j < figure.dof(); ++j)
    joints_.push_back({figure.jointName(j),
                       std::string(unitOf(kinematics::jointTraits(figure.joint(figure.linkOfJoint(j)).type).variable))});
}

std::string Sidecar::json(const RenderedFrame& frame) const {
  using render::Pass;
  const OutputSettings& settings = outputs_.settings();
  const bool ids = settings.passes.has(Pass::Ids);
  std::ostringstream out;
  out << "{\"articula\": ";
  string(out, stamp_);
  out << ",\n \"frame\": " << frame.frame << ", \"time\": ";
  number(out, frame.time);
  out << ", \"image\": {\"width\": " << width_ << ", \"height\": " << height_ << "},\n \"files\": {";
  bool first = true;
  // Relative to the sidecar's folder, so a copied folder of frames still finds its files.
  const std::filesystem::path folder = outputs_.path(frame.frame, FileKind::Sidecar).parent_path();
  for (const FrameFile& file : outputs_.files(frame.frame)) {
    if (file.kind == FileKind::Sidecar) continue;
    out << (first ? "" : ", ");
    first = false;
    string(out, name(file.kind));
    out << ": ";
    string(out, file.path.lexically_relative(folder.empty() ? "." : folder).generic_string());
  }
  out << "},\n \"conventions\": {\"units\": \"metres, radians, seconds\", "
         "\"camera_frame\": \"OpenCV: x right, y down, z forward along the view\", "
         "\"pixels\": \"pixel (i, j) is column i from the left, row j from the top, its centre at (i, j)\", "
         "\"poses\": \"4x4 row-major: A_from_B maps coordinates in B to coordinates in A\"},\n";

  const geometry::Intrinsics k = geometry::intrinsics(frame.camera, width_, height_);
  const Eigen::Isometry3d X_WC = geometry::cameraPose(frame.camera);
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  out << " \"camera\": {\"name\": ";
  string(out, camera_);
  out << ", \"projection\": " << (k.orthographic ? "\"orthographic\"" : "\"perspective\"");
  out << ", \"fx\": ";
  number(out, k.fx);
  out << ", \"fy\": ";
  number(out, k.fy);
  out << ", \"cx\": ";
  number(out, k.cx);
  out << ", \"cy\": ";
  number(out, k.cy);
  out << ", \"K\": ";
  if (k.orthographic)
    out << "null";
  else
    io::json::matrix(out, k.matrix());
  out << ",\n            \"world_from_camera\": ";
  io::json::matrix(out, X_WC);
  out << "},\n";

  out << " \"depth\": ";
  if (settings.passes.has(Pass::Depth)) {
    out << "{\"kind\": \"planar\", \"format\": ";
    string(out, settings.depthFormat == DepthFormat::Exr ? "exr32" : "png16");
    out << ", \"metres_per_unit\": ";
    number(out, settings.depthFormat == DepthFormat::Exr ? 1.0 : settings.depthScale);
    out << ", \"nothing\": 0}";
  } else {
    out << "null";
  }
  out << ",\n \"ids\": ";
  if (ids) {
    out << "{\"background\": 0, \"links\": {";
    for (std::size_t l = 0; l < links_.size(); ++l) {
      out << (l ? ", " : "") << '"' << l + 1 << "\": ";
      string(out, links_[l]);
    }
    out << "}}";
  } else {
    out << "null";
  }
  out << ",\n \"normals\": ";
  if (settings.passes.has(Pass::Normals))
    out << "{\"frame\": \"camera (OpenCV axes)\", \"encoding\": \"round((n + 1) / 2 * 65535) per channel\", "
           "\"nothing\": [0, 0, 0]}";
  else
    out << "null";

  out << ",\n \"joints\": [";
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    out << (j ? ",\n   " : "\n   ") << "{\"name\": ";
    string(out, joints_[j].name);
    out << ", \"value\": ";
    number(out, j < frame.q.size() ? frame.q[j] : 0.0);
    out << ", \"unit\": ";
    string(out, joints_[j].unit);
    out << '}';
  }
  out << "],\n \"links\": [";
  const std::vector<std::optional<image::PixelBox>> boxes =
      ids ? image::idBoxes(frame.images.ids, static_cast<int>(links_.size()))
          : std::vector<std::optional<image::PixelBox>>{};
  for (std::size_t l = 0; l < links_.size() && l < frame.X_WL.size(); ++l) {
    const Eigen::Isometry3d& X_WL = frame.X_WL[l];
    const Eigen::Isometry3d X_CL = X_CW * X_WL;
    out << (l ? ",\n   " : "\n   ") << "{\"name\": ";
    string(out, links_[l]);
    if (ids) out << ", \"id\": " << l + 1;
    out << ",\n    \"world_from_link\": ";
    io::json::matrix(out, X_WL);
    out << ",\n    \"camera_from_link\": ";
    io::json::matrix(out, X_CL);
    out << ",\n    \"origin_px\": ";
    pixel(out, geometry::projectToPixel(k, X_CL.translation()));
    if (ids) {
      out << ", \"bbox\": ";
      if (const std::optional<image::PixelBox>& box = boxes[l])
        out << '[' << box->x0 << ", " << box->y0 << ", " << box->x1 << ", " << box->y1 << ']';
      else
        out << "null";
    }
    out << '}';
  }
  out << "]}\n";
  return out.str();
}

}  // namespace articula::pipeline
