// The URDF reader: XML (tinyxml2) -> the scene's figure and meshes, every error located at its
// element or attribute. The link tree goes through the same LinkTreeBuilder as a YAML figure's.
#include "scene/input_text.hpp"
#include "scene/read_urdf.hpp"

#include <tinyxml2.h>

#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "common/fingerprint.hpp"
#include "image/color.hpp"
#include "kinematics/state_vector.hpp"
#include "scene/joint_sweep.hpp"
#include "scene/link_tree.hpp"
#include "scene/yaml_reader.hpp"

namespace articula::scene::detail {
namespace {

namespace fs = std::filesystem;
using kinematics::JointType;
using tinyxml2::XMLElement;

constexpr std::size_t kMaxErrors = 20;  // as a YAML scene's load
struct TooManyErrors {};

// URDF's joint types that articula poses. floating and planar are refused with a reason.
enum class UrdfJointType { Revolute, Continuous, Prismatic, Fixed };
struct UrdfJointTypeName {
  std::string_view name;
  UrdfJointType type;
};
constexpr std::array kUrdfJointTypes = {UrdfJointTypeName{"revolute", UrdfJointType::Revolute},
                                        UrdfJointTypeName{"continuous", UrdfJointType::Continuous},
                                        UrdfJointTypeName{"prismatic", UrdfJointType::Prismatic},
                                        UrdfJointTypeName{"fixed", UrdfJointType::Fixed}};

JointType figureType(UrdfJointType type) {
  switch (type) {
    case UrdfJointType::Revolute:
    case UrdfJointType::Continuous: return JointType::Revolute;
    case UrdfJointType::Prismatic: return JointType::Prismatic;
    case UrdfJointType::Fixed: return JointType::Fixed;
  }
  return JointType::Fixed;  // not reached: every type is listed above
}

struct UrdfJoint {
  const XMLElement* element = nullptr;
  std::string name;
  UrdfJointType type = UrdfJointType::Fixed;
  std::string parent, child;
  const XMLElement* parentElement = nullptr;
  const XMLElement* childElement = nullptr;
  kinematics::Joint joint;
  std::optional<kinematics::JointLimits> limits;
  const XMLElement* mimic = nullptr;
  std::string mimicked;
  double multiplier = 1.0, offset = 0.0;
};

struct UrdfLink {
  const XMLElement* element = nullptr;
  std::string name;
  int joint = -1;  // the joint whose child it is
};

std::string_view xmlErrorMessage(tinyxml2::XMLError error) {
  switch (error) {
    case tinyxml2::XML_ERROR_PARSING_ELEMENT: return "malformed XML element";
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE: return "malformed XML attribute";
    case tinyxml2::XML_ERROR_PARSING_TEXT: return "malformed XML text";
    case tinyxml2::XML_ERROR_PARSING_CDATA: return "malformed XML CDATA section";
    case tinyxml2::XML_ERROR_PARSING_COMMENT: return "malformed XML comment";
    case tinyxml2::XML_ERROR_PARSING_DECLARATION: return "malformed XML declaration";
    case tinyxml2::XML_ERROR_PARSING_UNKNOWN: return "malformed XML markup";
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT: return "the file is empty: a URDF needs a <robot> element";
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      return "malformed XML: this element is not closed (or is closed by a tag of another name)";
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED: return "XML elements nested too deeply";
    default: return "malformed XML";
  }
}

// A number as URDF writes it (C locale, an optional '+'); nullopt unless finite.
std::optional<double> parseNumber(std::string_view word) {
  if (word.starts_with('+')) word.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), value);
  if (ec != std::errc() || end != word.data() + word.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> result;
  std::size_t at = 0;
  while ((at = text.find_first_not_of(" \t\r\n", at)) != std::string_view::npos) {
    const std::size_t end = std::min(text.find_first_of(" \t\r\n", at), text.size());
    result.push_back(text.substr(at, end - at));
    at = end;
  }
  return result;
}

class UrdfReader {
 public:
  UrdfReader(const fs::path& file, std::string_view text, const LoadOptions& options, PackageFinder& packages,
             Scene& scene, std::vector<Diagnostic>& diagnostics)
      : file_(file), fileName_(file.string()), text_(text), options_(options), packages_(packages),
        scene_(scene), diagnostics_(diagnostics), firstError_(diagnostics.size()) {}

  bool read() {
    try {
      readRobot();
    } catch (const TooManyErrors&) {
    }
    return diagnostics_.size() == firstError_;
  }

 private:
  bool failed() const { return diagnostics_.size() > firstError_; }

  void error(SourceLocation where, std::string message, std::vector<std::string> notes = {}) {
    diagnostics_.push_back({std::move(where), std::move(message), std::move(notes)});
    if (diagnostics_.size() - firstError_ >= kMaxErrors) throw TooManyErrors{};
  }

  // The 1-based column of `needle` in line `line`, searched from column `from`; the line's first
  // non-blank character when it is not there ("\n" never is).
  int column(int line, std::string_view needle, int from = 1) const {
    const std::string_view text = sourceLine(text_, line);
    const std::size_t start = std::min<std::size_t>(static_cast<std::size_t>(from - 1), text.size());
    const std::size_t at = text.find(needle, start);
    if (at != std::string_view::npos) return static_cast<int>(at) + 1;
    const std::size_t first = text.find_first_not_of(" \t");
    return first == std::string_view::npos ? 1 : static_cast<int>(first) + 1;
  }

  SourceLocation at(const XMLElement* element) const {
    const int line = element->GetLineNum();
    return {fileName_, line, column(line, "<" + std::string(element->Name()))};
  }

  // At the attribute's name when it is there, else at the element.
  SourceLocation at(const XMLElement* element, const char* attribute) const {
    const tinyxml2::XMLAttribute* a = element->FindAttribute(attribute);
    if (!a) return at(element);
    const SourceLocation e = at(element);
    const int line = a->GetLineNum();
    const int from = line == e.line ? e.column : 1;
    // After a blank, so that 'name=' is not found inside 'joint_name='.
    const std::string_view text = sourceLine(text_, line);
    const std::size_t blank = text.find(" " + std::string(attribute) + "=", static_cast<std::size_t>(from - 1));
    if (blank != std::string_view::npos) return {fileName_, line, static_cast<int>(blank) + 2};
    return {fileName_, line, column(line, std::string(attribute) + "=", from)};
  }

  std::optional<std::string> required(const XMLElement* element, const char* attribute, const std::string& what) {
    const char* value = element->Attribute(attribute);
    if (!value) {
      error(at(element), what + " needs a '" + attribute + "' attribute");
      return std::nullopt;
    }
    return std::string(value);
  }

  // `count` numbers from the attribute; `fallback` when it is absent (nullopt: it is required).
  std::optional<std::vector<double>> numbers(const XMLElement* element, const char* attribute, std::size_t count,
                                             const std::string& what,
                                             std::optional<std::vector<double>> fallback) {
    const char* value = element->Attribute(attribute);
    if (!value) {
      if (!fallback) error(at(element), what + " needs a '" + attribute + "' attribute");
      return fallback;
    }
    const std::vector<std::string_view> parts = words(value);
    std::vector<double> result;
    for (const std::string_view w : parts) {
      const auto v = parseNumber(w);
      if (!v) {
        error(at(element, attribute), what + " " + attribute + ": " + quote(w) + " is not a finite number");
        return std::nullopt;
      }
      // As in a scene: limits of 1e308 made the joint sweep's curve infinite (exit 3).
      if (std::abs(*v) > kMaxMagnitude) {
        error(at(element, attribute), what + " " + attribute + ": " + quote(w) + " must lie between -1e9 and 1e9",
              {"larger numbers make poses and curves overflow to infinity"});
        return std::nullopt;
      }
      result.push_back(*v);
    }
    if (result.size() != count) {
      error(at(element, attribute), what + " " + attribute + " must be " +
                                        (count == 1 ? std::string("one number") : std::to_string(count) + " numbers") +
                                        ", not " + quote(value));
      return std::nullopt;
    }
    return result;
  }

  std::optional<double> number(const XMLElement* element, const char* attribute, const std::string& what,
                               std::optional<double> fallback) {
    const auto v = numbers(element, attribute, 1, what,
                           fallback ? std::optional<std::vector<double>>(std::vector<double>{*fallback}) : std::nullopt);
    if (!v) return std::nullopt;
    return (*v)[0];
  }

  std::optional<Eigen::Vector3d> vector3(const XMLElement* element, const char* attribute, const std::string& what,
                                         std::optional<Eigen::Vector3d> fallback) {
    const auto v = numbers(element, attribute, 3, what,
                           fallback ? std::optional<std::vector<double>>(std::vector<double>{fallback->x(), fallback->y(), fallback->z()})
                                    : std::nullopt);
    if (!v) return std::nullopt;
    return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
  }

  // A child <origin xyz rpy>: T(xyz) Rz(yaw) Ry(pitch) Rx(roll); the identity when absent.
  std::optional<Eigen::Isometry3d> origin(const XMLElement* element, const std::string& what) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    const XMLElement* o = element->FirstChildElement("origin");
    if (!o) return X;
    const auto xyz = vector3(o, "xyz", what + " origin", Eigen::Vector3d::Zero());
    const auto rpy = vector3(o, "rpy", what + " origin", Eigen::Vector3d::Zero());
    if (!xyz || !rpy) return std::nullopt;
    X.translation() = *xyz;
    X.linear() = kinematics::rpyRotation(rpy->x(), rpy->y(), rpy->z());
    return X;
  }

  void readRobot();
  bool refuseXacro(const XMLElement* element);
  void readMaterials(const XMLElement* robot);
  void readLinks(const XMLElement* robot);
  void readJoints(const XMLElement* robot);
  void readJoint(const XMLElement* element);
  std::optional<LinkTree> buildTree(const XMLElement* robot);
  void buildFigure(const LinkTree& tree);
  std::optional<kinematics::Mimic> resolveMimic(const UrdfJoint& joint,
                                                const std::map<std::string, int, std::less<>>& figureIndex);
  void readGeometry(const UrdfLink& link, int figureIndex);
  void readShape(const XMLElement* element, int figureIndex, const std::string& what);
  std::optional<std::optional<Eigen::Vector3f>> readMaterial(const XMLElement* material, const std::string& what);
  std::optional<Eigen::Vector3f> readRgba(const XMLElement* color, const std::string& what);

  const fs::path& file_;
  std::string fileName_;
  std::string_view text_;
  const LoadOptions& options_;
  PackageFinder& packages_;
  Scene& scene_;
  std::vector<Diagnostic>& diagnostics_;
  std::size_t firstError_;

  std::vector<UrdfLink> links_;  // in document order
  std::map<std::string, int, std::less<>> linkByName_;
  std::vector<UrdfJoint> joints_;  // in document order
  std::map<std::string, int, std::less<>> jointByName_;
  std::map<std::string, std::optional<Eigen::Vector3f>, std::less<>> materials_;  // named ones
  std::set<const UrdfJoint*> inMimicCycle_;  // the joints of a mimic cycle already reported
};

void UrdfReader::readRobot() {
  tinyxml2::XMLDocument doc;
  if (const tinyxml2::XMLError e = doc.Parse(text_.data(), text_.size()); e != tinyxml2::XML_SUCCESS) {
    const int line = std::max(doc.ErrorLineNum(), 0);
    error({fileName_, line, line > 0 ? column(line, "\n") : 0}, std::string(xmlErrorMessage(e)));
    return;
  }
  const XMLElement* robot = doc.RootElement();
  if (!robot) {
    error({fileName_, 0, 0}, "the file has no XML element: a URDF needs a <robot> element");
    return;
  }
  if (std::string_view(robot->Name()) != "robot") {
    error(at(robot), "the root element is <" + std::string(robot->Name()) + ">, not <robot>: this is not a URDF");
    return;
  }
  if (refuseXacro(robot)) return;
  readMaterials(robot);
  readLinks(robot);
  readJoints(robot);
  if (failed()) return;
  const std::optional<LinkTree> tree = buildTree(robot);
  if (!tree || failed()) return;
  buildFigure(*tree);
  if (failed()) return;
  // In document order, so that errors come in the file's order.
  for (const UrdfLink& link : links_) readGeometry(link, scene_.figure.findLink(link.name));
}

// Whether the element or one below it uses xacro (recorded as the one error); declaring the
// namespace alone is fine, as expanded files often keep it.
bool UrdfReader::refuseXacro(const XMLElement* element) {
  const auto advice = [&] { return "articula reads plain URDF: " + xacroAdvice(file_); };
  const std::string_view name = element->Name();
  if (name.starts_with("xacro:")) {
    error(at(element), "<" + std::string(name) + "> is a xacro macro element", {advice()});
    return true;
  }
  for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a; a = a->Next()) {
    const std::string_view value = a->Value();
    if (value.find("${") != std::string_view::npos || value.find("$(") != std::string_view::npos) {
      error(at(element, a->Name()), "attribute '" + std::string(a->Name()) + "' holds a xacro expression " +
                                        quote(value), {advice()});
      return true;
    }
  }
  for (const XMLElement* child = element->FirstChildElement(); child; child = child->NextSiblingElement())
    if (refuseXacro(child)) return true;
  return false;
}

void UrdfReader::readMaterials(const XMLElement* robot) {
  for (const XMLElement* m = robot->FirstChildElement("material"); m; m = m->NextSiblingElement("material")) {
    const auto name = required(m, "name", "robot material");
    if (!name) continue;
    const auto color = readMaterial(m, "material " + quote(*name));
    if (color) materials_.insert_or_assign(*name, *color);
  }
}

void UrdfReader::readLinks(const XMLElement* robot) {
  for (const XMLElement* e = robot->FirstChildElement("link"); e; e = e->NextSiblingElement("link")) {
    const auto name = required(e, "name", "<link>");
    if (!name) continue;
    const auto [first, inserted] = linkByName_.emplace(*name, static_cast<int>(links_.size()));
    if (!inserted) {
      error(at(e, "name"), "duplicate link name " + quote(*name),
            {"the first link named " + quote(*name) + " is at line " +
             std::to_string(links_[static_cast<std::size_t>(first->second)].element->GetLineNum())});
      continue;
    }
    links_.push_back({e, *name, -1});
  }
  if (links_.empty() && !failed()) error(at(robot), "the robot has no <link>: a figure needs at least one");
}

void UrdfReader::readJoints(const XMLElement* robot) {
  for (const XMLElement* e = robot->FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) readJoint(e);
}

void UrdfReader::readJoint(const XMLElement* e) {
  UrdfJoint j;
  j.element = e;
  const auto name = required(e, "name", "<joint>");
  if (!name) return;
  j.name = *name;
  const std::string what = "joint " + quote(j.name);
  if (const auto [first, inserted] = jointByName_.emplace(j.name, static_cast<int>(joints_.size())); !inserted) {
    error(at(e, "name"), "duplicate joint name " + quote(j.name),
          {"the first joint named " + quote(j.name) + " is at line " +
           std::to_string(joints_[static_cast<std::size_t>(first->second)].element->GetLineNum())});
    return;
  }
  const auto type = required(e, "type", what);
  if (!type) return;
  if (*type == "floating" || *type == "planar") {
    error(at(e, "type"), what + " is " + *type +
                             ": articula poses figures with revolute, continuous, prismatic and fixed joints",
          {*type == "floating"
               ? "a floating base is the scene's root placement: drop the joint (and a dummy 'world' link) and "
                 "place the root link with 'figure.root' in a YAML scene that takes its figure from this URDF"
               : "a planar joint is two prismatic joints and a revolute one: write it as three joints with "
                 "two massless links between them"});
    return;
  }
  const auto known = std::find_if(kUrdfJointTypes.begin(), kUrdfJointTypes.end(),
                                  [&](const UrdfJointTypeName& t) { return t.name == *type; });
  if (known == kUrdfJointTypes.end()) {
    std::vector<std::string_view> names;
    for (const UrdfJointTypeName& t : kUrdfJointTypes) names.push_back(t.name);
    error(at(e, "type"), "unknown joint type " + quote(*type) + " of " + what + didYouMean(*type, names),
          {"use " + nameList(names)});
    return;
  }
  j.type = known->type;
  const JointType figure = figureType(j.type);
  for (auto [element, tag, out] : {std::tuple{&j.parentElement, "parent", &j.parent},
                                   std::tuple{&j.childElement, "child", &j.child}}) {
    *element = e->FirstChildElement(tag);
    if (!*element) {
      error(at(e), what + " needs a <" + tag + " link=\"...\"/>");
      return;
    }
    const auto link = required(*element, "link", what + " <" + tag + ">");
    if (!link) return;
    *out = *link;
  }
  const auto X_PJ = origin(e, what);
  if (!X_PJ) return;
  j.joint.type = figure;
  j.joint.X_PJ = *X_PJ;
  if (figure != JointType::Fixed) {
    Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // URDF's default
    if (const XMLElement* a = e->FirstChildElement("axis")) {
      const auto v = vector3(a, "xyz", what + " axis", std::nullopt);
      if (!v) return;
      const double norm = v->norm();
      if (norm == 0.0) {
        error(at(a, "xyz"), what + " axis is zero: a joint needs a direction");
        return;
      }
      if (std::abs(norm - 1.0) > kinematics::kAxisUnitTolerance) {
        static_assert(kinematics::kAxisUnitTolerance == 1e-3, "the message below names the tolerance");
        std::ostringstream m, unit;
        m.precision(9);
        unit.precision(9);
        m << what << " axis has length " << norm << ", not 1 (within 1e-3)";
        unit << "write the unit vector: \"" << v->x() / norm << " " << v->y() / norm << " " << v->z() / norm << "\"";
        error(at(a, "xyz"), m.str(), {unit.str()});
        return;
      }
      axis = *v;
    }
    j.joint.axis = axis;
  }
  if (j.type == UrdfJointType::Revolute || j.type == UrdfJointType::Prismatic) {
    const XMLElement* limit = e->FirstChildElement("limit");
    if (!limit) {
      error(at(e), what + " is " + *type + ": URDF requires its <limit lower=\"...\" upper=\"...\"/>",
            {"a revolute joint without limits is 'continuous'"});
      return;
    }
    const auto lower = number(limit, "lower", what + " limit", 0.0);
    const auto upper = number(limit, "upper", what + " limit", 0.0);
    if (!lower || !upper) return;
    if (*lower > *upper) {
      error(at(limit), what + " limit: the lower limit is above the upper one");
      return;
    }
    j.limits = kinematics::JointLimits{*lower, *upper};
  }
  if (const XMLElement* m = e->FirstChildElement("mimic")) {
    if (figure == JointType::Fixed) {
      error(at(m), what + " is fixed: a <mimic> needs a moving joint");
      return;
    }
    const auto followed = required(m, "joint", what + " <mimic>");
    const auto multiplier = number(m, "multiplier", what + " mimic", 1.0);
    const auto offset = number(m, "offset", what + " mimic", 0.0);
    if (!followed || !multiplier || !offset) return;
    j.mimic = m;
    j.mimicked = *followed;
    j.multiplier = *multiplier;
    j.offset = *offset;
  }
  joints_.push_back(std::move(j));
}

std::optional<LinkTree> UrdfReader::buildTree(const XMLElement* robot) {
  std::vector<std::string> linkNames;
  for (const UrdfLink& l : links_) linkNames.push_back(l.name);
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const UrdfJoint& joint = joints_[j];
    const auto it = linkByName_.find(joint.child);
    if (it == linkByName_.end()) {
      error(at(joint.childElement, "link"), "joint " + quote(joint.name) + " names an unknown child link " +
                                                quote(joint.child) + didYouMean(joint.child, linkNames));
      continue;
    }
    UrdfLink& child = links_[static_cast<std::size_t>(it->second)];
    if (child.joint >= 0) {
      const UrdfJoint& first = joints_[static_cast<std::size_t>(child.joint)];
      error(at(joint.childElement, "link"), "link " + quote(child.name) + " is the child of two joints, " +
                                                quote(first.name) + " and " + quote(joint.name) +
                                                ": a link has one parent",
            {"the joint " + quote(first.name) + " is at line " + std::to_string(first.element->GetLineNum())});
      continue;
    }
    child.joint = static_cast<int>(j);
  }
  if (failed()) return std::nullopt;

  int root = -1;
  for (std::size_t l = 0; l < links_.size(); ++l) {
    if (links_[l].joint >= 0) continue;
    if (root < 0) {
      root = static_cast<int>(l);
      continue;
    }
    const UrdfLink& first = links_[static_cast<std::size_t>(root)];
    error(at(links_[l].element, "name"),
          "link " + quote(links_[l].name) + " is a second root: no joint has it as its child, and " +
              quote(first.name) + " is the root already",
          {"a robot is one tree of links: connect " + quote(links_[l].name) + " with a joint (the root " +
           quote(first.name) + " is at line " + std::to_string(first.element->GetLineNum()) + ")"});
    return std::nullopt;
  }
  if (root < 0) {
    // Every link is a child: following parents from any link must come round.
    std::vector<int> seen(links_.size(), -1);
    std::vector<int> path;
    int l = 0;
    while (l >= 0 && seen[static_cast<std::size_t>(l)] < 0) {
      seen[static_cast<std::size_t>(l)] = static_cast<int>(path.size());
      path.push_back(l);
      const auto parent = linkByName_.find(joints_[static_cast<std::size_t>(links_[static_cast<std::size_t>(l)].joint)].parent);
      l = parent == linkByName_.end() ? -1 : parent->second;
    }
    std::vector<std::string> notes;
    if (l >= 0) {
      std::string chain;
      for (std::size_t p = static_cast<std::size_t>(seen[static_cast<std::size_t>(l)]); p < path.size(); ++p)
        chain += links_[static_cast<std::size_t>(path[p])].name + " -> ";
      notes.push_back("the cycle, each link followed by its parent: " + chain + links_[static_cast<std::size_t>(l)].name);
    }
    error(at(robot), "the robot has no root link: every link is a joint's child, so the joints make a cycle",
          std::move(notes));
    return std::nullopt;
  }

  // The builder's first declaration is the root; the others follow in document order.
  LinkTreeBuilder builder;
  std::vector<Diagnostic> found;
  auto declare = [&](const UrdfLink& l) {
    LinkDeclaration d{.name = l.name, .nameWhere = at(l.element, "name")};
    if (l.joint >= 0) {
      const UrdfJoint& j = joints_[static_cast<std::size_t>(l.joint)];
      d.parent = j.parent;
      d.parentWhere = at(j.parentElement, "link");
    }
    builder.add(std::move(d), found);
  };
  declare(links_[static_cast<std::size_t>(root)]);
  for (std::size_t l = 0; l < links_.size(); ++l)
    if (static_cast<int>(l) != root) declare(links_[l]);
  std::optional<LinkTree> tree = builder.build(found);
  for (Diagnostic& d : found) error(std::move(d.where), std::move(d.message), std::move(d.notes));
  return tree;
}

std::optional<kinematics::Mimic> UrdfReader::resolveMimic(
    const UrdfJoint& joint, const std::map<std::string, int, std::less<>>& figureIndex) {
  kinematics::Mimic mimic{.link = -1, .multiplier = joint.multiplier, .offset = joint.offset};
  const UrdfJoint* follower = &joint;
  // A mimic of a mimic follows the end of the chain: q = m1 (m2 q0 + o2) + o1.
  for (std::size_t steps = 0; follower->mimic; ++steps) {
    const std::string what = "joint " + quote(follower->name);
    const auto it = jointByName_.find(follower->mimicked);
    if (it == jointByName_.end()) {
      std::vector<std::string> names;
      for (const UrdfJoint& j : joints_) names.push_back(j.name);
      error(at(follower->mimic, "joint"), what + " mimics an unknown joint " + quote(follower->mimicked) +
                                              didYouMean(follower->mimicked, names));
      return std::nullopt;
    }
    const UrdfJoint& followed = joints_[static_cast<std::size_t>(it->second)];
    if (&followed == &joint || steps > joints_.size()) {
      // Reported once, at the first of its joints.
      if (inMimicCycle_.count(&joint)) return std::nullopt;
      for (const UrdfJoint* j = &joint; j->mimic && inMimicCycle_.insert(j).second;)
        j = &joints_[static_cast<std::size_t>(jointByName_.at(j->mimicked))];
      error(at(joint.mimic, "joint"), "joint " + quote(joint.name) +
                                          " is part of a cycle of mimic joints: each follows the next, none moves");
      return std::nullopt;
    }
    const JointType kind = figureType(followed.type);
    if (kind == JointType::Fixed) {
      error(at(follower->mimic, "joint"),
            what + " mimics " + quote(followed.name) + ", a fixed joint: it has no variable to follow");
      return std::nullopt;
    }
    if (kind != figureType(follower->type)) {
      error(at(follower->mimic, "joint"), what + " mimics " + quote(followed.name) +
                                              ", a joint of another kind: a revolute joint follows an angle, a "
                                              "prismatic one a length");
      return std::nullopt;
    }
    if (follower != &joint) {
      mimic.offset += mimic.multiplier * follower->offset;
      mimic.multiplier *= follower->multiplier;
    }
    follower = &followed;
  }
  mimic.link = figureIndex.at(follower->child);
  return mimic;
}

void UrdfReader::buildFigure(const LinkTree& tree) {
  // tree declarations: the root first, then the others in document order.
  std::vector<int> linkOfDeclaration;
  for (std::size_t l = 0; l < links_.size(); ++l)
    if (links_[l].joint < 0) linkOfDeclaration.push_back(static_cast<int>(l));
  for (std::size_t l = 0; l < links_.size(); ++l)
    if (links_[l].joint >= 0) linkOfDeclaration.push_back(static_cast<int>(l));
  std::map<std::string, int, std::less<>> figureIndex;
  for (std::size_t f = 0; f < tree.order.size(); ++f)
    figureIndex.emplace(links_[static_cast<std::size_t>(linkOfDeclaration[static_cast<std::size_t>(tree.order[f])])].name,
                        static_cast<int>(f));

  std::vector<kinematics::LinkSpec> specs;
  std::vector<bool> continuous;
  for (const int d : tree.order) {
    const UrdfLink& link = links_[static_cast<std::size_t>(linkOfDeclaration[static_cast<std::size_t>(d)])];
    kinematics::LinkSpec spec;
    spec.name = link.name;
    if (link.joint >= 0) {
      const UrdfJoint& j = joints_[static_cast<std::size_t>(link.joint)];
      spec.parent = figureIndex.at(j.parent);
      spec.joint = j.joint;
      spec.limits = j.limits;
      spec.jointName = j.name;
      if (j.mimic) spec.mimic = resolveMimic(j, figureIndex);
      if (j.joint.type != JointType::Fixed) continuous.push_back(j.type == UrdfJointType::Continuous);
    }
    specs.push_back(std::move(spec));
  }
  if (failed()) return;
  scene_.figure = kinematics::Figure(std::move(specs));
  scene_.jointUnitScale.assign(static_cast<std::size_t>(scene_.figure.dof()), 1.0);  // SI, as URDF
  scene_.continuousJoint = std::move(continuous);
  // The end effector: the link farthest from the root (in joints; the first such in figure order),
  // the tool flange of an arm.
  std::vector<int> depth(static_cast<std::size_t>(scene_.figure.linkCount()), 0);
  scene_.endEffectorLink = 0;
  for (int l = 1; l < scene_.figure.linkCount(); ++l) {
    depth[static_cast<std::size_t>(l)] = depth[static_cast<std::size_t>(scene_.figure.parent(l))] + 1;
    if (depth[static_cast<std::size_t>(l)] > depth[static_cast<std::size_t>(scene_.endEffectorLink)])
      scene_.endEffectorLink = l;
  }
}

std::optional<Eigen::Vector3f> UrdfReader::readRgba(const XMLElement* color, const std::string& what) {
  const auto rgba = numbers(color, "rgba", 4, what + " color", std::nullopt);
  if (!rgba) return std::nullopt;
  for (const double c : *rgba)
    if (c < 0 || c > 1) {
      error(at(color, "rgba"), what + " color rgba components must lie in 0..1");
      return std::nullopt;
    }
  // Written as display (sRGB) values, as a YAML scene's colours; lighting works in linear RGB. The
  // alpha is ignored: articula draws opaque surfaces.
  return Eigen::Vector3f(static_cast<float>(image::srgbToLinear((*rgba)[0])),
                         static_cast<float>(image::srgbToLinear((*rgba)[1])),
                         static_cast<float>(image::srgbToLinear((*rgba)[2])));
}

// The material's colour (nullopt inside: it gives none, a texture say); nullopt after an error.
std::optional<std::optional<Eigen::Vector3f>> UrdfReader::readMaterial(const XMLElement* material,
                                                                      const std::string& what) {
  if (const XMLElement* color = material->FirstChildElement("color")) {
    const auto rgb = readRgba(color, what);
    if (!rgb) return std::nullopt;
    return std::optional<Eigen::Vector3f>(*rgb);
  }
  return std::optional<Eigen::Vector3f>();
}

void UrdfReader::readGeometry(const UrdfLink& link, int figureIndex) {
  const bool visual = options_.geometry == UrdfGeometry::Visual;
  const char* tag = visual ? "visual" : "collision";
  int n = 0;
  for (const XMLElement* e = link.element->FirstChildElement(tag); e; e = e->NextSiblingElement(tag)) {
    const std::string what = std::string(tag) + " " + std::to_string(++n) + " of link " + quote(link.name);
    const std::size_t before = scene_.meshes.size();
    readShape(e, figureIndex, what);
    if (!visual || scene_.meshes.size() == before) continue;
    // A visual's colour: its material's, inline or named at the robot level, for a shape and for
    // the parts of a mesh file that have no material of their own (as RViz: a Collada or glTF
    // file's own materials win); with none, the palette.
    const XMLElement* material = e->FirstChildElement("material");
    if (!material) continue;
    auto color = readMaterial(material, what + " material");
    if (!color) continue;
    if (const char* name = material->Attribute("name"); name && !material->FirstChildElement("color")) {
      const auto named = materials_.find(std::string_view(name));
      if (named == materials_.end() && !material->FirstChildElement("texture")) {
        std::vector<std::string> names;
        for (const auto& [known, c] : materials_) names.push_back(known);
        error(at(material, "name"), what + " uses the material " + quote(name) +
                                        ", which is defined neither here nor at the robot level" +
                                        didYouMean(name, names));
        continue;
      }
      if (named != materials_.end()) color = named->second;
    } else if (name && *color) {
      materials_.try_emplace(name, *color);  // as in ROS: later links may name it
    }
    scene_.meshes.back().attachment.defaultColor = *color;
  }
}

void UrdfReader::readShape(const XMLElement* element, int figureIndex, const std::string& what) {
  const auto X = origin(element, what);
  if (!X) return;
  const XMLElement* geometry = element->FirstChildElement("geometry");
  const XMLElement* shape = geometry ? geometry->FirstChildElement() : nullptr;
  if (!shape) {
    error(at(geometry ? geometry : element), what + " needs a <geometry> with a mesh, box, cylinder or sphere");
    return;
  }
  MeshSpec mesh;
  mesh.attachment.link = figureIndex;
  mesh.attachment.X_LM = Eigen::Affine3d(X->matrix());
  mesh.where = at(shape);
  auto positive = [&](const char* attribute, double& out) {
    const auto v = number(shape, attribute, what + " " + shape->Name(), std::nullopt);
    if (v && *v <= 0) error(at(shape, attribute), what + " " + shape->Name() + " " + attribute + " must be positive");
    if (!v || *v <= 0) return false;
    out = *v;
    return true;
  };
  const std::string_view kind = shape->Name();
  if (kind == "mesh") {
    const auto filename = required(shape, "filename", what + " mesh");
    if (!filename) return;
    const auto scale = vector3(shape, "scale", what + " mesh", Eigen::Vector3d::Ones());
    if (!scale) return;
    if ((scale->array() == 0).any()) {
      error(at(shape, "scale"), what + " mesh scale must not be zero");
      return;
    }
    const PathRules rules{.folder = fs::absolute(file_).parent_path(),
                          .folderName = "the URDF's folder",
                          .rule = "a URDF may read files only under its own folder and the package folders",
                          .allowedPaths = options_.allowedPaths,
                          .packages = packages_};
    auto resolved = resolveFileReference(*filename, "mesh file", rules);
    if (auto* problem = std::get_if<PathProblem>(&resolved)) {
      error(at(shape, "filename"), what + ": " + problem->message, problem->notes);
      return;
    }
    mesh.kind = MeshSpec::Kind::File;
    mesh.file = std::get<fs::path>(resolved);
    mesh.reference = *filename;
    mesh.where = at(shape, "filename");
    mesh.attachment.X_LM.linear() = mesh.attachment.X_LM.linear() * scale->asDiagonal();
  } else if (kind == "box") {
    const auto size = vector3(shape, "size", what + " box", std::nullopt);
    if (!size) return;
    if ((size->array() <= 0).any()) {
      error(at(shape, "size"), what + " box size must be positive");
      return;
    }
    mesh.kind = MeshSpec::Kind::Box;
    mesh.size = *size;
  } else if (kind == "cylinder") {
    mesh.kind = MeshSpec::Kind::Cylinder;  // URDF's is along z and centred, as articula's
    const bool radius = positive("radius", mesh.radius);
    if (!positive("length", mesh.length) || !radius) return;
  } else if (kind == "sphere") {
    mesh.kind = MeshSpec::Kind::Sphere;
    if (!positive("radius", mesh.radius)) return;
  } else {
    error(at(shape), "unknown geometry <" + std::string(kind) + "> in " + what + " (use mesh, box, cylinder or sphere)");
    return;
  }
  scene_.meshes.push_back(std::move(mesh));
}

}  // namespace

bool readUrdfFigure(const fs::path& file, std::string_view text, const LoadOptions& options, PackageFinder& packages,
                    Scene& scene, std::vector<Diagnostic>& diagnostics) {
  return UrdfReader(file, text, options, packages, scene, diagnostics).read();
}

void makeDefaultClip(Scene& scene) { setJointSweep(scene); }

std::string xacroAdvice(const fs::path& file) {
  fs::path expanded = file.filename();
  if (expanded.extension() == ".xacro") expanded = expanded.stem();  // robot.urdf.xacro -> robot.urdf
  if (expanded.extension() != ".urdf") expanded += ".urdf";          // robot.xacro -> robot.urdf
  else if (file.extension() != ".xacro") expanded = expanded.stem().string() + ".expanded.urdf";
  return "expand it first: xacro " + file.filename().string() + " > " + expanded.string();
}

Scene loadUrdf(const fs::path& file, const LoadOptions& options) {
  const std::string read = readSceneInput(file, "the URDF file", "no such URDF file");
  std::string_view text = read;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);

  Scene scene;
  scene.file = file;
  scene.name = file.stem().string();
  Fingerprint fingerprint;
  fingerprint.add(text);
  scene.textFingerprint = fingerprint.value();
  scene.lengthUnit = "m";
  scene.angleUnit = "rad";
  scene.lengthScale = 1.0;
  scene.angleScale = 1.0;
  PackageFinder packages(options.packagePaths);
  std::vector<Diagnostic> diagnostics;
  if (!readUrdfFigure(file, text, options, packages, scene, diagnostics))
    throw SceneError(formatDiagnostics(diagnostics, SourceText{file.string(), text}), diagnostics);
  makeDefaultClip(scene);
  scene.readableFolders = readableFolders(file, options.allowedPaths, options.packagePaths);
  return scene;
}

}  // namespace articula::scene::detail
