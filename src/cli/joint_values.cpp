// --joints: joint values by name or in order, in the scene's units, checked against the limits.
#include "cli/joint_values.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "kinematics/figure.hpp"
#include "scene/diagnostics.hpp"

namespace articula::cli {
namespace {

double parseValue(const std::string& part) {
  double v = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
  if (ec != std::errc() || end != part.data() + part.size() || !std::isfinite(v))
    throw InputError("--joints: '" + part + "' is not a finite number");
  return v;
}

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    parts.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  return parts;
}

// The joint variable a '--joints name=value' names, with the scene reader's rules: a joint by
// its own name, or by its link's when it has none; never a mimic.
int namedJoint(const std::string& name, const scene::Scene& s) {
  const kinematics::Figure& figure = s.figure;
  const int joint = figure.findJoint(name);
  if (joint < 0) {
    const int link = figure.findLink(name);
    if (link > 0 && figure.jointIndex(link) >= 0)
      throw InputError("--joints: " + scene::quote(name) + " is a link whose joint is named " +
                       scene::quote(figure.jointName(figure.jointIndex(link))));
    std::vector<std::string> names;
    for (int j = 0; j < figure.dof(); ++j) names.push_back(figure.jointName(j));
    throw InputError("--joints: unknown joint " + scene::quote(name) + scene::didYouMean(name, names));
  }
  if (const auto& mimic = figure.mimic(joint))
    throw InputError("--joints: " + scene::quote(name) + " is a mimic of " +
                     scene::quote(figure.jointName(mimic->link)) + ": give that joint instead");
  return joint;
}

}  // namespace

void applyJointValues(const std::string& text, const scene::Scene& s, std::vector<double>& q) {
  const kinematics::Figure& figure = s.figure;
  const std::vector<std::string> parts = splitList(text);
  std::vector<std::pair<int, double>> given;  // joint variable, value in the scene's units
  if (text.find('=') != std::string::npos) {
    for (const std::string& part : parts) {
      const std::size_t equals = part.find('=');
      if (equals == std::string::npos)
        throw InputError("--joints: '" + part + "' is not name=value (give every joint by name, or none)");
      const int joint = namedJoint(part.substr(0, equals), s);
      for (const auto& [j, v] : given)
        if (j == joint) throw InputError("--joints: " + scene::quote(figure.jointName(joint)) + " is given twice");
      given.emplace_back(joint, parseValue(part.substr(equals + 1)));
    }
  } else {
    std::vector<double> values;
    for (const std::string& part : parts) values.push_back(parseValue(part));
    const std::span<const int> independent = figure.independentJoints();
    if (values.size() != independent.size()) {
      std::string names, mimics;
      for (const int j : independent) names += (names.empty() ? "" : ", ") + figure.jointName(j);
      for (int j = 0; j < figure.dof(); ++j)
        if (figure.mimic(j)) mimics += (mimics.empty() ? "" : ", ") + figure.jointName(j);
      throw InputError("--joints: expected " + std::to_string(independent.size()) +
                       " values, one per joint in declaration order (" + names +
                       (mimics.empty() ? "" : "; mimic joints follow their source: " + mimics) + "), got " +
                       std::to_string(values.size()));
    }
    for (std::size_t i = 0; i < values.size(); ++i) given.emplace_back(independent[i], values[i]);
  }
  for (const auto& [j, value] : given) {
    const std::size_t index = static_cast<std::size_t>(j);
    const double internal = value * s.jointUnitScale[index];
    // The animation's rule (a key outside a joint's limits is an error), with its slack.
    if (const auto& limits = figure.limits(figure.linkOfJoint(j))) {
      const double slack = 1e-9 * std::max(1.0, std::abs(limits->upper - limits->lower));
      if (internal < limits->lower - slack || internal > limits->upper + slack) {
        const scene::Scene::FileUnit unit = s.unitOf({.kind = scene::ChannelTarget::Kind::Joint, .index = j});
        std::ostringstream m;
        m.precision(15);
        m << "--joints: " << figure.jointName(j) << " = " << value << " " << unit.name
          << " is outside its limits [" << limits->lower * unit.perInternal << ", "
          << limits->upper * unit.perInternal << "] " << unit.name;
        throw InputError(m.str());
      }
    }
    q[index] = internal;
  }
}

}  // namespace articula::cli
