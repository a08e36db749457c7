// The figure section: units, frames (origin, axes, rpy), the links as a tree, their joints and
// the end effector.
#include <cmath>
#include <map>
#include <sstream>

#include "kinematics/dh.hpp"
#include "kinematics/state_vector.hpp"
#include "scene/names.hpp"
#include "scene/reader_context.hpp"

namespace articula::scene::detail {
namespace {

using kinematics::JointType;

// A joint as read, with what the figure reader resolves once every joint is known.
struct ReadJoint {
  kinematics::LinkSpec spec;
  bool continuous = false;
  std::optional<YAML::Node> nameNode;
  // The mimic's 'joint' node and the name it gives; spec.mimic holds multiplier and offset.
  std::optional<YAML::Node> mimicNode;
  std::string mimicOf;
};

class FigureReader : SectionReader {
 public:
  explicit FigureReader(ReaderContext& context) : SectionReader(context) {}

  void readUnits(const YAML::Node& root);
  std::optional<Eigen::Isometry3d> readFrame(const YAML::Node& node, const std::string& what);
  void readFigure(const YAML::Node& figure);

 private:
  std::optional<Eigen::Matrix3d> readAxes(const YAML::Node& node, const std::string& what);
  // The links' names and parents, in declaration order, checked by the link tree; whether the
  // tree was built (into context_.tree, the nodes into context_.links).
  bool readLinkTree(const YAML::Node& links);
  std::optional<ReadJoint> readJoint(const LinkNodes& link, const YAML::Node& joint,
                                     std::optional<DhConvention> convention,
                                     const std::optional<YAML::Node>& conventionNode);
  // Reads 'mimic: {joint, multiplier, offset}' into joint (the followed joint by name, resolved
  // later by resolveJointNames); whether it was well formed.
  bool readMimic(const std::string& what, const YAML::Node& node, JointType type, ReadJoint& joint);
  // Checks that joint names are unique and points each mimic at the joint it follows.
  void resolveJointNames(std::vector<ReadJoint>& joints);
  void readEndEffector(const YAML::Node& node);

  // Metres or radians per file unit of the type's joint variable (1 for a fixed joint: none).
  double unitScale(JointType type) const {
    switch (kinematics::jointTraits(type).variable) {
      case kinematics::JointVariable::None: return 1.0;
      case kinematics::JointVariable::Angle: return units_.angle;
      case kinematics::JointVariable::Length: return units_.length;
    }
    return 1.0;  // unreachable: every kind is listed above
  }

  // Whether a value in the type's joint units has its unit (angles need 'units.angle').
  bool unitKnown(JointType type, const YAML::Node& node, const std::string& what) {
    return kinematics::jointTraits(type).variable != kinematics::JointVariable::Angle || angleHasUnit(node, what);
  }

  // The motion a DH row or paired coordinates describe for the type; a fixed joint is read as a
  // revolute one at q = 0, then folded into one placement.
  static JointType movingType(JointType type) {
    switch (type) {
      case JointType::Fixed: return JointType::Revolute;
      case JointType::Revolute:
      case JointType::Prismatic:
      case JointType::Helical: return type;
    }
    return type;  // unreachable: every type is listed above
  }
};

void FigureReader::readUnits(const YAML::Node& root) {
  const auto node = YamlReader::child(root, "units");
  if (!node || !yaml_.expectMap(*node, "'units'", {"length", "angle"})) return;
  if (const auto length = YamlReader::child(*node, "length")) {
    constexpr auto kNames = namesOf(kLengthUnits);
    if (const auto unit = yaml_.oneOf(*length, {.what = "length unit", .label = "'units.length'"}, kNames)) {
      units_.length = kLengthUnits[*unit].metres;
      units_.lengthName = kLengthUnits[*unit].name;
    }
  }
  if (const auto angle = YamlReader::child(*node, "angle")) {
    units_.angleStated = true;
    constexpr auto kNames = namesOf(kAngleUnits);
    if (const auto unit = yaml_.oneOf(*angle, {.what = "angle unit", .label = "'units.angle'"}, kNames)) {
      units_.angle = kAngleUnits[*unit].radians;
      units_.angleName = kAngleUnits[*unit].name;
    }
  }
}

std::optional<Eigen::Matrix3d> FigureReader::readAxes(const YAML::Node& node, const std::string& what) {
  if (!node.IsSequence() || node.size() != 3) {
    yaml_.error(node, what + " axes must be a list of three axis vectors [i, j, k], not " +
                       (node.IsSequence() ? "a list of " + std::to_string(node.size())
                                          : describe(node)));
    return std::nullopt;
  }
  Eigen::Matrix3d R;
  const char* names[] = {"i", "j", "k"};
  for (int c = 0; c < 3; ++c) {
    const auto v = yaml_.vector3(node[static_cast<std::size_t>(c)], what + " axis " + names[c]);
    if (!v) return std::nullopt;
    R.col(c) = *v;
  }
  for (int c = 0; c < 3; ++c) {
    const double norm = R.col(c).norm();
    if (std::abs(norm - 1.0) > kFrameTolerance) {
      std::ostringstream m;
      m.precision(9);
      m << what << " axis " << names[c] << " has length " << norm << ", not 1 (within 1e-6)";
      yaml_.error(node[static_cast<std::size_t>(c)], m.str());
      return std::nullopt;
    }
  }
  const double ij = R.col(0).dot(R.col(1)), jk = R.col(1).dot(R.col(2)), ki = R.col(2).dot(R.col(0));
  if (std::abs(ij) > kFrameTolerance || std::abs(jk) > kFrameTolerance || std::abs(ki) > kFrameTolerance) {
    std::ostringstream m;
    m.precision(9);
    m << what << " axes are not orthogonal (i.j = " << ij << ", j.k = " << jk << ", k.i = " << ki << ")";
    yaml_.error(node, m.str());
    return std::nullopt;
  }
  if (R.determinant() < 0) {
    yaml_.error(node, what + " axes are left-handed (i x j = -k): a rotation needs a right-handed frame");
    return std::nullopt;
  }
  return R;
}

std::optional<Eigen::Isometry3d> FigureReader::readFrame(const YAML::Node& node, const std::string& what) {
  if (!yaml_.expectMap(node, what, {"origin", "axes", "rpy"})) return std::nullopt;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  bool ok = true;
  if (const auto origin = YamlReader::child(node, "origin")) {
    const auto p = yaml_.vector3(*origin, what + " origin");
    if (p) X.translation() = *p * units_.length;
    ok = ok && p.has_value();
  }
  const auto axes = YamlReader::child(node, "axes");
  const auto rpy = YamlReader::child(node, "rpy");
  if (axes && rpy) {
    yaml_.error(*rpy, what + " gives both 'axes' and 'rpy': give one rotation");
    return std::nullopt;
  }
  if (axes) {
    const auto R = readAxes(*axes, what);
    if (R) X.linear() = *R;
    ok = ok && R.has_value();
  } else if (rpy) {
    const auto a = yaml_.vector3(*rpy, what + " rpy");
    if (a && !angleHasUnit(*rpy, what + " rpy")) return std::nullopt;
    if (a) X.linear() = kinematics::rpyRotation(a->x() * units_.angle, a->y() * units_.angle, a->z() * units_.angle);
    ok = ok && a.has_value();
  }
  if (!ok) return std::nullopt;
  return X;
}

void FigureReader::readFigure(const YAML::Node& figure) {
  if (YamlReader::child(figure, "urdf")) return readUrdfFigureSection(context_, figure);
  if (!yaml_.expectMap(figure, "'figure'", {"dh_convention", "links", "root", "end_effector"})) return;
  std::optional<DhConvention> convention;
  const std::optional<YAML::Node> conventionNode = YamlReader::child(figure, "dh_convention");
  if (conventionNode) {
    constexpr auto kNames = namesOf(kDhConventions);
    const Choice choice{.what = "DH convention",
                        .label = "'figure.dh_convention'",
                        .use = "use 'modified' for Craig's, 'standard' for Denavit-Hartenberg's distal form"};
    if (const auto index = yaml_.oneOf(*conventionNode, choice, kNames))
      convention = kDhConventions[*index].convention;
  }
  if (const auto root = YamlReader::child(figure, "root")) {
    if (const auto X = readFrame(*root, "'figure.root'")) {
      scene_.rootPosition = X->translation();
      const kinematics::StateVector s = kinematics::stateVector(*X);
      scene_.rootRpy = {s.psi_x, s.theta_y, s.phi_z};
    }
  }

  const auto linksNode = yaml_.required(figure, "links", "'figure'");
  if (!linksNode || !yaml_.expectSequence(*linksNode, "'figure.links'")) return;
  if (linksNode->size() == 0) {
    yaml_.error(*linksNode, "'figure.links' is empty: a figure needs at least one link");
    return;
  }

  if (!readLinkTree(*linksNode)) return;
  const std::vector<int>& parentOf = context_.tree.parent;
  const std::vector<int>& figureIndex = context_.tree.figureIndex;

  std::vector<ReadJoint> joints;
  for (const int d : context_.tree.order) {
    const LinkNodes& l = context_.links[static_cast<std::size_t>(d)];
    const int parent = parentOf[static_cast<std::size_t>(d)];
    kinematics::LinkSpec spec;
    spec.name = l.name;
    spec.parent = parent < 0 ? -1 : figureIndex[static_cast<std::size_t>(parent)];
    if (d == 0) {
      if (l.jointNode)
        yaml_.error(*l.jointNode, "the root link " + quote(l.name) +
                                   " has no joint; place it in the world with 'figure.root'");
    } else if (!l.jointNode) {
      yaml_.error(l.node, "link " + quote(l.name) + " needs a 'joint' to its parent " +
                           quote(context_.links[static_cast<std::size_t>(parent)].name) + " (use type: fixed for a rigid attachment)");
    } else if (auto joint = readJoint(l, *l.jointNode, convention, conventionNode)) {
      joint->spec.name = spec.name;
      joint->spec.parent = spec.parent;
      joints.push_back(std::move(*joint));
      continue;
    }
    ReadJoint fixedOrRoot;
    fixedOrRoot.spec = std::move(spec);
    joints.push_back(std::move(fixedOrRoot));
  }
  if (yaml_.failed()) return;
  resolveJointNames(joints);
  if (yaml_.failed()) return;
  std::vector<kinematics::LinkSpec> specs;
  for (const ReadJoint& joint : joints) specs.push_back(joint.spec);
  scene_.figure = kinematics::Figure(std::move(specs));
  scene_.jointUnitScale.resize(static_cast<std::size_t>(scene_.figure.dof()));
  scene_.continuousJoint.assign(static_cast<std::size_t>(scene_.figure.dof()), false);
  for (int j = 0; j < scene_.figure.dof(); ++j) {
    const int link = scene_.figure.linkOfJoint(j);
    scene_.jointUnitScale[static_cast<std::size_t>(j)] = unitScale(scene_.figure.joint(link).type);
    scene_.continuousJoint[static_cast<std::size_t>(j)] = joints[static_cast<std::size_t>(link)].continuous;
  }
  scene_.endEffectorLink = figureIndex.back();
  if (const auto ee = YamlReader::child(figure, "end_effector")) readEndEffector(*ee);
}

bool FigureReader::readLinkTree(const YAML::Node& links) {
  LinkTreeBuilder tree;
  std::vector<Diagnostic> found;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const YAML::Node node = links[i];
    LinkNodes link;
    link.node = node;
    const std::string what = "link " + std::to_string(i + 1);
    if (!yaml_.expectMap(node, what, {"name", "parent", "joint", "meshes"})) {
      context_.links.push_back(link);
      continue;
    }
    if (const auto name = yaml_.required(node, "name", what)) {
      if (const auto s = yaml_.string(*name, what + " name")) {
        if (s->empty()) yaml_.error(*name, what + " has an empty name");
        link.name = *s;
        LinkDeclaration declaration{.name = *s, .nameWhere = yaml_.at(*name)};
        if (const auto parent = YamlReader::child(node, "parent")) {
          declaration.parent = yaml_.string(*parent, "the parent of link " + quote(*s));
          declaration.parentWhere = yaml_.at(*parent);
        }
        tree.add(std::move(declaration), found);
        yaml_.report(std::move(found));
        found.clear();
      }
    }
    link.jointNode = YamlReader::child(node, "joint");
    link.meshesNode = YamlReader::child(node, "meshes");
    context_.links.push_back(link);
  }
  if (yaml_.failed()) return false;
  std::optional<LinkTree> built = tree.build(found);
  yaml_.report(std::move(found));
  if (!built) return false;
  context_.tree = std::move(*built);
  return true;
}

std::optional<ReadJoint> FigureReader::readJoint(const LinkNodes& link, const YAML::Node& joint,
                                                 std::optional<DhConvention> convention,
                                                 const std::optional<YAML::Node>& conventionNode) {
  const std::string what = "the joint of link " + quote(link.name);
  if (!yaml_.expectMap(joint, what,
                       {"name", "type", "dh", "axis", "outer_frame", "inner_frame", "offset", "limits", "pitch", "mimic"}))
    return std::nullopt;
  ReadJoint result;
  kinematics::LinkSpec& spec = result.spec;
  if (const auto name = YamlReader::child(joint, "name")) {
    const auto s = yaml_.string(*name, what + " name");
    if (!s) return std::nullopt;
    if (s->empty()) {
      yaml_.error(*name, what + " has an empty name");
      return std::nullopt;
    }
    spec.jointName = *s;
    result.nameNode = *name;
  }
  const auto typeNode = yaml_.required(joint, "type", what);
  if (!typeNode) return std::nullopt;
  const auto typeIndex = yaml_.oneOf(
      *typeNode, {.what = "joint type", .label = what + " type", .context = " in " + what}, kJointTypeNames);
  if (!typeIndex) return std::nullopt;
  result.continuous = kJointTypeNames[*typeIndex] == kContinuousJointName;
  const JointType type = result.continuous ? JointType::Revolute : kinematics::kAllJointTypes[*typeIndex];
  const bool hasVariable = kinematics::jointTraits(type).variable != kinematics::JointVariable::None;
  const double jointScale = unitScale(type);
  if (const auto mimic = YamlReader::child(joint, "mimic")) {
    if (!hasVariable) {
      yaml_.error(*mimic, what + " is fixed: it has no joint variable to follow another joint");
      return std::nullopt;
    }
    if (!readMimic(what, *mimic, type, result)) return std::nullopt;
  }
  double offset = 0;
  if (const auto o = YamlReader::child(joint, "offset")) {
    if (!hasVariable) {
      yaml_.error(*o, what + " is fixed: 'offset' has no joint variable to add to");
      return std::nullopt;
    }
    const auto v = yaml_.number(*o, what + " offset");
    if (!v || !unitKnown(type, *o, what + " offset")) return std::nullopt;
    offset = *v * jointScale;
  }
  // A screw's pitch is written in the file's units, length per angle (mm/deg with those units):
  // required for a helical joint (without it the joint would silently be revolute), refused on
  // any other type, where it would be ignored.
  double pitch = 0;
  const auto pitchNode = YamlReader::child(joint, "pitch");
  switch (type) {
    case JointType::Helical: {
      if (!pitchNode) {
        yaml_.error(*typeNode, what + " is helical: it needs a 'pitch' (length per angle, in the file's units)");
        return std::nullopt;
      }
      const auto v = yaml_.number(*pitchNode, what + " pitch");
      if (!v || !angleHasUnit(*pitchNode, what + " pitch (length per angle)")) return std::nullopt;
      pitch = *v * units_.length / units_.angle;
      break;
    }
    case JointType::Fixed:
    case JointType::Revolute:
    case JointType::Prismatic:
      if (pitchNode) {
        yaml_.error(*pitchNode, what + " is " + std::string(kinematics::jointTraits(type).name) +
                                    ": 'pitch' belongs to a helical joint");
        return std::nullopt;
      }
      break;
  }
  if (const auto limits = YamlReader::child(joint, "limits")) {
    if (result.continuous) {
      yaml_.error(*limits, what + " is continuous: it turns without limits",
                  {"use 'type: revolute' for a joint with limits"});
      return std::nullopt;
    }
    if (!hasVariable) {
      yaml_.error(*limits, what + " is fixed: it has no joint variable to limit");
      return std::nullopt;
    }
    const auto v = yaml_.numbers(*limits, 2, what + " limits [lower, upper]");
    if (!v || !unitKnown(type, *limits, what + " limits")) return std::nullopt;
    // Equal limits are allowed, as URDF allows them (a joint held at one value).
    if ((*v)[0] > (*v)[1]) {
      yaml_.error(*limits, what + " limits: the lower limit must not be above the upper one");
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
      yaml_.error(axis ? *axis : (outer ? *outer : *inner),
               what + " mixes 'dh' with paired joint coordinates (axis, outer_frame, inner_frame): use one form");
      return std::nullopt;
    }
    if (!convention) {
      if (!conventionNode)
        yaml_.error(*dh, what + " uses 'dh' but the figure names no DH convention",
                 {"add 'dh_convention: modified' (Craig, as in the lecture) or 'dh_convention: standard' "
                  "(distal, as in Universal Robots' tables) to 'figure'"});
      return std::nullopt;
    }
    if (!yaml_.expectMap(*dh, what + " dh", {"a", "alpha", "d", "theta"})) return std::nullopt;
    kinematics::DhRow row;
    bool ok = true;
    auto read = [&](const char* key, double scale, double& out) {
      if (const auto n = YamlReader::child(*dh, key)) {
        const auto v = yaml_.number(*n, what + " dh " + key);
        if (v) out = *v * scale;
        ok = ok && v.has_value() && (scale != units_.angle || angleHasUnit(*n, what + " dh " + key));
      }
    };
    read("a", units_.length, row.a);
    read("alpha", units_.angle, row.alpha);
    read("d", units_.length, row.d);
    read("theta", units_.angle, row.theta);
    if (!ok) return std::nullopt;
    const JointType motion = movingType(type);
    switch (*convention) {
      case DhConvention::Modified: spec.joint = kinematics::modifiedDh(row, motion, offset, pitch); break;
      case DhConvention::Standard: spec.joint = kinematics::standardDh(row, motion, offset, pitch); break;
    }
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
      const auto v = yaml_.vector3(*axis, what + " axis");
      if (v) {
        const double norm = v->norm();
        if (norm == 0.0) {
          yaml_.error(*axis, what + " axis is zero: a joint needs a direction");
          ok = false;
        } else if (std::abs(norm - 1.0) > kinematics::kAxisUnitTolerance) {
          std::ostringstream m, unit;
          m.precision(9);
          static_assert(kinematics::kAxisUnitTolerance == 1e-3, "the message below names the tolerance");
          m << what << " axis has length " << norm << ", not 1 (within 1e-3)";
          unit.precision(9);
          unit << "write the unit vector: [" << v->x() / norm << ", " << v->y() / norm << ", "
               << v->z() / norm << "]";
          yaml_.error(*axis, m.str(), {unit.str()});
          ok = false;
        } else {
          u = *v;
        }
      }
      ok = ok && v.has_value();
    } else if (hasVariable) {
      yaml_.error(joint, what + " needs an 'axis' (paired joint coordinates) or a 'dh' row");
      ok = false;
    }
    if (!ok) return std::nullopt;
    spec.joint = kinematics::pairedJoint(X_PO, X_CI, u, movingType(type), offset, pitch);
  }
  if (!hasVariable) {
    // Fold the constant part of the motion into one fixed placement.
    spec.joint.X_PJ = spec.joint.X_PJ * kinematics::jointMotion(spec.joint, 0.0) * spec.joint.X_JL;
    spec.joint.X_JL = Eigen::Isometry3d::Identity();
    spec.joint.offset = 0;
    spec.joint.type = JointType::Fixed;
  }
  return result;
}

bool FigureReader::readMimic(const std::string& what, const YAML::Node& node, JointType type, ReadJoint& joint) {
  if (!yaml_.expectMap(node, what + " mimic", {"joint", "multiplier", "offset"})) return false;
  const auto source = yaml_.required(node, "joint", what + " mimic");
  if (!source) return false;
  const auto name = yaml_.string(*source, what + " mimic joint");
  if (!name) return false;
  kinematics::Mimic mimic;
  bool ok = true;
  if (const auto m = YamlReader::child(node, "multiplier")) {
    const auto v = yaml_.number(*m, what + " mimic multiplier");
    ok = ok && v.has_value();
    mimic.multiplier = v.value_or(1.0);
  }
  if (const auto o = YamlReader::child(node, "offset")) {
    const auto v = yaml_.number(*o, what + " mimic offset");
    ok = ok && v.has_value() && unitKnown(type, *o, what + " mimic offset");
    mimic.offset = v.value_or(0.0) * unitScale(type);
  }
  joint.spec.mimic = mimic;
  joint.mimicNode = *source;
  joint.mimicOf = *name;
  return ok;
}

void FigureReader::resolveJointNames(std::vector<ReadJoint>& joints) {
  auto nameOf = [](const ReadJoint& j) -> const std::string& {
    return j.spec.jointName.empty() ? j.spec.name : j.spec.jointName;
  };
  auto moves = [](const ReadJoint& j) {
    return kinematics::jointTraits(j.spec.joint.type).variable != kinematics::JointVariable::None;
  };
  std::map<std::string, std::size_t> byName;  // moving joints only: fixed ones are never keyed
  for (std::size_t i = 1; i < joints.size(); ++i) {
    if (!moves(joints[i])) continue;
    const auto [it, inserted] = byName.emplace(nameOf(joints[i]), i);
    if (!inserted) {
      const ReadJoint& first = joints[it->second];
      yaml_.error(joints[i].nameNode ? *joints[i].nameNode : context_.links[static_cast<std::size_t>(context_.tree.order[i])].node,
                  "two joints are named " + quote(nameOf(joints[i])) + " (the joints of links " +
                      quote(first.spec.name) + " and " + quote(joints[i].spec.name) + ")",
                  {"a joint without a 'name' is named by its link"});
    }
  }
  if (yaml_.failed()) return;
  for (std::size_t i = 1; i < joints.size(); ++i) {
    ReadJoint& joint = joints[i];
    if (!joint.mimicNode) continue;
    const std::string what = "the joint of link " + quote(joint.spec.name);
    const auto found = byName.find(joint.mimicOf);
    if (found == byName.end()) {
      std::string fixedLink;
      for (std::size_t k = 1; k < joints.size() && fixedLink.empty(); ++k)
        if (!moves(joints[k]) && nameOf(joints[k]) == joint.mimicOf) fixedLink = joints[k].spec.name;
      if (!fixedLink.empty()) {
        yaml_.error(*joint.mimicNode, what + " mimics " + quote(joint.mimicOf) + ", the fixed joint of link " +
                                          quote(fixedLink) + ": it has no variable to follow");
        continue;
      }
      std::vector<std::string> names;
      for (const auto& entry : byName) names.push_back(entry.first);
      yaml_.error(*joint.mimicNode, what + " mimics an unknown joint " + quote(joint.mimicOf) +
                                        didYouMean(joint.mimicOf, names));
      continue;
    }
    const ReadJoint& source = joints[found->second];
    if (found->second == i) {
      yaml_.error(*joint.mimicNode, what + " mimics itself");
    } else if (source.spec.mimic) {
      yaml_.error(*joint.mimicNode, what + " mimics " + quote(joint.mimicOf) + ", which is a mimic itself",
                  {"follow the joint " + quote(source.mimicOf) + " that " + quote(joint.mimicOf) +
                   " follows, with the multipliers and offsets combined"});
    } else if (kinematics::jointTraits(source.spec.joint.type).variable !=
               kinematics::jointTraits(joint.spec.joint.type).variable) {
      auto kind = [](const ReadJoint& j) {
        return kinematics::jointTraits(j.spec.joint.type).variable == kinematics::JointVariable::Angle
                   ? "an angle" : "a length";
      };
      yaml_.error(*joint.mimicNode, what + " mimics " + quote(joint.mimicOf) + ", whose variable is " +
                                        kind(source) + " while its own is " + kind(joint) +
                                        ": a mimic follows a joint of its own kind");
    } else {
      joint.spec.mimic->link = static_cast<int>(found->second);
    }
  }
}

void FigureReader::readEndEffector(const YAML::Node& node) {
  if (!yaml_.expectMap(node, "'figure.end_effector'", {"link", "tool"})) return;
  if (const auto link = YamlReader::child(node, "link")) {
    if (const auto name = yaml_.string(*link, "'end_effector.link'")) {
      const int index = scene_.figure.findLink(*name);
      if (index < 0) {
        std::vector<std::string> names;
        for (int i = 0; i < scene_.figure.linkCount(); ++i) names.push_back(scene_.figure.name(i));
        yaml_.error(*link, "unknown end-effector link " + quote(*name) + didYouMean(*name, names));
      } else {
        scene_.endEffectorLink = index;
      }
    }
  }
  if (const auto tool = YamlReader::child(node, "tool")) {
    if (const auto X = readFrame(*tool, "'end_effector.tool'")) scene_.X_LT = *X;
  }
}

}  // namespace

void readUnits(ReaderContext& context, const YAML::Node& root) { FigureReader(context).readUnits(root); }

void readFigure(ReaderContext& context, const YAML::Node& figure) {
  FigureReader(context).readFigure(figure);
}

std::optional<Eigen::Isometry3d> readFrame(ReaderContext& context, const YAML::Node& node,
                                           const std::string& what) {
  return FigureReader(context).readFrame(node, what);
}

}  // namespace articula::scene::detail
