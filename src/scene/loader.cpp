// The scene loader: YAML text -> validated Scene. Every error is located and collected; the load
// stops at the end of a stage (figure, animation, meshes) when that stage had errors, so later
// checks never run on half-built data.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <map>
#include <numbers>
#include <set>
#include <sstream>

#include "image/color.hpp"
#include "kinematics/dh.hpp"
#include "kinematics/state_vector.hpp"
#include "scene/scene.hpp"
#include "scene/yaml_reader.hpp"

namespace articula::scene {
namespace {

using detail::YamlReader;
using kinematics::JointType;

// How far a frame's written axes may be from orthonormal (the three axes of `axes:`); a joint axis
// is held to the kinematics core's own kinematics::kAxisUnitTolerance.
constexpr double kFrameTolerance = 1e-6;

struct Units {
  double length = 1.0;  // metres per file unit
  double angle = std::numbers::pi / 180.0;  // radians per file unit
  std::string lengthName = "m";
  std::string angleName = "deg";
};

// One link as declared, before the figure is built.
struct LinkDecl {
  std::string name;
  YAML::Node node;
  YAML::Node nameNode;
  std::optional<YAML::Node> parentNode;
  std::optional<YAML::Node> jointNode;
  std::optional<YAML::Node> meshesNode;
  int parent = -1;  // declaration index
};

struct RawChannel {
  ChannelTarget target;
  std::string name;
  YAML::Node where;
  animation::ChannelSpec spec;
  std::vector<YAML::Node> keyNodes;    // each key, for errors about its time
  std::vector<YAML::Node> valueNodes;  // each key's value, for errors about the value
  bool fromKeyframes = false;
};

class Loader {
 public:
  Loader(std::string_view text, std::filesystem::path file, const LoadOptions& options)
      : text_(text), file_(std::move(file)), options_(options) {
    // A UTF-8 byte order mark is not part of the text: yaml-cpp skips it, so do the messages.
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") text_.remove_prefix(3);
  }

  Scene load();

 private:
  Scene loadStages();
  [[noreturn]] void fail() {
    throw SceneError(formatDiagnostics(file_.string(), text_, r_.diagnostics()), r_.diagnostics());
  }
  void stopIfFailed() {
    if (r_.failed()) fail();
  }

  void readUnits(const YAML::Node& root);
  std::optional<Eigen::Isometry3d> readFrame(const YAML::Node& node, const std::string& what);
  std::optional<Eigen::Matrix3d> readAxes(const YAML::Node& node, const std::string& what);
  void readFigure(const YAML::Node& figure);
  std::optional<kinematics::LinkSpec> readJoint(const LinkDecl& link, const YAML::Node& joint,
                                                std::optional<std::string> convention,
                                                const std::optional<YAML::Node>& conventionNode);
  void readEndEffector(const YAML::Node& node);
  void readAnimation(const YAML::Node& node);
  std::optional<ChannelTarget> readTarget(const YAML::Node& node, std::string_view name, std::string_view what);
  double targetScale(const ChannelTarget& target) const;
  std::optional<animation::Key> readKey(const YAML::Node& node, double valueScale, const std::string& what);
  void finishChannels(std::vector<RawChannel>& raw, const YAML::Node& animationNode);
  void readMeshes();
  void readMesh(const YAML::Node& node, int link, const std::string& what);
  std::optional<std::filesystem::path> resolveMeshPath(const YAML::Node& node, const std::string& value);
  void readCamera(const YAML::Node& node);
  std::optional<Eigen::Vector3f> readColor(const YAML::Node& node, const std::string& what);

  std::string_view text_;
  std::filesystem::path file_;
  const LoadOptions& options_;
  YamlReader r_;
  Units units_;
  Scene scene_;
  std::vector<LinkDecl> links_;
  std::vector<int> order_;  // figure index -> declaration index
  std::vector<int> figureIndex_;  // declaration index -> figure index
};

std::string quote(const std::string& s) { return "'" + s + "'"; }

Scene Loader::load() {
  try {
    return loadStages();
  } catch (const YamlReader::TooManyErrors&) {
    fail();
  }
}

Scene Loader::loadStages() {
  const std::optional<YAML::Node> parsed = r_.parse(text_);
  if (!parsed) fail();
  const YAML::Node& root = *parsed;
  if (!root.IsDefined() || root.IsNull()) {
    r_.error(SourceLocation{}, "the file is empty: a scene needs at least 'articula: 1' and a 'figure'");
    fail();
  }
  if (!r_.expectMap(root, "the scene", {"articula", "units", "figure", "animation", "camera"})) fail();

  if (const auto version = r_.required(root, "articula", "the scene")) {
    if (const auto v = r_.number(*version, "'articula' (the format version)"); v && *v != 1.0)
      r_.error(*version, "unsupported format version " + version->Scalar() + " (this articula reads version 1)");
  }
  readUnits(root);
  stopIfFailed();
  scene_.lengthUnit = units_.lengthName;
  scene_.angleUnit = units_.angleName;
  scene_.lengthScale = units_.length;
  scene_.angleScale = units_.angle;

  scene_.file = file_;
  scene_.text = std::string(text_);
  scene_.name = file_.stem().string();
  if (const auto figure = r_.required(root, "figure", "the scene")) readFigure(*figure);
  stopIfFailed();

  const std::optional<YAML::Node> animationNode = YamlReader::child(root, "animation");
  readAnimation(animationNode ? *animationNode : YAML::Node());
  stopIfFailed();

  readMeshes();
  if (const auto camera = YamlReader::child(root, "camera")) readCamera(*camera);
  stopIfFailed();
  return std::move(scene_);
}

void Loader::readUnits(const YAML::Node& root) {
  const auto node = YamlReader::child(root, "units");
  if (!node || !r_.expectMap(*node, "'units'", {"length", "angle"})) return;
  if (const auto length = YamlReader::child(*node, "length")) {
    const auto name = r_.string(*length, "'units.length'");
    if (name == "m") units_.length = 1.0;
    else if (name == "cm") units_.length = 0.01;
    else if (name == "mm") units_.length = 0.001;
    else if (name) r_.error(*length, "unknown length unit " + quote(*name) + " (use m, cm or mm)");
    if (name) units_.lengthName = *name;
  }
  if (const auto angle = YamlReader::child(*node, "angle")) {
    const auto name = r_.string(*angle, "'units.angle'");
    if (name == "deg") units_.angle = std::numbers::pi / 180.0;
    else if (name == "rad") units_.angle = 1.0;
    else if (name) r_.error(*angle, "unknown angle unit " + quote(*name) + " (use deg or rad)");
    if (name) units_.angleName = *name;
  }
}

std::optional<Eigen::Matrix3d> Loader::readAxes(const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3) {
    r_.error(node, what + " axes must be a list of three axis vectors [i, j, k], not " +
                       (node.IsSequence() ? "a list of " + std::to_string(node.size())
                                          : detail::describe(node)));
    return std::nullopt;
  }
  Eigen::Matrix3d R;
  const char* names[] = {"i", "j", "k"};
  for (int c = 0; c < 3; ++c) {
    const auto v = r_.vector3(node[static_cast<std::size_t>(c)], what + " axis " + names[c]);
    if (!v) return std::nullopt;
    R.col(c) = *v;
  }
  for (int c = 0; c < 3; ++c) {
    const double norm = R.col(c).norm();
    if (std::abs(norm - 1.0) > kFrameTolerance) {
      std::ostringstream m;
      m.precision(9);
      m << what << " axis " << names[c] << " has length " << norm << ", not 1 (within 1e-6)";
      r_.error(node[static_cast<std::size_t>(c)], m.str());
      return std::nullopt;
    }
  }
  const double ij = R.col(0).dot(R.col(1)), jk = R.col(1).dot(R.col(2)), ki = R.col(2).dot(R.col(0));
  if (std::abs(ij) > kFrameTolerance || std::abs(jk) > kFrameTolerance || std::abs(ki) > kFrameTolerance) {
    std::ostringstream m;
    m.precision(9);
    m << what << " axes are not orthogonal (i.j = " << ij << ", j.k = " << jk << ", k.i = " << ki << ")";
    r_.error(node, m.str());
    return std::nullopt;
  }
  if (R.determinant() < 0) {
    r_.error(node, what + " axes are left-handed (i x j = -k): a rotation needs a right-handed frame");
    return std::nullopt;
  }
  return R;
}

std::optional<Eigen::Isometry3d> Loader::readFrame(const YAML::Node& node, const std::string& what) {
  if (!r_.expectMap(node, what, {"origin", "axes", "rpy"})) return std::nullopt;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  bool ok = true;
  if (const auto origin = YamlReader::child(node, "origin")) {
    const auto p = r_.vector3(*origin, what + " origin");
    if (p) X.translation() = *p * units_.length;
    ok = ok && p.has_value();
  }
  const auto axes = YamlReader::child(node, "axes");
  const auto rpy = YamlReader::child(node, "rpy");
  if (axes && rpy) {
    r_.error(*rpy, what + " gives both 'axes' and 'rpy': give one rotation");
    return std::nullopt;
  }
  if (axes) {
    const auto R = readAxes(*axes, what);
    if (R) X.linear() = *R;
    ok = ok && R.has_value();
  } else if (rpy) {
    const auto a = r_.vector3(*rpy, what + " rpy");
    if (a) X.linear() = kinematics::rpyRotation(a->x() * units_.angle, a->y() * units_.angle, a->z() * units_.angle);
    ok = ok && a.has_value();
  }
  if (!ok) return std::nullopt;
  return X;
}

void Loader::readFigure(const YAML::Node& figure) {
  if (!r_.expectMap(figure, "'figure'", {"dh_convention", "links", "root", "end_effector"})) return;
  std::optional<std::string> convention;
  const std::optional<YAML::Node> conventionNode = YamlReader::child(figure, "dh_convention");
  if (conventionNode) {
    convention = r_.string(*conventionNode, "'figure.dh_convention'");
    if (convention && *convention != "modified" && *convention != "standard") {
      r_.error(*conventionNode, "unknown DH convention " + quote(*convention) +
                                    " (use 'modified' for Craig's, 'standard' for Denavit-Hartenberg's distal form)");
      convention.reset();
    }
  }
  if (const auto root = YamlReader::child(figure, "root")) {
    if (const auto X = readFrame(*root, "'figure.root'")) {
      scene_.rootPosition = X->translation();
      const kinematics::StateVector s = kinematics::stateVector(*X);
      scene_.rootRpy = {s.psi_x, s.theta_y, s.phi_z};
    }
  }

  const auto linksNode = r_.required(figure, "links", "'figure'");
  if (!linksNode || !r_.expectSequence(*linksNode, "'figure.links'")) return;
  if (linksNode->size() == 0) {
    r_.error(*linksNode, "'figure.links' is empty: a figure needs at least one link");
    return;
  }

  // Pass 1: names.
  std::map<std::string, int> byName;
  for (std::size_t i = 0; i < linksNode->size(); ++i) {
    const YAML::Node node = (*linksNode)[i];
    LinkDecl decl;
    decl.node = node;
    const std::string what = "link " + std::to_string(i + 1);
    if (!r_.expectMap(node, what, {"name", "parent", "joint", "meshes"})) {
      links_.push_back(decl);
      continue;
    }
    if (const auto name = r_.required(node, "name", what)) {
      decl.nameNode = *name;
      if (const auto s = r_.string(*name, what + " name")) {
        if (s->empty()) r_.error(*name, what + " has an empty name");
        decl.name = *s;
        if (const auto [it, inserted] = byName.emplace(*s, static_cast<int>(i)); !inserted) {
          r_.error(*name, "duplicate link name " + quote(*s),
                   {"the first link named " + quote(*s) + " is at line " +
                    std::to_string(r_.at(links_[static_cast<std::size_t>(it->second)].nameNode).line)});
        }
      }
    }
    decl.parentNode = YamlReader::child(node, "parent");
    decl.jointNode = YamlReader::child(node, "joint");
    decl.meshesNode = YamlReader::child(node, "meshes");
    links_.push_back(decl);
  }
  if (r_.failed()) return;

  // Pass 2: parents. The first link is the root; an omitted parent is the link declared before.
  std::vector<std::string> names;
  for (const LinkDecl& l : links_) names.push_back(l.name);
  for (std::size_t i = 0; i < links_.size(); ++i) {
    LinkDecl& l = links_[i];
    if (l.parentNode) {
      const auto parentName = r_.string(*l.parentNode, "the parent of link " + quote(l.name));
      if (!parentName) continue;
      const auto it = byName.find(*parentName);
      if (it == byName.end()) {
        std::string m = "unknown parent link " + quote(*parentName) + " of link " + quote(l.name);
        const std::string s = closestMatch(*parentName, names);
        if (!s.empty()) m += " (did you mean " + quote(s) + "?)";
        r_.error(*l.parentNode, m);
        continue;
      }
      if (it->second == static_cast<int>(i)) {
        r_.error(*l.parentNode, "link " + quote(l.name) + " cannot be its own parent");
        continue;
      }
      l.parent = it->second;
    } else if (i > 0) {
      l.parent = static_cast<int>(i) - 1;
    }
  }
  if (r_.failed()) return;
  if (links_[0].parent >= 0) {
    r_.error(*links_[0].parentNode, "the first link " + quote(links_[0].name) +
                                        " is the root and has no parent; place it in the world with 'figure.root'");
    return;
  }
  // Cycles: walk up from every link not yet known to reach the root, marking the path; meeting
  // the path itself again is a cycle. Linear in the number of links.
  {
    enum : char { kUnseen, kOnPath, kReachesRoot };
    std::vector<char> state(links_.size(), kUnseen);
    std::vector<int> path;
    for (std::size_t i = 0; i < links_.size(); ++i) {
      path.clear();
      int at = static_cast<int>(i);
      while (at >= 0 && state[static_cast<std::size_t>(at)] == kUnseen) {
        state[static_cast<std::size_t>(at)] = kOnPath;
        path.push_back(at);
        at = links_[static_cast<std::size_t>(at)].parent;
      }
      if (at >= 0 && state[static_cast<std::size_t>(at)] == kOnPath) {
        // The cycle is the path from `at` on. Report it at its first member in declaration order
        // that names a parent (a cycle needs one: an omitted parent points to an earlier link).
        const auto first = std::find(path.begin(), path.end(), at);
        std::vector<int> cycle(first, path.end());
        int reported = -1;
        for (const int c : cycle)
          if (links_[static_cast<std::size_t>(c)].parentNode && (reported < 0 || c < reported))
            reported = c;
        const auto start = std::find(cycle.begin(), cycle.end(), reported);
        std::rotate(cycle.begin(), start, cycle.end());
        std::string chain;
        for (const int c : cycle) chain += links_[static_cast<std::size_t>(c)].name + " -> ";
        chain += links_[static_cast<std::size_t>(reported)].name;
        r_.error(*links_[static_cast<std::size_t>(reported)].parentNode,
                 "link " + quote(links_[static_cast<std::size_t>(reported)].name) +
                     " is part of a cycle of parents: a figure must be a tree",
                 {"the cycle, each link followed by its parent: " + chain});
        return;
      }
      for (const int p : path) state[static_cast<std::size_t>(p)] = kReachesRoot;
    }
  }

  // Parent-before-child order, stable with respect to declaration order.
  figureIndex_.assign(links_.size(), -1);
  std::vector<std::vector<int>> children(links_.size());
  for (std::size_t i = 1; i < links_.size(); ++i) children[static_cast<std::size_t>(links_[i].parent)].push_back(static_cast<int>(i));
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int at = stack.back();
    stack.pop_back();
    figureIndex_[static_cast<std::size_t>(at)] = static_cast<int>(order_.size());
    order_.push_back(at);
    const auto& c = children[static_cast<std::size_t>(at)];
    for (auto it = c.rbegin(); it != c.rend(); ++it) stack.push_back(*it);
  }
  // A depth-first order puts a link's subtree before its next sibling; joint variables are
  // numbered in that order, which is declaration order for chains and for trees declared top-down.

  std::vector<kinematics::LinkSpec> specs;
  for (const int d : order_) {
    const LinkDecl& l = links_[static_cast<std::size_t>(d)];
    kinematics::LinkSpec spec;
    spec.name = l.name;
    spec.parent = l.parent < 0 ? -1 : figureIndex_[static_cast<std::size_t>(l.parent)];
    if (d == 0) {
      if (l.jointNode)
        r_.error(*l.jointNode, "the root link " + quote(l.name) +
                                   " has no joint; place it in the world with 'figure.root'");
    } else if (!l.jointNode) {
      r_.error(l.node, "link " + quote(l.name) + " needs a 'joint' to its parent " +
                           quote(links_[static_cast<std::size_t>(l.parent)].name) + " (use type: fixed for a rigid attachment)");
    } else if (auto joint = readJoint(l, *l.jointNode, convention, conventionNode)) {
      joint->name = spec.name;
      joint->parent = spec.parent;
      spec = std::move(*joint);
    }
    specs.push_back(std::move(spec));
  }
  if (r_.failed()) return;
  scene_.figure = kinematics::Figure(std::move(specs));
  scene_.jointUnitScale.resize(static_cast<std::size_t>(scene_.figure.dof()));
  for (int j = 0; j < scene_.figure.dof(); ++j) {
    const JointType type = scene_.figure.joint(scene_.figure.linkOfJoint(j)).type;
    scene_.jointUnitScale[static_cast<std::size_t>(j)] = type == JointType::Prismatic ? units_.length : units_.angle;
  }
  scene_.endEffectorLink = figureIndex_.back();
  if (const auto ee = YamlReader::child(figure, "end_effector")) readEndEffector(*ee);
}

std::optional<kinematics::LinkSpec> Loader::readJoint(const LinkDecl& link, const YAML::Node& joint,
                                                      std::optional<std::string> convention,
                                                      const std::optional<YAML::Node>& conventionNode) {
  const std::string what = "the joint of link " + quote(link.name);
  if (!r_.expectMap(joint, what, {"type", "dh", "axis", "outer_frame", "inner_frame", "offset", "limits"}))
    return std::nullopt;
  kinematics::LinkSpec spec;
  const auto typeNode = r_.required(joint, "type", what);
  if (!typeNode) return std::nullopt;
  const auto typeName = r_.string(*typeNode, what + " type");
  if (!typeName) return std::nullopt;
  JointType type;
  if (*typeName == "revolute") type = JointType::Revolute;
  else if (*typeName == "prismatic") type = JointType::Prismatic;
  else if (*typeName == "fixed") type = JointType::Fixed;
  else {
    std::string m = "unknown joint type " + quote(*typeName) + " in " + what;
    const std::string s = closestMatch(*typeName, {"revolute", "prismatic", "fixed"});
    m += s.empty() ? " (use revolute, prismatic or fixed)" : " (did you mean " + quote(s) + "?)";
    r_.error(*typeNode, m);
    return std::nullopt;
  }
  const double jointScale = type == JointType::Prismatic ? units_.length : units_.angle;
  double offset = 0;
  if (const auto o = YamlReader::child(joint, "offset")) {
    if (type == JointType::Fixed) {
      r_.error(*o, what + " is fixed: 'offset' has no joint variable to add to");
      return std::nullopt;
    }
    const auto v = r_.number(*o, what + " offset");
    if (!v) return std::nullopt;
    offset = *v * jointScale;
  }
  if (const auto limits = YamlReader::child(joint, "limits")) {
    if (type == JointType::Fixed) {
      r_.error(*limits, what + " is fixed: it has no joint variable to limit");
      return std::nullopt;
    }
    const auto v = r_.numbers(*limits, 2, what + " limits [lower, upper]");
    if (!v) return std::nullopt;
    if ((*v)[0] >= (*v)[1]) {
      r_.error(*limits, what + " limits: the lower limit must be below the upper one");
      return std::nullopt;
    }
    spec.limits = kinematics::JointLimits{(*v)[0] * jointScale, (*v)[1] * jointScale};
  }

  const auto dh = YamlReader::child(joint, "dh");
  const auto axis = YamlReader::child(joint, "axis");
  const auto outer = YamlReader::child(joint, "outer_frame");
  const auto inner = YamlReader::child(joint, "inner_frame");
  if (dh) {
    if (axis || outer || inner) {
      r_.error(axis ? *axis : (outer ? *outer : *inner),
               what + " mixes 'dh' with paired joint coordinates (axis, outer_frame, inner_frame): use one form");
      return std::nullopt;
    }
    if (!convention) {
      if (!conventionNode)
        r_.error(*dh, what + " uses 'dh' but the figure names no DH convention",
                 {"add 'dh_convention: modified' (Craig, as in the lecture) or 'dh_convention: standard' "
                  "(distal, as in Universal Robots' tables) to 'figure'"});
      return std::nullopt;
    }
    if (!r_.expectMap(*dh, what + " dh", {"a", "alpha", "d", "theta"})) return std::nullopt;
    kinematics::DhRow row;
    bool ok = true;
    auto read = [&](const char* key, double scale, double& out) {
      if (const auto n = YamlReader::child(*dh, key)) {
        const auto v = r_.number(*n, what + " dh " + key);
        if (v) out = *v * scale;
        ok = ok && v.has_value();
      }
    };
    read("a", units_.length, row.a);
    read("alpha", units_.angle, row.alpha);
    read("d", units_.length, row.d);
    read("theta", units_.angle, row.theta);
    if (!ok) return std::nullopt;
    const JointType motion = type == JointType::Fixed ? JointType::Revolute : type;
    spec.joint = *convention == "modified" ? kinematics::modifiedDh(row, motion, offset)
                                           : kinematics::standardDh(row, motion, offset);
  } else {
    Eigen::Isometry3d X_PO = Eigen::Isometry3d::Identity(), X_CI = Eigen::Isometry3d::Identity();
    Eigen::Vector3d u = Eigen::Vector3d::UnitZ();
    bool ok = true;
    if (outer) {
      const auto X = readFrame(*outer, what + " outer_frame");
      if (X) X_PO = *X;
      ok = ok && X.has_value();
    }
    if (inner) {
      const auto X = readFrame(*inner, what + " inner_frame");
      if (X) X_CI = *X;
      ok = ok && X.has_value();
    }
    if (axis) {
      const auto v = r_.vector3(*axis, what + " axis");
      if (v) {
        const double norm = v->norm();
        if (norm == 0.0) {
          r_.error(*axis, what + " axis is zero: a joint needs a direction");
          ok = false;
        } else if (std::abs(norm - 1.0) > kinematics::kAxisUnitTolerance) {
          std::ostringstream m, unit;
          m.precision(9);
          static_assert(kinematics::kAxisUnitTolerance == 1e-6, "the message below names the tolerance");
          m << what << " axis has length " << norm << ", not 1 (within 1e-6)";
          unit.precision(9);
          unit << "write the unit vector: [" << v->x() / norm << ", " << v->y() / norm << ", "
               << v->z() / norm << "]";
          r_.error(*axis, m.str(), {unit.str()});
          ok = false;
        } else {
          u = *v;
        }
      }
      ok = ok && v.has_value();
    } else if (type != JointType::Fixed) {
      r_.error(joint, what + " needs an 'axis' (paired joint coordinates) or a 'dh' row");
      ok = false;
    }
    if (!ok) return std::nullopt;
    spec.joint = kinematics::pairedJoint(X_PO, X_CI, u, type == JointType::Fixed ? JointType::Revolute : type, offset);
  }
  if (type == JointType::Fixed) {
    // Fold the constant part of the motion into one fixed placement.
    spec.joint.X_PJ = spec.joint.X_PJ * kinematics::jointMotion(spec.joint, 0.0) * spec.joint.X_JL;
    spec.joint.X_JL = Eigen::Isometry3d::Identity();
    spec.joint.offset = 0;
    spec.joint.type = JointType::Fixed;
  }
  return spec;
}

void Loader::readEndEffector(const YAML::Node& node) {
  if (!r_.expectMap(node, "'figure.end_effector'", {"link", "tool"})) return;
  if (const auto link = YamlReader::child(node, "link")) {
    if (const auto name = r_.string(*link, "'end_effector.link'")) {
      const int index = scene_.figure.findLink(*name);
      if (index < 0) {
        std::vector<std::string> names;
        for (int i = 0; i < scene_.figure.linkCount(); ++i) names.push_back(scene_.figure.name(i));
        std::string m = "unknown end-effector link " + quote(*name);
        const std::string s = closestMatch(*name, names);
        if (!s.empty()) m += " (did you mean " + quote(s) + "?)";
        r_.error(*link, m);
      } else {
        scene_.endEffectorLink = index;
      }
    }
  }
  if (const auto tool = YamlReader::child(node, "tool")) {
    if (const auto X = readFrame(*tool, "'end_effector.tool'")) scene_.X_LT = *X;
  }
}

// ---- animation ----------------------------------------------------------------------------

constexpr const char* kRootTargets[] = {"position.x", "position.y", "position.z",
                                        "rotation.psi_x", "rotation.theta_y", "rotation.phi_z"};

std::optional<ChannelTarget> Loader::readTarget(const YAML::Node& node, std::string_view name,
                                                std::string_view what) {
  std::string n(name);
  if (n.rfind("root.", 0) == 0) n = n.substr(5);
  else {
    const int link = scene_.figure.findLink(n);
    if (link < 0) {
      std::vector<std::string> names;
      for (int i = 1; i < scene_.figure.linkCount(); ++i)
        if (scene_.figure.jointIndex(i) >= 0) names.push_back(scene_.figure.name(i));
      std::string m = std::string(what) + " names an unknown joint " + quote(n);
      const std::string s = closestMatch(n, names);
      if (!s.empty()) m += " (did you mean " + quote(s) + "?)";
      r_.error(node, m, {"a joint is named by the link it moves; the root placement by root.position.x|y|z or "
                         "root.rotation.psi_x|theta_y|phi_z"});
      return std::nullopt;
    }
    if (scene_.figure.jointIndex(link) < 0) {
      r_.error(node, std::string(what) + " names link " + quote(n) +
                         (link == 0 ? ", the root, which has no joint (animate root.position.x etc.)"
                                    : ", whose joint is fixed: it has no variable to animate"));
      return std::nullopt;
    }
    return ChannelTarget{ChannelTarget::Kind::Joint, scene_.figure.jointIndex(link)};
  }
  for (int i = 0; i < 6; ++i) {
    if (n == kRootTargets[i])
      return ChannelTarget{i < 3 ? ChannelTarget::Kind::RootPosition : ChannelTarget::Kind::RootAngle, i % 3};
  }
  std::vector<std::string> names(std::begin(kRootTargets), std::end(kRootTargets));
  std::string m = std::string(what) + " names an unknown root component " + quote(n);
  const std::string s = closestMatch(n, names);
  m += s.empty() ? " (use position.x|y|z or rotation.psi_x|theta_y|phi_z)" : " (did you mean " + quote(s) + "?)";
  r_.error(node, m);
  return std::nullopt;
}

double Loader::targetScale(const ChannelTarget& target) const {
  switch (target.kind) {
    case ChannelTarget::Kind::Joint: return scene_.jointUnitScale[static_cast<std::size_t>(target.index)];
    case ChannelTarget::Kind::RootPosition: return units_.length;
    case ChannelTarget::Kind::RootAngle: return units_.angle;
  }
  return 1.0;
}

std::optional<animation::Key> Loader::readKey(const YAML::Node& node, double valueScale, const std::string& what) {
  animation::Key key;
  if (node.IsSequence()) {
    const auto v = r_.numbers(node, 2, what + " [t, v]");
    if (!v) return std::nullopt;
    key.t = (*v)[0];
    key.v = (*v)[1] * valueScale;
    return key;
  }
  if (!r_.expectMap(node, what, {"t", "v", "interpolation", "in", "out", "tension", "continuity", "bias"}))
    return std::nullopt;
  bool ok = true;
  if (const auto t = r_.required(node, "t", what)) {
    const auto v = r_.number(*t, what + " time t");
    ok = ok && v.has_value();
    key.t = v.value_or(0);
  } else ok = false;
  if (const auto value = r_.required(node, "v", what)) {
    const auto v = r_.number(*value, what + " value v");
    ok = ok && v.has_value();
    key.v = v.value_or(0) * valueScale;
  } else ok = false;
  if (const auto i = YamlReader::child(node, "interpolation")) {
    const auto name = r_.string(*i, what + " interpolation");
    if (name) {
      key.interpolation = animation::parseInterpolation(*name);
      if (!key.interpolation) {
        r_.error(*i, "unknown interpolation " + quote(*name) +
                         " (use step, linear, catmull-rom, natural, monotone, bezier or tcb)");
        ok = false;
      }
    } else ok = false;
  }
  auto handle = [&](const char* name, bool forward) -> std::optional<animation::Handle> {
    const auto h = YamlReader::child(node, name);
    if (!h) return std::nullopt;
    const auto v = r_.numbers(*h, 2, what + " handle '" + name + "' [dt, dv]");
    if (!v) {
      ok = false;
      return std::nullopt;
    }
    if (forward ? (*v)[0] < 0 : (*v)[0] > 0) {
      std::ostringstream m;
      m << what << " handle '" << name << "' must point " << (forward ? "forward" : "backward")
        << " in time (dt " << (forward ? ">=" : "<=") << " 0), not dt = " << (*v)[0];
      r_.error(*h, m.str(),
               {"handles are [dt, dv] relative to the key: 'in' reaches back to the previous key, "
                "'out' forward to the next"});
      ok = false;
      return std::nullopt;
    }
    return animation::Handle{(*v)[0], (*v)[1] * valueScale};
  };
  key.in = handle("in", false);
  key.out = handle("out", true);
  auto tcb = [&](const char* name, double& out) {
    if (const auto n = YamlReader::child(node, name)) {
      const auto v = r_.number(*n, what + " " + name);
      if (v && std::abs(*v) > 1.0) {
        r_.error(*n, what + " " + name + " must lie in [-1, 1], not " + n->Scalar());
        ok = false;
      }
      ok = ok && v.has_value();
      out = v.value_or(0);
    }
  };
  tcb("tension", key.tension);
  tcb("continuity", key.continuity);
  tcb("bias", key.bias);
  if (!ok) return std::nullopt;
  return key;
}

void Loader::readAnimation(const YAML::Node& node) {
  animation::Timing timing;
  std::vector<RawChannel> raw;
  if (node.IsDefined() && !node.IsNull()) {
    if (!r_.expectMap(node, "'animation'",
                      {"fps", "duration", "loop", "interpolation", "extrapolation", "channels", "keyframes"}))
      return;
    if (const auto fps = YamlReader::child(node, "fps")) {
      const auto v = r_.number(*fps, "'animation.fps'");
      if (v && *v <= 0) r_.error(*fps, "'animation.fps' must be positive, not " + fps->Scalar());
      else if (v && *v > 1000) r_.error(*fps, "'animation.fps' of " + fps->Scalar() + " is beyond 1000 frames a second");
      if (v) timing.fps = *v;
    }
    animation::Interpolation defaultInterpolation = animation::Interpolation::CatmullRom;
    animation::Extrapolation defaultExtrapolation = animation::Extrapolation::Hold;
    if (const auto i = YamlReader::child(node, "interpolation")) {
      const auto name = r_.string(*i, "'animation.interpolation'");
      const auto parsed = name ? animation::parseInterpolation(*name) : std::nullopt;
      if (name && !parsed)
        r_.error(*i, "unknown interpolation " + quote(*name) + " (use step, linear, catmull-rom, natural, monotone, bezier or tcb)");
      defaultInterpolation = parsed.value_or(defaultInterpolation);
    }
    if (const auto e = YamlReader::child(node, "extrapolation")) {
      const auto name = r_.string(*e, "'animation.extrapolation'");
      const auto parsed = name ? animation::parseExtrapolation(*name) : std::nullopt;
      if (name && !parsed)
        r_.error(*e, "unknown extrapolation " + quote(*name) + " (use hold, linear, cycle, cycle-offset or ping-pong)");
      defaultExtrapolation = parsed.value_or(defaultExtrapolation);
    }

    std::map<std::pair<int, int>, std::size_t> byTarget;  // (kind, index) -> raw index
    // (kind, index) -> the first channel naming it, also when that channel failed and never
    // reached `raw` (byTarget holds only channels that did).
    std::map<std::pair<int, int>, YAML::Node> firstChannel;
    auto targetKey = [](const ChannelTarget& t) { return std::make_pair(static_cast<int>(t.kind), t.index); };

    if (const auto channels = YamlReader::child(node, "channels"); channels && r_.expectSequence(*channels, "'animation.channels'")) {
      for (std::size_t c = 0; c < channels->size(); ++c) {
        const YAML::Node ch = (*channels)[c];
        const std::string what = "channel " + std::to_string(c + 1);
        if (!r_.expectMap(ch, what, {"joint", "root", "interpolation", "extrapolation", "keys"})) continue;
        RawChannel rc;
        rc.where = ch;
        const auto joint = YamlReader::child(ch, "joint");
        const auto root = YamlReader::child(ch, "root");
        if (joint && root) {
          r_.error(*root, what + " names both a 'joint' and a 'root' component: one channel animates one value");
          continue;
        }
        if (!joint && !root) {
          r_.error(ch, what + " needs 'joint: LINK' or 'root: position.x|y|z / rotation.psi_x|theta_y|phi_z'");
          continue;
        }
        const YAML::Node targetNode = joint ? *joint : *root;
        const auto targetName = r_.string(targetNode, what + (joint ? " joint" : " root"));
        if (!targetName) continue;
        const auto target = readTarget(targetNode, joint ? *targetName : "root." + *targetName, what);
        if (!target) continue;
        rc.target = *target;
        rc.name = joint ? *targetName : "root." + *targetName;
        if (const auto [it, inserted] = firstChannel.emplace(targetKey(rc.target), ch); !inserted) {
          r_.error(targetNode, rc.name + " is keyed twice",
                   {"its first channel is at line " + std::to_string(r_.at(it->second).line)});
          continue;
        }
        rc.spec.interpolation = defaultInterpolation;
        rc.spec.extrapolation = defaultExtrapolation;
        if (const auto i = YamlReader::child(ch, "interpolation")) {
          const auto name = r_.string(*i, what + " interpolation");
          const auto parsed = name ? animation::parseInterpolation(*name) : std::nullopt;
          if (name && !parsed)
            r_.error(*i, "unknown interpolation " + quote(*name) + " (use step, linear, catmull-rom, natural, monotone, bezier or tcb)");
          rc.spec.interpolation = parsed.value_or(rc.spec.interpolation);
        }
        if (const auto e = YamlReader::child(ch, "extrapolation")) {
          const auto name = r_.string(*e, what + " extrapolation");
          const auto parsed = name ? animation::parseExtrapolation(*name) : std::nullopt;
          if (name && !parsed)
            r_.error(*e, "unknown extrapolation " + quote(*name) + " (use hold, linear, cycle, cycle-offset or ping-pong)");
          rc.spec.extrapolation = parsed.value_or(rc.spec.extrapolation);
        }
        const auto keys = r_.required(ch, "keys", what);
        if (!keys || !r_.expectSequence(*keys, what + " keys")) continue;
        if (keys->size() == 0) {
          r_.error(*keys, what + " (" + rc.name + ") has no keys: give at least one [t, v]");
          continue;
        }
        const double scale = targetScale(rc.target);
        for (std::size_t k = 0; k < keys->size(); ++k) {
          const auto key = readKey((*keys)[k], scale, "key " + std::to_string(k + 1) + " of " + rc.name);
          if (!key) continue;
          rc.spec.keys.push_back(*key);
          const YAML::Node keyNode = (*keys)[k];
          rc.keyNodes.push_back(keyNode);
          rc.valueNodes.push_back(keyNode.IsSequence() ? keyNode[1] : keyNode["v"]);
        }
        byTarget.emplace(targetKey(rc.target), raw.size());
        raw.push_back(std::move(rc));
      }
    }

    if (const auto keyframes = YamlReader::child(node, "keyframes"); keyframes && r_.expectSequence(*keyframes, "'animation.keyframes'")) {
      for (std::size_t f = 0; f < keyframes->size(); ++f) {
        const YAML::Node kf = (*keyframes)[f];
        const std::string what = "keyframe " + std::to_string(f + 1);
        if (!r_.expectMap(kf, what, {"t", "pose", "interpolation"})) continue;
        const auto tNode = r_.required(kf, "t", what);
        const auto pose = r_.required(kf, "pose", what);
        if (!tNode || !pose) continue;
        const auto t = r_.number(*tNode, what + " time t");
        if (!t || !pose->IsMap()) {
          if (!pose->IsMap()) r_.error(*pose, what + " pose must be a mapping of joint names to values");
          continue;
        }
        std::optional<animation::Interpolation> interpolation;
        if (const auto i = YamlReader::child(kf, "interpolation")) {
          const auto name = r_.string(*i, what + " interpolation");
          interpolation = name ? animation::parseInterpolation(*name) : std::nullopt;
          if (name && !interpolation)
            r_.error(*i, "unknown interpolation " + quote(*name) + " (use step, linear, catmull-rom, natural, monotone, bezier or tcb)");
        }
        std::set<std::string> seen;
        for (const auto& entry : *pose) {
          const auto name = r_.string(entry.first, what + " pose key");
          if (!name) continue;
          if (!seen.insert(*name).second) {
            r_.error(entry.first, "duplicate key " + quote(*name) + " in " + what + " pose");
            continue;
          }
          const auto target = readTarget(entry.first, *name, what);
          if (!target) continue;
          const auto value = r_.number(entry.second, what + " value of " + *name);
          if (!value) continue;
          auto it = byTarget.find(targetKey(*target));
          if (const auto channel = firstChannel.find(targetKey(*target));
              channel != firstChannel.end()) {
            r_.error(entry.first, *name + " is keyed both in 'channels' and in 'keyframes'",
                     {"its channel is at line " + std::to_string(r_.at(channel->second).line) +
                      "; key a joint one way only"});
            continue;
          }
          if (it == byTarget.end()) {
            RawChannel rc;
            rc.target = *target;
            rc.name = *name;
            rc.where = entry.first;
            rc.fromKeyframes = true;
            rc.spec.interpolation = defaultInterpolation;
            rc.spec.extrapolation = defaultExtrapolation;
            it = byTarget.emplace(targetKey(*target), raw.size()).first;
            raw.push_back(std::move(rc));
          }
          animation::Key key;
          key.t = *t;
          key.v = *value * targetScale(*target);
          key.interpolation = interpolation;
          raw[it->second].spec.keys.push_back(key);
          raw[it->second].keyNodes.push_back(entry.second);
          raw[it->second].valueNodes.push_back(entry.second);
        }
      }
    }
    finishChannels(raw, node);
    if (r_.failed()) return;

    // Without a 'duration' the clip ends at the last key; that key then answers for its length.
    double lastKey = 0;
    std::optional<YAML::Node> lastKeyNode;
    for (const RawChannel& rc : raw) {
      if (rc.spec.keys.back().t > lastKey) {
        lastKey = rc.spec.keys.back().t;
        lastKeyNode = rc.keyNodes.back();
      }
    }
    timing.duration = lastKey;
    const auto d = YamlReader::child(node, "duration");
    if (d) {
      const auto v = r_.number(*d, "'animation.duration'");
      if (v && *v < 0) r_.error(*d, "'animation.duration' must not be negative");
      if (v) timing.duration = *v;
    }
    if (!r_.failed() && timing.duration * timing.fps > 1e7) {
      std::ostringstream m;
      m.precision(15);
      if (d)
        m << "'animation.duration' of " << d->Scalar() << " s makes ";
      else
        m << "the clip ends at its last key, t = " << timing.duration << " s, which makes ";
      m << std::fixed << std::setprecision(0) << std::floor(timing.duration * timing.fps)
        << " frames at " << std::defaultfloat << std::setprecision(15) << timing.fps
        << " fps: the limit is 10 million";
      r_.error(d ? *d : *lastKeyNode, m.str());
    }
    bool allCycle = !raw.empty();
    for (const RawChannel& rc : raw) {
      using E = animation::Extrapolation;
      const E e = rc.spec.extrapolation;
      allCycle = allCycle && (e == E::Cycle || e == E::CycleOffset || e == E::PingPong);
    }
    timing.loop = allCycle;
    const auto l = YamlReader::child(node, "loop");
    if (l) {
      if (const auto v = r_.boolean(*l, "'animation.loop'")) timing.loop = *v;
    }
    if (timing.loop && timing.duration <= 0 && !r_.failed()) {
      r_.error(d ? *d : (l ? *l : node),
               "a looping clip needs a positive duration, and this one lasts 0 s",
               {d ? "'animation.duration' is 0"
                  : std::string("the clip ends at its last key, t = 0; give 'animation.duration' "
                                "or a later key") +
                        (l ? "" : " (the clip loops because every channel cycles)")});
    }
  }
  if (r_.failed()) return;
  scene_.timing = timing;

  // A root keyed in all three angles at the same times turns as one rotation (quaternion slerp
  // or spline) rather than three separate angles, which would wobble.
  std::array<const RawChannel*, 3> angles{};
  for (const RawChannel& rc : raw)
    if (rc.target.kind == ChannelTarget::Kind::RootAngle) angles[static_cast<std::size_t>(rc.target.index)] = &rc;
  bool asRotation = angles[0] && angles[1] && angles[2];
  if (asRotation) {
    for (int a = 1; a < 3 && asRotation; ++a) {
      const auto& k0 = angles[0]->spec.keys;
      const auto& ka = angles[static_cast<std::size_t>(a)]->spec.keys;
      asRotation = k0.size() == ka.size();
      for (std::size_t k = 0; asRotation && k < k0.size(); ++k) asRotation = k0[k].t == ka[k].t;
    }
  }
  if (asRotation) {
    std::vector<animation::RotationKey> keys;
    for (std::size_t k = 0; k < angles[0]->spec.keys.size(); ++k) {
      animation::RotationKey key;
      key.t = angles[0]->spec.keys[k].t;
      key.q = Eigen::Quaterniond(kinematics::rpyRotation(angles[0]->spec.keys[k].v, angles[1]->spec.keys[k].v,
                                                         angles[2]->spec.keys[k].v));
      key.interpolation = angles[0]->spec.keys[k].interpolation;
      keys.push_back(key);
    }
    scene_.rootRotation.emplace(std::move(keys), angles[0]->spec.interpolation, angles[0]->spec.extrapolation);
  }
  for (RawChannel& rc : raw) {
    if (asRotation && rc.target.kind == ChannelTarget::Kind::RootAngle) continue;
    scene_.channels.push_back({rc.target, rc.name, animation::Channel(std::move(rc.spec))});
  }
}

void Loader::finishChannels(std::vector<RawChannel>& raw, const YAML::Node&) {
  for (RawChannel& rc : raw) {
    auto& keys = rc.spec.keys;
    if (keys.size() != rc.keyNodes.size()) continue;  // a key failed to parse: already reported
    for (std::size_t k = 1; k < keys.size(); ++k) {
      if (!(keys[k].t > keys[k - 1].t)) {
        std::ostringstream m;
        m << "key times of " << rc.name << " must increase: t = " << keys[k].t
          << (keys[k].t == keys[k - 1].t ? " repeats" : " comes after") << " t = " << keys[k - 1].t;
        r_.error(rc.keyNodes[k], m.str(), {"the previous key is at line " + std::to_string(r_.at(rc.keyNodes[k - 1]).line)});
        break;
      }
    }
    if (rc.target.kind == ChannelTarget::Kind::Joint) {
      const int link = scene_.figure.linkOfJoint(rc.target.index);
      if (const auto& limits = scene_.figure.limits(link)) {
        const double scale = targetScale(rc.target);
        const double slack = 1e-9 * std::max(1.0, std::abs(limits->upper - limits->lower));
        for (std::size_t k = 0; k < keys.size(); ++k) {
          if (keys[k].v < limits->lower - slack || keys[k].v > limits->upper + slack) {
            std::ostringstream m;
            m << "key value " << keys[k].v / scale << " of " << rc.name << " is outside its joint limits ["
              << limits->lower / scale << ", " << limits->upper / scale << "]";
            r_.error(rc.valueNodes[k], m.str());
          }
        }
        rc.spec.clamp = std::make_pair(limits->lower, limits->upper);
      }
    }
  }
}

// ---- meshes and camera --------------------------------------------------------------------

std::optional<Eigen::Vector3f> Loader::readColor(const YAML::Node& node, const std::string& what) {
  // Colours are written as people pick them (sRGB display values); lighting works in linear RGB.
  Eigen::Vector3d srgb;
  if (node.IsScalar() && !node.Scalar().empty() && node.Scalar()[0] == '#') {
    const std::string& s = node.Scalar();
    if (s.size() != 7 || s.find_first_not_of("0123456789abcdefABCDEF", 1) != std::string::npos) {
      r_.error(node, what + " must be '#rrggbb' or [r, g, b] in 0..1, not " + quote(s));
      return std::nullopt;
    }
    for (int c = 0; c < 3; ++c) srgb[c] = std::stoi(s.substr(static_cast<std::size_t>(1 + 2 * c), 2), nullptr, 16) / 255.0;
  } else {
    const auto v = r_.vector3(node, what + " [r, g, b]");
    if (!v) return std::nullopt;
    if ((v->array() < 0).any() || (v->array() > 1).any()) {
      r_.error(node, what + " components must lie in 0..1");
      return std::nullopt;
    }
    srgb = *v;
  }
  return Eigen::Vector3f(static_cast<float>(image::srgbToLinear(srgb[0])),
                         static_cast<float>(image::srgbToLinear(srgb[1])),
                         static_cast<float>(image::srgbToLinear(srgb[2])));
}

std::optional<std::filesystem::path> Loader::resolveMeshPath(const YAML::Node& node, const std::string& value) {
  namespace fs = std::filesystem;
  const fs::path folder = fs::absolute(file_).parent_path();
  const fs::path given(value);
  const fs::path resolved = fs::weakly_canonical(given.is_absolute() ? given : folder / given);
  auto inside = [](const fs::path& p, const fs::path& root) {
    const fs::path r = fs::weakly_canonical(root);
    auto pi = p.begin();
    for (auto ri = r.begin(); ri != r.end(); ++ri, ++pi) {
      if (ri->empty()) continue;  // trailing separator
      if (pi == p.end() || *pi != *ri) return false;
    }
    return true;
  };
  bool allowed = inside(resolved, folder);
  for (const fs::path& extra : options_.allowedPaths) allowed = allowed || inside(resolved, fs::absolute(extra));
  if (!allowed) {
    r_.error(node, "mesh file " + quote(value) + " is outside the scene's folder " + quote(folder.string()),
             {"scenes may read files only under their own folder; to allow another, pass --allow-path " +
              resolved.parent_path().string()});
    return std::nullopt;
  }
  std::error_code ec;
  if (!fs::is_regular_file(resolved, ec)) {
    r_.error(node, "mesh file " + quote(value) + (fs::exists(resolved, ec) ? " is not a regular file" : " does not exist") +
                       " (looked for " + resolved.string() + ")");
    return std::nullopt;
  }
  return resolved;
}

void Loader::readMesh(const YAML::Node& node, int link, const std::string& what) {
  if (!r_.expectMap(node, what, {"file", "shape", "size", "radius", "length", "from", "to", "origin", "rpy", "axes", "scale", "color"}))
    return;
  MeshSpec mesh;
  mesh.link = link;
  mesh.where = r_.at(node);
  const auto file = YamlReader::child(node, "file");
  const auto shape = YamlReader::child(node, "shape");
  if (file && shape) {
    r_.error(*shape, what + " gives both a 'file' and a 'shape': give one");
    return;
  }
  if (!file && !shape) {
    r_.error(node, what + " needs a 'file' or a built-in 'shape' (box, cylinder, sphere, capsule)");
    return;
  }
  auto positive = [&](const char* key, double& out) {
    if (const auto n = YamlReader::child(node, key)) {
      const auto v = r_.number(*n, what + " " + key);
      if (v && *v <= 0) r_.error(*n, what + " " + key + " must be positive");
      if (v) out = *v * units_.length;
    }
  };
  if (file) {
    const auto path = r_.string(*file, what + " file");
    if (!path) return;
    const auto resolved = resolveMeshPath(*file, *path);
    if (!resolved) return;
    mesh.kind = MeshSpec::Kind::File;
    mesh.file = *resolved;
    mesh.where = r_.at(*file);
  } else {
    const auto name = r_.string(*shape, what + " shape");
    if (!name) return;
    if (*name == "box") mesh.kind = MeshSpec::Kind::Box;
    else if (*name == "cylinder") mesh.kind = MeshSpec::Kind::Cylinder;
    else if (*name == "sphere") mesh.kind = MeshSpec::Kind::Sphere;
    else if (*name == "capsule") mesh.kind = MeshSpec::Kind::Capsule;
    else {
      std::string m = "unknown shape " + quote(*name);
      const std::string s = closestMatch(*name, {"box", "cylinder", "sphere", "capsule"});
      m += s.empty() ? " (use box, cylinder, sphere or capsule)" : " (did you mean " + quote(s) + "?)";
      r_.error(*shape, m);
      return;
    }
    if (const auto size = YamlReader::child(node, "size")) {
      const auto v = r_.vector3(*size, what + " size");
      if (v && (v->array() <= 0).any()) r_.error(*size, what + " size must be positive");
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
    const bool lengthwise = mesh.kind == MeshSpec::Kind::Cylinder || mesh.kind == MeshSpec::Kind::Capsule;
    if (!lengthwise || !from || !to) {
      r_.error(from ? *from : *to, what + ": 'from' and 'to' go together, on a cylinder or a capsule");
      return;
    }
    for (const char* key : {"origin", "rpy", "axes", "length"})
      if (const auto n = YamlReader::child(node, key)) {
        r_.error(*n, what + " gives 'from' and 'to', which already place it: '" + key + "' is not needed");
        return;
      }
    const auto a = r_.vector3(*from, what + " from");
    const auto b = r_.vector3(*to, what + " to");
    if (!a || !b) return;
    const Eigen::Vector3d d = (*b - *a) * units_.length;
    if (d.norm() < 1e-12) {
      r_.error(*to, what + ": 'from' and 'to' are the same point");
      return;
    }
    mesh.length = d.norm();  // a capsule's from/to are the centres of its round ends
    mesh.X_LM = Eigen::Affine3d::Identity();
    mesh.X_LM.translation() = 0.5 * (*a + *b) * units_.length;
    mesh.X_LM.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
    if (const auto c = YamlReader::child(node, "color")) {
      mesh.color = readColor(*c, what + " color");
      if (!mesh.color) return;
    }
    if (const auto sc = YamlReader::child(node, "scale")) {
      r_.error(*sc, what + ": 'scale' applies to mesh files");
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
    const auto placed = readFrame(frame, what);
    if (!placed) return;
    X = *placed;
  }
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  if (const auto s = YamlReader::child(node, "scale")) {
    if (s->IsSequence()) {
      const auto v = r_.vector3(*s, what + " scale");
      if (!v) return;
      scale = *v;
    } else {
      const auto v = r_.number(*s, what + " scale");
      if (!v) return;
      scale = Eigen::Vector3d::Constant(*v);
    }
    if ((scale.array() <= 0).any()) {
      r_.error(*s, what + " scale must be positive");
      return;
    }
  }
  // File coordinates are in the scene's length unit, times scale.
  if (mesh.kind == MeshSpec::Kind::File) scale *= units_.length;
  mesh.X_LM = Eigen::Affine3d(X.matrix());
  mesh.X_LM.linear() = mesh.X_LM.linear() * scale.asDiagonal();
  if (const auto c = YamlReader::child(node, "color")) {
    mesh.color = readColor(*c, what + " color");
    if (!mesh.color) return;
  }
  scene_.meshes.push_back(std::move(mesh));
}

void Loader::readMeshes() {
  for (std::size_t d = 0; d < links_.size(); ++d) {
    const LinkDecl& l = links_[d];
    if (!l.meshesNode) continue;
    const std::string what = "the meshes of link " + quote(l.name);
    if (!r_.expectSequence(*l.meshesNode, what)) continue;
    for (std::size_t m = 0; m < l.meshesNode->size(); ++m)
      readMesh((*l.meshesNode)[m], figureIndex_[d], "mesh " + std::to_string(m + 1) + " of link " + quote(l.name));
  }
}

void Loader::readCamera(const YAML::Node& node) {
  if (node.IsScalar() && node.Scalar() == "auto") return;
  if (!r_.expectMap(node, "'camera'", {"position", "target", "up", "fov", "projection", "height"})) return;
  geometry::Camera& c = scene_.camera;
  bool& automatic = scene_.automaticCamera;
  if (const auto p = YamlReader::child(node, "projection")) {
    const auto name = r_.string(*p, "'camera.projection'");
    if (name == "orthographic") c.projection = geometry::Camera::Projection::Orthographic;
    else if (name && *name != "perspective")
      r_.error(*p, "unknown projection " + quote(*name) + " (use perspective or orthographic)");
  }
  const auto position = YamlReader::child(node, "position");
  if (position) {
    automatic = false;
    if (const auto v = r_.vector3(*position, "'camera.position'")) c.position = *v * units_.length;
  }
  if (const auto t = YamlReader::child(node, "target")) {
    if (const auto v = r_.vector3(*t, "'camera.target'")) c.target = *v * units_.length;
    if (!position) r_.error(*t, "'camera.target' needs a 'camera.position' too (or leave both out for the automatic camera)");
  }
  if (const auto u = YamlReader::child(node, "up")) {
    if (const auto v = r_.vector3(*u, "'camera.up'")) {
      if (v->norm() == 0) r_.error(*u, "'camera.up' must not be zero");
      else c.up = v->normalized();
    }
  }
  if (const auto f = YamlReader::child(node, "fov")) {
    const auto v = r_.number(*f, "'camera.fov'");
    const double deg = v.value_or(40) * units_.angle * 180.0 / std::numbers::pi;
    if (v && (deg <= 1 || deg >= 170)) r_.error(*f, "'camera.fov' must lie between 1 and 170 degrees");
    c.fovYDegrees = deg;
  }
  if (const auto h = YamlReader::child(node, "height")) {
    const auto v = r_.number(*h, "'camera.height'");
    if (v && *v <= 0) r_.error(*h, "'camera.height' must be positive");
    if (v) c.orthoHeight = *v * units_.length;
  }
  if (!automatic && (c.position - c.target).norm() < 1e-9)
    r_.error(*position, "'camera.position' and 'camera.target' coincide: the camera has no direction");
  if (!automatic && (c.position - c.target).normalized().cross(c.up).norm() < 1e-6)
    r_.error(*position, "the camera looks along its 'up' vector: choose another up");
}

}  // namespace

Scene parseScene(std::string_view text, const std::filesystem::path& fileName, const LoadOptions& options) {
  return Loader(text, fileName, options).load();
}

Scene loadScene(const std::filesystem::path& file, const LoadOptions& options) {
  std::ifstream in(file, std::ios::binary);
  if (!in) {
    std::error_code ec;
    const bool exists = std::filesystem::exists(file, ec);
    throw SceneError(file.string() + ": error: " + (exists ? "cannot read the scene file" : "no such scene file") + "\n", {});
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parseScene(text.str(), file, options);
}

void Scene::sample(double t, std::span<double> q, Eigen::Isometry3d& X_WR) const {
  std::fill(q.begin(), q.end(), 0.0);
  Eigen::Vector3d position = rootPosition;
  Eigen::Vector3d rpy = rootRpy;
  for (const AnimatedChannel& c : channels) {
    const double v = c.channel.sample(t);
    switch (c.target.kind) {
      case ChannelTarget::Kind::Joint: q[static_cast<std::size_t>(c.target.index)] = v; break;
      case ChannelTarget::Kind::RootPosition: position[c.target.index] = v; break;
      case ChannelTarget::Kind::RootAngle: rpy[c.target.index] = v; break;
    }
  }
  X_WR = Eigen::Isometry3d::Identity();
  X_WR.translation() = position;
  X_WR.linear() = rootRotation ? rootRotation->sample(t).toRotationMatrix()
                               : kinematics::rpyRotation(rpy[0], rpy[1], rpy[2]);
}

}  // namespace articula::scene
