// The camera section: a scene's one 'camera' or its named 'cameras', each automatic, fixed,
// orbiting or riding on a link, with keyed values (camera keyframes) and orbit ranges.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <set>
#include <sstream>

#include "kinematics/state_vector.hpp"
#include "scene/names.hpp"
#include "scene/reader_context.hpp"

namespace articula::scene::detail {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
const auto kInterpolationNames = interpolationNames();
const auto kExtrapolationNames = extrapolationNames();

// What a key of each kind of camera may hold, besides t and interpolation.
std::vector<std::string_view> keyableNames(CameraSpec::Kind kind) {
  switch (kind) {
    case CameraSpec::Kind::Fixed: return {"position", "target", "fov", "roll"};
    case CameraSpec::Kind::Orbit: return {"azimuth", "elevation", "distance", "target", "fov", "roll"};
    case CameraSpec::Kind::Link: return {"fov", "roll"};
    case CameraSpec::Kind::Automatic: break;
  }
  return {};
}

class CameraReader : SectionReader {
 public:
  explicit CameraReader(ReaderContext& context) : SectionReader(context) {}

  void readSection(const std::optional<YAML::Node>& camera, const std::optional<YAML::Node>& cameras);

 private:
  // One camera: `label` is its key path without the closing quote ("'camera", "'cameras.wrist").
  std::optional<CameraSpec> readCamera(const YAML::Node& node, const std::string& label, std::string name);
  void readOrbit(const YAML::Node& node, const std::string& label, CameraSpec& camera,
                 std::array<animation::ChannelSpec, kCameraValueCount>& channels);
  void readLink(const YAML::Node& node, const std::string& label, CameraSpec& camera);
  void readKeys(const YAML::Node& node, const std::string& label, CameraSpec& camera,
                std::array<animation::ChannelSpec, kCameraValueCount>& channels);
  // An angle in the file's unit as radians; nullopt after recording its error.
  std::optional<double> angle(const YAML::Node& node, const std::string& what);
  // A field of view within (1, 170) degrees, as degrees.
  std::optional<double> fov(const YAML::Node& node, const std::string& what);
  // An elevation strictly between -90 and 90 degrees (the orbit's up is the world's z).
  std::optional<double> elevation(const YAML::Node& node, const std::string& what);
  std::optional<double> distance(const YAML::Node& node, const std::string& what);
};

std::optional<double> CameraReader::angle(const YAML::Node& node, const std::string& what) {
  const auto v = yaml_.number(node, what);
  if (!v || !angleHasUnit(node, what)) return std::nullopt;
  return *v * units_.angle;
}

std::optional<double> CameraReader::fov(const YAML::Node& node, const std::string& what) {
  const auto v = angle(node, what);
  if (!v) return std::nullopt;
  const double degrees = *v / kDegree;
  if (degrees <= 1 || degrees >= 170) {
    yaml_.error(node, what + " must lie between 1 and 170 degrees");
    return std::nullopt;
  }
  return degrees;
}

std::optional<double> CameraReader::elevation(const YAML::Node& node, const std::string& what) {
  const auto v = angle(node, what);
  if (!v) return std::nullopt;
  if (std::abs(*v) >= 89.9 * kDegree) {
    yaml_.error(node, what + " must lie strictly between -90 and 90 degrees",
                {"an orbit's up is the world's z, which the camera cannot look along"});
    return std::nullopt;
  }
  return v;
}

std::optional<double> CameraReader::distance(const YAML::Node& node, const std::string& what) {
  const auto v = yaml_.number(node, what);
  if (!v) return std::nullopt;
  if (*v <= 0) {
    yaml_.error(node, what + " must be positive");
    return std::nullopt;
  }
  return *v * units_.length;
}

void CameraReader::readSection(const std::optional<YAML::Node>& camera, const std::optional<YAML::Node>& cameras) {
  if (camera && cameras) {
    yaml_.error(*cameras, "the scene gives both 'camera' and 'cameras': give one camera, or name them all in 'cameras'");
    return;
  }
  if (camera) {
    if (camera->IsScalar() && camera->Scalar() == "auto") return;
    if (auto spec = readCamera(*camera, "'camera", "default")) scene_.cameras = {std::move(*spec)};
    return;
  }
  if (!cameras) return;
  if (!cameras->IsMap() || cameras->size() == 0) {
    yaml_.error(*cameras, "'cameras' must be a mapping of camera names to cameras, e.g. {front: {position: [3, -3, 2]}}");
    return;
  }
  std::vector<CameraSpec> read;
  std::set<std::string> names;
  for (const auto& entry : *cameras) {
    const auto name = yaml_.string(entry.first, "a camera's name");
    if (!name) continue;
    if (name->empty() || *name == "all" || name->find_first_of("/\\{}") != std::string::npos) {
      yaml_.error(entry.first, "camera name " + quote(*name) +
                                   (*name == "all" ? " is what --camera all means" : " cannot name a folder") +
                                   ": choose another");
      continue;
    }
    if (!names.insert(*name).second) {
      yaml_.error(entry.first, "camera " + quote(*name) + " is named twice");
      continue;
    }
    if (auto spec = readCamera(entry.second, "'cameras." + *name, *name)) read.push_back(std::move(*spec));
  }
  if (!yaml_.failed()) scene_.cameras = std::move(read);
}

std::optional<CameraSpec> CameraReader::readCamera(const YAML::Node& node, const std::string& label, std::string name) {
  const std::string whole = label + "'";
  if (node.IsScalar() && node.Scalar() == "auto") {
    CameraSpec spec;
    spec.name = std::move(name);
    return spec;
  }
  if (!yaml_.expectMap(node, whole,
                       {"position", "target", "up", "roll", "fov", "projection", "height", "follow", "orbit", "link",
                        "origin", "rpy", "keys", "interpolation", "extrapolation"}))
    return std::nullopt;
  const std::size_t errors = yaml_.diagnostics().size();
  auto key = [&](std::string_view k) { return label + "." + std::string(k) + "'"; };
  CameraSpec spec;
  spec.name = std::move(name);
  geometry::Camera& c = spec.view;

  const auto position = YamlReader::child(node, "position");
  const auto target = YamlReader::child(node, "target");
  const auto orbit = YamlReader::child(node, "orbit");
  const auto link = YamlReader::child(node, "link");
  const auto keys = YamlReader::child(node, "keys");
  bool keyedPosition = false;
  if (keys && keys->IsSequence())
    for (const auto& k : *keys) keyedPosition = keyedPosition || (k.IsMap() && k["position"].IsDefined());

  // The kind, from the keys that only one kind has.
  if (orbit && link) {
    yaml_.error(*link, whole + " gives both 'orbit' and 'link': a camera circles a target or rides on a link");
    return std::nullopt;
  }
  if (orbit) spec.kind = CameraSpec::Kind::Orbit;
  else if (link) spec.kind = CameraSpec::Kind::Link;
  else if (position || keyedPosition) spec.kind = CameraSpec::Kind::Fixed;
  for (const char* k : {"position", "up"})
    if (const auto n = YamlReader::child(node, k); n && (orbit || link))
      yaml_.error(*n, key(k) + " is for a camera placed by hand; " +
                          (orbit ? "an orbit's place is its azimuth, elevation and distance"
                                 : "a link camera's place is its 'origin' and 'rpy' on the link"));
  if (target && link) yaml_.error(*target, key("target") + ": a link camera looks along its frame's z axis");
  if (target && orbit) yaml_.error(*target, key("target") + ": an orbit's centre is 'orbit.target'");
  for (const char* k : {"origin", "rpy"})
    if (const auto n = YamlReader::child(node, k); n && !link)
      yaml_.error(*n, key(k) + " places a camera on a link: give 'link' too");
  if (const auto f = YamlReader::child(node, "follow")) {
    if (const auto v = yaml_.boolean(*f, key("follow"))) spec.follow = *v;
    if (spec.follow && spec.kind != CameraSpec::Kind::Automatic)
      yaml_.error(*f, key("follow") + " is for the automatic camera, which frames the figure itself");
  }
  if (target && !position && !keyedPosition && !orbit && !link)
    yaml_.error(*target, key("target") + " needs a " + key("position") + " too (or leave both out for the automatic camera)");

  if (const auto p = YamlReader::child(node, "projection")) {
    constexpr auto kNames = namesOf(kProjections);
    if (const auto index = yaml_.oneOf(*p, {.what = "projection", .label = key("projection")}, kNames))
      c.projection = kProjections[*index].projection;
  }
  if (position)
    if (const auto v = yaml_.vector3(*position, key("position"))) c.position = *v * units_.length;
  if (target && !orbit)
    if (const auto v = yaml_.vector3(*target, key("target"))) c.target = *v * units_.length;
  if (const auto u = YamlReader::child(node, "up")) {
    if (const auto v = yaml_.vector3(*u, key("up"))) {
      if (v->norm() == 0) yaml_.error(*u, key("up") + " must not be zero");
      else c.up = v->normalized();
    }
  }
  if (const auto r = YamlReader::child(node, "roll"))
    if (const auto v = angle(*r, key("roll"))) spec.roll = *v;
  if (const auto f = YamlReader::child(node, "fov"))
    if (const auto v = fov(*f, key("fov"))) c.fovYDegrees = *v;
  if (const auto h = YamlReader::child(node, "height")) {
    const auto v = yaml_.number(*h, key("height"));
    if (v && *v <= 0) yaml_.error(*h, key("height") + " must be positive");
    if (v) c.orthoHeight = *v * units_.length;
  }

  std::array<animation::ChannelSpec, kCameraValueCount> channels{};
  for (animation::ChannelSpec& channel : channels) {
    channel.interpolation = animation::Interpolation::CatmullRom;
    channel.extrapolation = animation::Extrapolation::Hold;
  }
  if (const auto i = YamlReader::child(node, "interpolation")) {
    if (const auto index = yaml_.oneOf(*i, {.what = "interpolation", .label = key("interpolation")}, kInterpolationNames))
      for (animation::ChannelSpec& channel : channels) channel.interpolation = animation::allInterpolations[*index];
  }
  if (const auto e = YamlReader::child(node, "extrapolation")) {
    if (const auto index = yaml_.oneOf(*e, {.what = "extrapolation", .label = key("extrapolation")}, kExtrapolationNames))
      for (animation::ChannelSpec& channel : channels) channel.extrapolation = animation::allExtrapolations[*index];
  }
  if (orbit) readOrbit(*orbit, label + ".orbit", spec, channels);
  if (link) readLink(node, label, spec);
  if (keys) readKeys(*keys, label + ".keys", spec, channels);
  if (yaml_.diagnostics().size() != errors) return std::nullopt;
  std::vector<animation::Clip::Track> tracks;
  try {
    for (std::size_t v = 0; v < channels.size(); ++v)
      if (!channels[v].keys.empty()) tracks.push_back({static_cast<int>(v), animation::Channel(std::move(channels[v]))});
  } catch (const std::invalid_argument& e) {  // after the checks above, not expected: still located
    yaml_.error(keys ? *keys : node, label + "': " + animationCoreReason(e));
    return std::nullopt;
  }
  spec.keys = animation::Clip(std::move(tracks));

  if (spec.kind == CameraSpec::Kind::Fixed && !spec.keyed(CameraValue::PositionX) && !spec.keyed(CameraValue::TargetX)) {
    if ((c.position - c.target).norm() < 1e-9) {
      yaml_.error(*position, key("position") + " and " + key("target") + " coincide: the camera has no direction");
      return std::nullopt;
    }
    if ((c.position - c.target).normalized().cross(c.up).norm() < 1e-6) {
      yaml_.error(*position, "the camera looks along its 'up' vector: choose another up");
      return std::nullopt;
    }
  }
  return spec;
}

void CameraReader::readOrbit(const YAML::Node& node, const std::string& label, CameraSpec& camera,
                             std::array<animation::ChannelSpec, kCameraValueCount>& channels) {
  if (!yaml_.expectMap(node, label + "'", {"target", "distance", "azimuth", "elevation"})) return;
  auto key = [&](std::string_view k) { return label + "." + std::string(k) + "'"; };
  if (const auto t = YamlReader::child(node, "target"))
    if (const auto v = yaml_.vector3(*t, key("target"))) camera.orbitTarget = *v * units_.length;
  if (const auto d = YamlReader::child(node, "distance")) camera.orbitDistance = distance(*d, key("distance"));
  // An angle, or [from, to]: a range over the clip (linear from its first to its last time).
  auto angleOrRange = [&](const char* name, CameraValue value, double& out, bool isElevation) {
    const auto n = YamlReader::child(node, name);
    if (!n) return;
    auto read = [&](const YAML::Node& v) { return isElevation ? elevation(v, key(name)) : angle(v, key(name)); };
    if (!n->IsSequence()) {
      if (const auto v = read(*n)) out = *v;
      return;
    }
    if (n->size() != 2) {
      yaml_.error(*n, key(name) + " is an angle or a range [from, to] over the clip, not " + describe(*n));
      return;
    }
    const auto from = read((*n)[0]);
    const auto to = read((*n)[1]);
    if (!from || !to) return;
    out = *from;
    animation::ChannelSpec& channel = channels[static_cast<std::size_t>(value)];
    channel.interpolation = animation::Interpolation::Linear;
    channel.extrapolation = animation::Extrapolation::Hold;
    channel.keys = {{.t = 0.0, .v = *from}};
    if (scene_.timing.duration > 0) channel.keys.push_back({.t = scene_.timing.duration, .v = *to});
  };
  angleOrRange("azimuth", CameraValue::Azimuth, camera.azimuth, false);
  angleOrRange("elevation", CameraValue::Elevation, camera.elevation, true);
}

void CameraReader::readLink(const YAML::Node& node, const std::string& label, CameraSpec& camera) {
  auto key = [&](std::string_view k) { return label + "." + std::string(k) + "'"; };
  const YAML::Node linkNode = node["link"];
  const auto name = yaml_.string(linkNode, key("link"));
  if (!name) return;
  const kinematics::Figure& figure = scene_.figure;
  camera.link = figure.findLink(*name);
  if (camera.link < 0) {
    std::vector<std::string> names;
    for (int l = 0; l < figure.linkCount(); ++l) names.push_back(figure.name(l));
    yaml_.error(linkNode, key("link") + " names an unknown link " + quote(*name) + didYouMean(*name, names));
    return;
  }
  if (const auto o = YamlReader::child(node, "origin"))
    if (const auto v = yaml_.vector3(*o, key("origin"))) camera.X_LC.translation() = *v * units_.length;
  if (const auto r = YamlReader::child(node, "rpy")) {
    const auto v = yaml_.vector3(*r, key("rpy"));
    if (v && angleHasUnit(*r, key("rpy")))
      camera.X_LC.linear() = kinematics::rpyRotation(v->x() * units_.angle, v->y() * units_.angle, v->z() * units_.angle);
  }
}

void CameraReader::readKeys(const YAML::Node& node, const std::string& label, CameraSpec& camera,
                            std::array<animation::ChannelSpec, kCameraValueCount>& channels) {
  const std::string whole = label + "'";
  if (!yaml_.expectSequence(node, whole)) return;
  const std::vector<std::string_view> allowed = keyableNames(camera.kind);
  if (allowed.empty()) {
    yaml_.error(node, whole + ": the automatic camera has no keys; give a 'position', an 'orbit' or a 'link'");
    return;
  }
  // Values given by a range or statically and keyed as well would be two answers for one value.
  std::array<bool, kCameraValueCount> ranged{};
  for (std::size_t v = 0; v < channels.size(); ++v) ranged[v] = !channels[v].keys.empty();
  std::array<std::vector<YAML::Node>, kCameraValueCount> keyNodes;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const YAML::Node entry = node[k];
    const std::string what = "key " + std::to_string(k + 1) + " of " + whole;
    std::vector<std::string_view> names{"t", "interpolation"};
    names.insert(names.end(), allowed.begin(), allowed.end());
    if (!entry.IsMap()) {
      yaml_.error(entry, what + " must be a mapping such as {t: 0, " + std::string(allowed.front()) + ": ...}");
      continue;
    }
    // expectMap takes an initializer list; check the keys here with the kind's own names.
    bool known = true;
    for (const auto& item : entry) {
      const std::string name = item.first.Scalar();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        std::ostringstream use;
        for (std::size_t i = 0; i < names.size(); ++i) use << (i == 0 ? "" : ", ") << names[i];
        yaml_.error(item.first, what + ": unknown key " + quote(name) + didYouMean(name, std::span(names)),
                    {"a key of this camera may hold " + use.str()});
        known = false;
      }
    }
    if (!known) continue;
    const auto tNode = yaml_.required(entry, "t", what);
    if (!tNode) continue;
    const auto t = yaml_.number(*tNode, what + " time t");
    if (!t) continue;
    std::optional<animation::Interpolation> interpolation;
    if (const auto i = YamlReader::child(entry, "interpolation")) {
      const auto index = yaml_.oneOf(*i, {.what = "interpolation", .label = what + " interpolation"}, kInterpolationNames);
      if (!index) continue;
      interpolation = animation::allInterpolations[*index];
    }
    auto add = [&](CameraValue value, double v, const YAML::Node& at) {
      const auto index = static_cast<std::size_t>(value);
      if (ranged[index]) {
        yaml_.error(at, what + " keys a value that the orbit gives as a range [from, to]: give it one way");
        return;
      }
      channels[index].keys.push_back({.t = *t, .v = v, .interpolation = interpolation});
      keyNodes[index].push_back(at);
    };
    auto vector = [&](const char* name, CameraValue first) {
      if (const auto n = YamlReader::child(entry, name))
        if (const auto v = yaml_.vector3(*n, what + " " + name))
          for (int i = 0; i < 3; ++i) add(static_cast<CameraValue>(static_cast<int>(first) + i), (*v)[i] * units_.length, *n);
    };
    vector("position", CameraValue::PositionX);
    vector("target", CameraValue::TargetX);
    if (const auto n = YamlReader::child(entry, "fov"))
      if (const auto v = fov(*n, what + " fov")) add(CameraValue::Fov, *v * kDegree, *n);
    if (const auto n = YamlReader::child(entry, "roll"))
      if (const auto v = angle(*n, what + " roll")) add(CameraValue::Roll, *v, *n);
    if (const auto n = YamlReader::child(entry, "azimuth"))
      if (const auto v = angle(*n, what + " azimuth")) add(CameraValue::Azimuth, *v, *n);
    if (const auto n = YamlReader::child(entry, "elevation"))
      if (const auto v = elevation(*n, what + " elevation")) add(CameraValue::Elevation, *v, *n);
    if (const auto n = YamlReader::child(entry, "distance"))
      if (const auto v = distance(*n, what + " distance")) add(CameraValue::Distance, *v, *n);
  }
  for (std::size_t v = 0; v < channels.size(); ++v) {
    const auto& keys = channels[v].keys;
    for (std::size_t k = 1; k < keys.size() && !ranged[v]; ++k) {
      if (const std::string problem = keyOrderProblem(keys[k - 1].t, keys[k].t); !problem.empty()) {
        yaml_.error(keyNodes[v][k], "key times of " + whole + " " + problem);
        return;
      }
    }
  }
}

}  // namespace

void readCameras(ReaderContext& context, const YAML::Node& root) {
  CameraReader(context).readSection(YamlReader::child(root, "camera"), YamlReader::child(root, "cameras"));
}

}  // namespace articula::scene::detail
