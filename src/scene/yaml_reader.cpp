#include "scene/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace articula::scene::detail {

SourceLocation YamlReader::at(const YAML::Node& node) const {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {};
  return {mark.line + 1, mark.column + 1};
}

void YamlReader::error(const YAML::Node& node, std::string message, std::vector<std::string> notes) {
  error(at(node), std::move(message), std::move(notes));
}

void YamlReader::error(SourceLocation where, std::string message, std::vector<std::string> notes) {
  diagnostics_.push_back({where, std::move(message), std::move(notes)});
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing (null)";
    case YAML::NodeType::Scalar: return "'" + node.Scalar() + "'";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    case YAML::NodeType::Undefined: break;
  }
  return "nothing";
}

bool YamlReader::expectMap(const YAML::Node& node, std::string_view what,
                           std::initializer_list<std::string_view> allowed) {
  if (!node.IsMap()) {
    error(node, std::string(what) + " must be a mapping, not " + describe(node));
    return false;
  }
  std::vector<std::string> names(allowed.begin(), allowed.end());
  std::set<std::string> seen;
  bool ok = true;
  for (const auto& entry : node) {
    const YAML::Node& key = entry.first;
    if (!key.IsScalar()) {
      error(key, "a key in " + std::string(what) + " must be a name, not " + describe(key));
      ok = false;
      continue;
    }
    const std::string& name = key.Scalar();
    if (!seen.insert(name).second) {
      error(key, "duplicate key '" + name + "' in " + std::string(what));
      ok = false;
      continue;
    }
    if (std::find(names.begin(), names.end(), name) == names.end()) {
      std::string message = "unknown key '" + name + "' in " + std::string(what);
      const std::string suggestion = closestMatch(name, names);
      if (!suggestion.empty()) message += " (did you mean '" + suggestion + "'?)";
      error(key, std::move(message));
      ok = false;
    }
  }
  return ok;
}

bool YamlReader::expectSequence(const YAML::Node& node, std::string_view what) {
  if (node.IsSequence()) return true;
  error(node, std::string(what) + " must be a list, not " + describe(node));
  return false;
}

std::optional<YAML::Node> YamlReader::child(const YAML::Node& map, std::string_view key) {
  if (!map.IsMap()) return std::nullopt;
  const YAML::Node value = map[std::string(key)];
  if (!value.IsDefined()) return std::nullopt;
  return value;
}

std::optional<YAML::Node> YamlReader::required(const YAML::Node& map, std::string_view key,
                                               std::string_view what) {
  std::optional<YAML::Node> value = child(map, key);
  if (!value) error(map, std::string(what) + " is missing the required key '" + std::string(key) + "'");
  return value;
}

std::optional<double> YamlReader::number(const YAML::Node& node, std::string_view what) {
  if (!node.IsScalar()) {
    error(node, std::string(what) + " must be a number, not " + describe(node));
    return std::nullopt;
  }
  double value = 0;
  if (!YAML::convert<double>::decode(node, value)) {
    error(node, std::string(what) + " must be a number, not " + describe(node));
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    error(node, std::string(what) + " must be a finite number, not " + node.Scalar());
    return std::nullopt;
  }
  return value;
}

std::optional<std::string> YamlReader::string(const YAML::Node& node, std::string_view what) {
  if (!node.IsScalar()) {
    error(node, std::string(what) + " must be a string, not " + describe(node));
    return std::nullopt;
  }
  return node.Scalar();
}

std::optional<bool> YamlReader::boolean(const YAML::Node& node, std::string_view what) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    error(node, std::string(what) + " must be true or false, not " + describe(node));
    return std::nullopt;
  }
  return value;
}

std::optional<std::vector<double>> YamlReader::numbers(const YAML::Node& node, std::size_t n,
                                                       std::string_view what) {
  if (!node.IsSequence() || node.size() != n) {
    error(node, std::string(what) + " must be a list of " + std::to_string(n) + " numbers, not " +
                    (node.IsSequence() ? "a list of " + std::to_string(node.size()) : describe(node)));
    return std::nullopt;
  }
  std::vector<double> values;
  bool ok = true;
  for (std::size_t i = 0; i < n; ++i) {
    const std::optional<double> v = number(node[i], what);
    ok = ok && v.has_value();
    values.push_back(v.value_or(0.0));
  }
  if (!ok) return std::nullopt;
  return values;
}

std::optional<Eigen::Vector3d> YamlReader::vector3(const YAML::Node& node, std::string_view what) {
  const std::optional<std::vector<double>> v = numbers(node, 3, what);
  if (!v) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

}  // namespace articula::scene::detail
