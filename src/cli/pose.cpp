// `articula pose`: the link poses and the end effector's state vector at one time, as JSON, from
// the scene's animation or from joint values given on the command line.
#include <charconv>
#include <ostream>

#include "cli/commands.hpp"
#include "cli/json.hpp"
#include "cli/run.hpp"
#include "common/error.hpp"
#include "pipeline/readings.hpp"
#include "pipeline/stage.hpp"
#include "scene/scene.hpp"

namespace articula::cli {
namespace {

std::vector<double> parseJointValues(const std::string& text, const scene::Scene& s) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string part = text.substr(start, comma - start);
    double v = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (ec != std::errc() || end != part.data() + part.size() || !std::isfinite(v))
      throw InputError("--joints: '" + part + "' is not a finite number");
    values.push_back(v);
    start = comma + 1;
  }
  const int dof = s.figure.dof();
  if (static_cast<int>(values.size()) != dof) {
    std::string names;
    for (int j = 0; j < dof; ++j) names += (j ? ", " : "") + s.figure.name(s.figure.linkOfJoint(j));
    throw InputError("--joints: expected " + std::to_string(dof) + " values, one per joint in declaration order (" +
                     names + "), got " + std::to_string(values.size()));
  }
  for (std::size_t j = 0; j < values.size(); ++j) values[j] *= s.jointUnitScale[j];
  return values;
}

}  // namespace

int poseCommand(const PoseOptions& options, std::ostream& out) {
  if (!std::isfinite(options.time)) throw InputError("--time must be a finite number of seconds");
  const scene::Scene s = scene::loadScene(options.scene, loadOptions(options.input));
  const kinematics::Figure& figure = s.figure;
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  pipeline::poseAt(s, options.time, q, X_WL);
  if (options.joints) {
    q = parseJointValues(*options.joints, s);
    pipeline::poseWithJoints(s, options.time, q, X_WL);
  }

  out << "{\"time\": ";
  json::number(out, options.time);
  out << ",\n \"joints\": {";
  for (int j = 0; j < figure.dof(); ++j) {
    out << (j ? ", " : "");
    json::string(out, figure.name(figure.linkOfJoint(j)));
    out << ": ";
    json::number(out, q[static_cast<std::size_t>(j)]);
  }
  out << "},\n \"links\": [";
  for (int l = 0; l < figure.linkCount(); ++l) {
    out << (l ? ",\n   " : "\n   ") << "{\"name\": ";
    json::string(out, figure.name(l));
    out << ", \"parent\": ";
    if (figure.parent(l) < 0) out << "null";
    else json::string(out, figure.name(figure.parent(l)));
    out << ", \"world\": ";
    json::matrix(out, X_WL[static_cast<std::size_t>(l)]);
    out << '}';
  }
  const Eigen::Isometry3d X_WE = pipeline::endEffectorPose(s, X_WL);
  const kinematics::StateVector sv = pipeline::endEffectorState(s, X_WL);
  out << "],\n \"end_effector\": {\"link\": ";
  json::string(out, figure.name(s.endEffectorLink));
  out << ", \"world\": ";
  json::matrix(out, X_WE);
  out << ", \"state\": [";
  const double state[] = {sv.p.x(), sv.p.y(), sv.p.z(), sv.psi_x, sv.theta_y, sv.phi_z};
  for (int i = 0; i < 6; ++i) {
    if (i) out << ", ";
    json::number(out, state[i]);
  }
  out << "]}}\n";
  return kOk;
}

}  // namespace articula::cli
