// `articula pose`: the link poses and the end effector's state vector at one time, as JSON, from
// the scene's animation or from joint values given on the command line (by name or in order, in
// the scene's units, within the joints' limits; mimic joints follow their source).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <ostream>

#include "cli/commands.hpp"
#include "cli/joint_values.hpp"
#include "io/json.hpp"
#include "cli/run.hpp"
#include "common/error.hpp"
#include "pipeline/readings.hpp"
#include "pipeline/stage.hpp"
#include "kinematics/figure.hpp"
#include "scene/diagnostics.hpp"
#include "scene/scene.hpp"

namespace articula::cli {
namespace {

void unitsObject(std::ostream& out, const std::string& length, const std::string& angle) {
  out << "{\"length\": ";
  io::json::string(out, length);
  out << ", \"angle\": ";
  io::json::string(out, angle);
  out << '}';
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
    applyJointValues(*options.joints, s, q);
    kinematics::applyMimics(figure, q);
    pipeline::poseWithJoints(s, options.time, q, X_WL);
  }

  // What the numbers below are in (always SI), and the scene's units, which --joints takes.
  out << "{\"time\": ";
  io::json::number(out, options.time);
  out << ",\n \"units\": ";
  unitsObject(out, "m", "rad");
  out << ", \"scene_units\": ";
  unitsObject(out, s.lengthUnit, s.angleUnit);
  out << ",\n \"joints\": {";
  for (int j = 0; j < figure.dof(); ++j) {
    out << (j ? ", " : "");
    io::json::string(out, figure.jointName(j));
    out << ": ";
    io::json::number(out, q[static_cast<std::size_t>(j)]);
  }
  out << "},\n \"mimics\": {";
  bool first = true;
  for (int j = 0; j < figure.dof(); ++j) {
    if (const auto& mimic = figure.mimic(j)) {
      out << (first ? "" : ", ");
      first = false;
      io::json::string(out, figure.jointName(j));
      out << ": {\"of\": ";
      io::json::string(out, figure.jointName(mimic->link));
      out << ", \"multiplier\": ";
      io::json::number(out, mimic->multiplier);
      out << ", \"offset\": ";
      io::json::number(out, mimic->offset);
      out << '}';
    }
  }
  out << "},\n \"links\": [";
  for (int l = 0; l < figure.linkCount(); ++l) {
    out << (l ? ",\n   " : "\n   ") << "{\"name\": ";
    io::json::string(out, figure.name(l));
    out << ", \"parent\": ";
    if (figure.parent(l) < 0) out << "null";
    else io::json::string(out, figure.name(figure.parent(l)));
    out << ", \"world\": ";
    io::json::matrix(out, X_WL[static_cast<std::size_t>(l)]);
    out << '}';
  }
  const Eigen::Isometry3d X_WE = pipeline::endEffectorPose(s, X_WL);
  const kinematics::StateVector sv = pipeline::endEffectorState(s, X_WL);
  out << "],\n \"end_effector\": {\"link\": ";
  io::json::string(out, figure.name(s.endEffectorLink));
  out << ", \"world\": ";
  io::json::matrix(out, X_WE);
  out << ", \"state\": [";
  const double state[] = {sv.p.x(), sv.p.y(), sv.p.z(), sv.psi_x, sv.theta_y, sv.phi_z};
  for (int i = 0; i < 6; ++i) {
    if (i) out << ", ";
    io::json::number(out, state[i]);
  }
  out << "]}}\n";
  return kOk;
}

}  // namespace articula::cli
