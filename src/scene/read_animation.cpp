// The animation section: channels and keyframes into located raw channels, their checks (key
// order, joint limits), the clip's timing, and the root's three angles folded into one rotation
// when they are keyed together.
#include <algorithm>
#include <array>
#include <cmath>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>

#include "kinematics/state_vector.hpp"
#include "scene/names.hpp"
#include "scene/read_trajectory.hpp"
#include "scene/reader_context.hpp"

namespace articula::scene::detail {
namespace {

// One channel as read, with the nodes that later checks point at.
struct RawChannel {
  ChannelTarget target;
  std::string name;
  YAML::Node where;
  animation::ChannelSpec spec;
  std::vector<YAML::Node> keyNodes;    // each key, for errors about its time
  std::vector<YAML::Node> valueNodes;  // each key's value, for errors about the value
  bool fromKeyframes = false;
};

const auto kInterpolationNames = interpolationNames();
const auto kExtrapolationNames = extrapolationNames();
constexpr auto kRootComponentNames = namesOf(kRootComponents);

class AnimationReader : SectionReader {
 public:
  explicit AnimationReader(ReaderContext& context) : SectionReader(context) {}

  void readAnimation(const YAML::Node& node);

 private:
  using TargetKey = std::pair<int, int>;  // (kind, index)
  static TargetKey targetKey(const ChannelTarget& t) { return {static_cast<int>(t.kind), t.index}; }

  std::optional<animation::Interpolation> readInterpolation(const YAML::Node& node, const std::string& what);
  std::optional<animation::Extrapolation> readExtrapolation(const YAML::Node& node, const std::string& what);
  std::optional<ChannelTarget> readTarget(const YAML::Node& node, std::string_view name, std::string_view what);
  // The joint variable a joint name keys, or nullopt with the message and notes that say why not.
  std::optional<int> keyedJoint(std::string_view name, std::string_view what, Diagnostic& why) const;
  void readTrajectory(const YAML::Node& node);
  double targetScale(const ChannelTarget& target) const;
  // Whether the value at node, of target, has its unit (angles need 'units.angle').
  bool unitKnown(const ChannelTarget& target, const YAML::Node& node, const std::string& what);
  std::optional<animation::Key> readKey(const YAML::Node& node, double valueScale, const std::string& what);
  void readChannels(const YAML::Node& channels);
  void readKeyframes(const YAML::Node& keyframes);
  void finishChannels();
  void readTiming(const YAML::Node& node);
  // Whether the root's angles became scene_.rootRotation.
  bool foldRootRotation();
  void buildClip(bool rootAnglesFolded);

  animation::Timing timing_;
  std::vector<RawChannel> raw_;
  animation::Interpolation defaultInterpolation_ = animation::Interpolation::CatmullRom;
  animation::Extrapolation defaultExtrapolation_ = animation::Extrapolation::Hold;
  std::map<TargetKey, std::size_t> byTarget_;  // -> index in raw_
  // -> the first channel naming it, also when that channel failed and never reached raw_
  // (byTarget_ holds only channels that did).
  std::map<TargetKey, YAML::Node> firstChannel_;
};

std::optional<animation::Interpolation> AnimationReader::readInterpolation(const YAML::Node& node,
                                                                            const std::string& what) {
  const auto index = yaml_.oneOf(node, {.what = "interpolation", .label = what}, kInterpolationNames);
  if (!index) return std::nullopt;
  return animation::allInterpolations[*index];
}

std::optional<animation::Extrapolation> AnimationReader::readExtrapolation(const YAML::Node& node,
                                                                            const std::string& what) {
  const auto index = yaml_.oneOf(node, {.what = "extrapolation", .label = what}, kExtrapolationNames);
  if (!index) return std::nullopt;
  return animation::allExtrapolations[*index];
}

std::optional<ChannelTarget> AnimationReader::readTarget(const YAML::Node& node, std::string_view name,
                                                         std::string_view what) {
  std::string n(name);
  if (n.rfind("root.", 0) == 0) {
    n = n.substr(5);
    const auto index = yaml_.choose(node, n, kRootComponentNames,
                                    std::string(what) + " names an unknown root component " + quote(n),
                                    "use position.x|y|z or rotation.psi_x|theta_y|phi_z");
    if (!index) return std::nullopt;
    return kRootComponents[*index].target;
  }
  Diagnostic why;
  const auto joint = keyedJoint(n, what, why);
  if (!joint) {
    yaml_.error(node, std::move(why.message), std::move(why.notes));
    return std::nullopt;
  }
  return ChannelTarget{ChannelTarget::Kind::Joint, *joint};
}

std::optional<int> AnimationReader::keyedJoint(std::string_view name, std::string_view what, Diagnostic& why) const {
  const std::string n(name);
  const kinematics::Figure& figure = scene_.figure;
  const int joint = figure.findJoint(n);
  const int link = figure.findLink(n);
  if (joint < 0 && link > 0 && figure.jointIndex(link) >= 0) {
    why.message = std::string(what) + " names link " + quote(n) + ", whose joint is named " +
                  quote(figure.jointName(figure.jointIndex(link)));
    why.notes = {"key a joint by its joint name: " + figure.jointName(figure.jointIndex(link))};
    return std::nullopt;
  }
  if (joint < 0 && link < 0) {
    std::vector<std::string> names;
    for (int j = 0; j < figure.dof(); ++j) names.push_back(figure.jointName(j));
    why.message = std::string(what) + " names an unknown joint " + quote(n) + didYouMean(n, names);
    why.notes = {"a joint is named by its 'name', or by the link it moves when it has none; the root "
                 "placement by root.position.x|y|z or root.rotation.psi_x|theta_y|phi_z"};
    return std::nullopt;
  }
  if (joint < 0) {
    why.message = std::string(what) + " names link " + quote(n) +
                  (link == 0 ? ", the root, which has no joint (animate root.position.x etc.)"
                             : ", whose joint is fixed: it has no variable to animate");
    return std::nullopt;
  }
  if (const auto& mimic = figure.mimic(joint)) {
    const std::string& source = figure.jointName(mimic->link);
    why.message = std::string(what) + " keys " + quote(n) + ", which is a mimic of " + quote(source);
    why.notes = {"a mimic joint follows its source: key " + source};
    return std::nullopt;
  }
  return joint;
}

double AnimationReader::targetScale(const ChannelTarget& target) const {
  switch (target.kind) {
    case ChannelTarget::Kind::Joint: return scene_.jointUnitScale[static_cast<std::size_t>(target.index)];
    case ChannelTarget::Kind::RootPosition: return units_.length;
    case ChannelTarget::Kind::RootAngle: return units_.angle;
  }
  return 1.0;
}

bool AnimationReader::unitKnown(const ChannelTarget& target, const YAML::Node& node, const std::string& what) {
  const bool angle = target.kind == ChannelTarget::Kind::RootAngle ||
                     (target.kind == ChannelTarget::Kind::Joint &&
                      kinematics::jointTraits(scene_.figure.joint(scene_.figure.linkOfJoint(target.index)).type).variable ==
                          kinematics::JointVariable::Angle);
  return !angle || angleHasUnit(node, what);
}

std::optional<animation::Key> AnimationReader::readKey(const YAML::Node& node, double valueScale, const std::string& what) {
  animation::Key key;
  if (node.IsSequence()) {
    const auto v = yaml_.numbers(node, 2, what + " [t, v]");
    if (!v) return std::nullopt;
    key.t = (*v)[0];
    key.v = (*v)[1] * valueScale;
    return key;
  }
  if (!yaml_.expectMap(node, what, {"t", "v", "interpolation", "in", "out", "tension", "continuity", "bias"}))
    return std::nullopt;
  bool ok = true;
  if (const auto t = yaml_.required(node, "t", what)) {
    const auto v = yaml_.number(*t, what + " time t");
    ok = ok && v.has_value();
    key.t = v.value_or(0);
  } else ok = false;
  if (const auto value = yaml_.required(node, "v", what)) {
    const auto v = yaml_.number(*value, what + " value v");
    ok = ok && v.has_value();
    key.v = v.value_or(0) * valueScale;
  } else ok = false;
  if (const auto i = YamlReader::child(node, "interpolation")) {
    key.interpolation = readInterpolation(*i, what + " interpolation");
    ok = ok && key.interpolation.has_value();
  }
  auto handle = [&](const char* name, bool forward) -> std::optional<animation::Handle> {
    const auto h = YamlReader::child(node, name);
    if (!h) return std::nullopt;
    const auto v = yaml_.numbers(*h, 2, what + " handle '" + name + "' [dt, dv]");
    if (!v) {
      ok = false;
      return std::nullopt;
    }
    if (forward ? (*v)[0] < 0 : (*v)[0] > 0) {
      std::ostringstream m;
      m << what << " handle '" << name << "' must point " << (forward ? "forward" : "backward")
        << " in time (dt " << (forward ? ">=" : "<=") << " 0), not dt = " << (*v)[0];
      yaml_.error(*h, m.str(),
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
      const auto v = yaml_.number(*n, what + " " + name);
      if (v && std::abs(*v) > 1.0) {
        yaml_.error(*n, what + " " + name + " must lie in [-1, 1], not " + n->Scalar());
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

void AnimationReader::readAnimation(const YAML::Node& node) {
  if (node.IsDefined() && !node.IsNull()) {
    if (!yaml_.expectMap(node, "'animation'",
                         {"fps", "duration", "loop", "interpolation", "extrapolation", "channels", "keyframes", "trajectory"}))
      return;
    if (const auto fps = YamlReader::child(node, "fps")) {
      const auto v = yaml_.number(*fps, "'animation.fps'");
      if (v && *v <= 0) yaml_.error(*fps, "'animation.fps' must be positive, not " + fps->Scalar());
      else if (v && *v > 1000) yaml_.error(*fps, "'animation.fps' of " + fps->Scalar() + " is beyond 1000 frames a second");
      if (v) timing_.fps = *v;
    }
    if (const auto i = YamlReader::child(node, "interpolation"))
      defaultInterpolation_ = readInterpolation(*i, "'animation.interpolation'").value_or(defaultInterpolation_);
    if (const auto e = YamlReader::child(node, "extrapolation"))
      defaultExtrapolation_ = readExtrapolation(*e, "'animation.extrapolation'").value_or(defaultExtrapolation_);
    if (const auto channels = YamlReader::child(node, "channels");
        channels && yaml_.expectSequence(*channels, "'animation.channels'"))
      readChannels(*channels);
    if (const auto keyframes = YamlReader::child(node, "keyframes");
        keyframes && yaml_.expectSequence(*keyframes, "'animation.keyframes'"))
      readKeyframes(*keyframes);
    if (const auto trajectory = YamlReader::child(node, "trajectory")) readTrajectory(*trajectory);
    finishChannels();
    if (yaml_.failed()) return;
    readTiming(node);
  }
  if (yaml_.failed()) return;
  scene_.timing = timing_;
  buildClip(foldRootRotation());
}

void AnimationReader::readChannels(const YAML::Node& channels) {
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const YAML::Node ch = channels[c];
    const std::string what = "channel " + std::to_string(c + 1);
    if (!yaml_.expectMap(ch, what, {"joint", "root", "interpolation", "extrapolation", "keys"})) continue;
    RawChannel rc;
    rc.where = ch;
    const auto joint = YamlReader::child(ch, "joint");
    const auto root = YamlReader::child(ch, "root");
    if (joint && root) {
      yaml_.error(*root, what + " names both a 'joint' and a 'root' component: one channel animates one value");
      continue;
    }
    if (!joint && !root) {
      yaml_.error(ch, what + " needs 'joint: LINK' or 'root: position.x|y|z / rotation.psi_x|theta_y|phi_z'");
      continue;
    }
    const YAML::Node targetNode = joint ? *joint : *root;
    const auto targetName = yaml_.string(targetNode, what + (joint ? " joint" : " root"));
    if (!targetName) continue;
    const auto target = readTarget(targetNode, joint ? *targetName : "root." + *targetName, what);
    if (!target) continue;
    rc.target = *target;
    rc.name = joint ? *targetName : "root." + *targetName;
    if (const auto [it, inserted] = firstChannel_.emplace(targetKey(rc.target), ch); !inserted) {
      yaml_.error(targetNode, rc.name + " is keyed twice",
                  {"its first channel is at line " + std::to_string(yaml_.at(it->second).line)});
      continue;
    }
    rc.spec.interpolation = defaultInterpolation_;
    rc.spec.extrapolation = defaultExtrapolation_;
    if (const auto i = YamlReader::child(ch, "interpolation"))
      rc.spec.interpolation = readInterpolation(*i, what + " interpolation").value_or(rc.spec.interpolation);
    if (const auto e = YamlReader::child(ch, "extrapolation"))
      rc.spec.extrapolation = readExtrapolation(*e, what + " extrapolation").value_or(rc.spec.extrapolation);
    const auto keys = yaml_.required(ch, "keys", what);
    if (!keys || !yaml_.expectSequence(*keys, what + " keys")) continue;
    if (keys->size() == 0) {
      yaml_.error(*keys, what + " (" + rc.name + ") has no keys: give at least one [t, v]");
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
    if (!rc.valueNodes.empty() && !unitKnown(rc.target, rc.valueNodes.front(), "the value of " + rc.name)) continue;
    byTarget_.emplace(targetKey(rc.target), raw_.size());
    raw_.push_back(std::move(rc));
  }
}

void AnimationReader::readKeyframes(const YAML::Node& keyframes) {
  for (std::size_t f = 0; f < keyframes.size(); ++f) {
    const YAML::Node kf = keyframes[f];
    const std::string what = "keyframe " + std::to_string(f + 1);
    if (!yaml_.expectMap(kf, what, {"t", "pose", "interpolation"})) continue;
    const auto tNode = yaml_.required(kf, "t", what);
    const auto pose = yaml_.required(kf, "pose", what);
    if (!tNode || !pose) continue;
    const auto t = yaml_.number(*tNode, what + " time t");
    if (!t || !pose->IsMap()) {
      if (!pose->IsMap()) yaml_.error(*pose, what + " pose must be a mapping of joint names to values");
      continue;
    }
    std::optional<animation::Interpolation> interpolation;
    if (const auto i = YamlReader::child(kf, "interpolation"))
      interpolation = readInterpolation(*i, what + " interpolation");
    std::set<std::string> seen;
    for (const auto& entry : *pose) {
      const auto name = yaml_.string(entry.first, what + " pose key");
      if (!name) continue;
      if (!seen.insert(*name).second) {
        yaml_.error(entry.first, "duplicate key " + quote(*name) + " in " + what + " pose");
        continue;
      }
      const auto target = readTarget(entry.first, *name, what);
      if (!target) continue;
      const auto value = yaml_.number(entry.second, what + " value of " + *name);
      if (!value || !unitKnown(*target, entry.second, what + " value of " + *name)) continue;
      auto it = byTarget_.find(targetKey(*target));
      if (const auto channel = firstChannel_.find(targetKey(*target)); channel != firstChannel_.end()) {
        yaml_.error(entry.first, *name + " is keyed both in 'channels' and in 'keyframes'",
                    {"its channel is at line " + std::to_string(yaml_.at(channel->second).line) +
                     "; key a joint one way only"});
        continue;
      }
      if (it == byTarget_.end()) {
        RawChannel rc;
        rc.target = *target;
        rc.name = *name;
        rc.where = entry.first;
        rc.fromKeyframes = true;
        rc.spec.interpolation = defaultInterpolation_;
        rc.spec.extrapolation = defaultExtrapolation_;
        it = byTarget_.emplace(targetKey(*target), raw_.size()).first;
        raw_.push_back(std::move(rc));
      }
      animation::Key key;
      key.t = *t;
      key.v = *value * targetScale(*target);
      key.interpolation = interpolation;
      raw_[it->second].spec.keys.push_back(key);
      raw_[it->second].keyNodes.push_back(entry.second);
      raw_[it->second].valueNodes.push_back(entry.second);
    }
  }
}

void AnimationReader::readTrajectory(const YAML::Node& node) {
  const std::string what = "'animation.trajectory'";
  animation::Interpolation interpolation = animation::Interpolation::Linear;
  YAML::Node fileNode = node;  // reset(), never '=': yaml-cpp's assignment writes into the tree
  if (node.IsMap()) {
    if (!yaml_.expectMap(node, what, {"file", "interpolation"})) return;
    const auto file = yaml_.required(node, "file", what);
    if (!file) return;
    fileNode.reset(*file);
    if (const auto i = YamlReader::child(node, "interpolation")) {
      const auto kind = readInterpolation(*i, what + " interpolation");
      if (!kind) return;
      interpolation = *kind;
    }
  }
  const auto value = yaml_.string(fileNode, what + " file");
  if (!value) return;
  const auto path = resolveInputFile(context_, fileNode, *value, "trajectory file");
  if (!path) return;
  std::vector<Diagnostic> found;
  const std::string shown = (context_.file.parent_path() / *value).string();
  const std::optional<Trajectory> t = readTrajectoryFile(*path, shown, found);
  yaml_.report(std::move(found));
  if (!t) return;
  for (std::size_t j = 0; j < t->joints.size(); ++j) {
    const std::string& name = t->joints[j];
    Diagnostic why;
    const auto joint = keyedJoint(name, "the trajectory", why);
    if (!joint) {
      yaml_.error(t->jointWhere[j], std::move(why.message), std::move(why.notes));
      continue;
    }
    const ChannelTarget target{ChannelTarget::Kind::Joint, *joint};
    std::optional<YAML::Node> keyed;
    if (const auto channel = firstChannel_.find(targetKey(target)); channel != firstChannel_.end()) keyed = channel->second;
    else if (const auto raw = byTarget_.find(targetKey(target)); raw != byTarget_.end()) keyed = raw_[raw->second].where;
    if (keyed) {
      yaml_.error(t->jointWhere[j], quote(name) + " is both in the trajectory and keyed in the scene",
                  {"it is keyed at " + yaml_.at(*keyed).file + ":" + std::to_string(yaml_.at(*keyed).line) +
                   "; give each joint one source"});
      continue;
    }
    // Recorded values outside a joint's limits are errors, as keys outside them are.
    const int link = scene_.figure.linkOfJoint(*joint);
    const auto& limits = scene_.figure.limits(link);
    const double slack = limits ? 1e-9 * std::max(1.0, std::abs(limits->upper - limits->lower)) : 0.0;
    RawChannel rc;
    rc.target = target;
    rc.name = name;
    rc.where = fileNode;
    rc.spec.interpolation = interpolation;
    rc.spec.extrapolation = animation::Extrapolation::Hold;
    bool ok = true;
    for (std::size_t k = 0; k < t->times.size(); ++k) {
      const double v = t->values[j][k];
      if (limits && ok && (v < limits->lower - slack || v > limits->upper + slack)) {
        std::ostringstream m;
        m.precision(15);
        m << t->label(k, j) << " at t = " << t->times[k] << " s is " << v << ", outside its joint limits ["
          << limits->lower << ", " << limits->upper << "] "
          << (kinematics::jointTraits(scene_.figure.joint(link).type).variable == kinematics::JointVariable::Angle ? "rad" : "m");
        yaml_.error(t->where(k, j), m.str());
        ok = false;
      }
      rc.spec.keys.push_back({.t = t->times[k], .v = v});
      // Later checks of key order and limits point at the scene's 'trajectory' entry: this
      // reader has checked both already, in the trajectory's own file.
      rc.keyNodes.push_back(fileNode);
      rc.valueNodes.push_back(fileNode);
    }
    if (!ok) continue;
    firstChannel_.emplace(targetKey(target), fileNode);
    byTarget_.emplace(targetKey(target), raw_.size());
    raw_.push_back(std::move(rc));
  }
}

void AnimationReader::readTiming(const YAML::Node& node) {
  // Without a 'duration' the clip ends at the last key; that key then answers for its length.
  double lastKey = 0;
  std::optional<YAML::Node> lastKeyNode;
  for (const RawChannel& rc : raw_) {
    if (rc.spec.keys.back().t > lastKey) {
      lastKey = rc.spec.keys.back().t;
      lastKeyNode = rc.keyNodes.back();
    }
  }
  timing_.duration = lastKey;
  const auto d = YamlReader::child(node, "duration");
  if (d) {
    const auto v = yaml_.number(*d, "'animation.duration'");
    if (v && *v < 0) yaml_.error(*d, "'animation.duration' must not be negative");
    if (v) timing_.duration = *v;
  }
  if (!yaml_.failed() && timing_.duration * timing_.fps > 1e7) {
    std::ostringstream m;
    m.precision(15);
    if (d)
      m << "'animation.duration' of " << d->Scalar() << " s makes ";
    else
      m << "the clip ends at its last key, t = " << timing_.duration << " s, which makes ";
    m << std::fixed << std::setprecision(0) << std::floor(timing_.duration * timing_.fps)
      << " frames at " << std::defaultfloat << std::setprecision(15) << timing_.fps
      << " fps: the limit is 10 million";
    yaml_.error(d ? *d : *lastKeyNode, m.str());
  }
  bool allCycle = !raw_.empty();
  for (const RawChannel& rc : raw_) {
    using E = animation::Extrapolation;
    const E e = rc.spec.extrapolation;
    allCycle = allCycle && (e == E::Cycle || e == E::CycleOffset || e == E::PingPong);
  }
  timing_.loop = allCycle;
  const auto l = YamlReader::child(node, "loop");
  if (l) {
    if (const auto v = yaml_.boolean(*l, "'animation.loop'")) timing_.loop = *v;
  }
  if (timing_.loop && timing_.duration <= 0 && !yaml_.failed()) {
    yaml_.error(d ? *d : (l ? *l : node),
             "a looping clip needs a positive duration, and this one lasts 0 s",
             {d ? "'animation.duration' is 0"
                : std::string("the clip ends at its last key, t = 0; give 'animation.duration' "
                              "or a later key") +
                      (l ? "" : " (the clip loops because every channel cycles)")});
  }
}

bool AnimationReader::foldRootRotation() {
  // A root keyed in all three angles at the same times turns as one rotation (quaternion slerp
  // or spline) rather than three separate angles, which would wobble.
  std::array<const RawChannel*, 3> angles{};
  for (const RawChannel& rc : raw_)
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
    try {
      scene_.rootRotation.emplace(std::move(keys), angles[0]->spec.interpolation, angles[0]->spec.extrapolation);
    } catch (const std::invalid_argument& e) {
      yaml_.error(angles[0]->where, "the root's rotation: " + animationCoreReason(e));
    }
  }
  return asRotation;
}

void AnimationReader::buildClip(bool rootAnglesFolded) {
  std::vector<animation::Clip::Track> tracks;
  for (RawChannel& rc : raw_) {
    if (rootAnglesFolded && rc.target.kind == ChannelTarget::Kind::RootAngle) continue;
    scene_.channels.push_back({rc.target, rc.name});
    const YAML::Node where = rc.where;
    try {
      tracks.push_back({scene_.clipTarget(rc.target), animation::Channel(std::move(rc.spec))});
    } catch (const std::invalid_argument& e) {
      // The checks above are meant to leave nothing for the animation core to refuse; should
      // they miss a case, it is still this channel's error, not an internal one.
      yaml_.error(where, "channel of " + rc.name + ": " + animationCoreReason(e));
    }
  }
  if (yaml_.failed()) return;
  scene_.clip = animation::Clip(std::move(tracks));
}

void AnimationReader::finishChannels() {
  for (RawChannel& rc : raw_) {
    auto& keys = rc.spec.keys;
    if (keys.size() != rc.keyNodes.size()) continue;  // a key failed to parse: already reported
    for (std::size_t k = 1; k < keys.size(); ++k) {
      if (const std::string problem = keyOrderProblem(keys[k - 1].t, keys[k].t); !problem.empty()) {
        yaml_.error(rc.keyNodes[k], "key times of " + rc.name + " " + problem,
                    {"the previous key is at line " + std::to_string(yaml_.at(rc.keyNodes[k - 1]).line)});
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
            yaml_.error(rc.valueNodes[k], m.str());
          }
        }
        rc.spec.clamp = std::make_pair(limits->lower, limits->upper);
      }
    }
  }
}
}  // namespace

void readAnimation(ReaderContext& context, const YAML::Node& animation) {
  AnimationReader(context).readAnimation(animation);
}

std::string keyOrderProblem(double previous, double t) {
  std::ostringstream m;  // numbers as the other key messages print them
  if (!(t > previous))
    m << "must increase: t = " << t << (t == previous ? " repeats" : " comes after") << " t = " << previous;
  else if (t - previous < kMinKeySpacing)
    m << "are closer than " << kMinKeySpacing << " s: t = " << t << " comes " << t - previous << " s after t = " << previous;
  return m.str();
}

std::string animationCoreReason(const std::invalid_argument& e) {
  const std::string_view what = e.what();
  const std::size_t colon = what.find(": ");
  return std::string(colon == std::string_view::npos ? what : what.substr(colon + 2));
}

}  // namespace articula::scene::detail
