#pragma once
// Internal to the scene module: reading yaml-cpp nodes into values while collecting located
// diagnostics. Never throws for bad input: each accessor records an error and returns nullopt.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scene/diagnostics.hpp"

namespace articula::scene::detail {

class YamlReader {
 public:
  SourceLocation at(const YAML::Node& node) const;
  void error(const YAML::Node& node, std::string message, std::vector<std::string> notes = {});
  void error(SourceLocation where, std::string message, std::vector<std::string> notes = {});
  bool failed() const { return !diagnostics_.empty(); }
  std::vector<Diagnostic>& diagnostics() { return diagnostics_; }

  // A mapping whose keys are all among `allowed` (else "unknown key" with a suggestion) and not
  // repeated. `what` names the mapping in messages ("link 'arm'", "the joint of link 'arm'").
  bool expectMap(const YAML::Node& node, std::string_view what,
                 std::initializer_list<std::string_view> allowed);
  bool expectSequence(const YAML::Node& node, std::string_view what);

  // The child `key` of map, if present (IsDefined), else nullopt; records nothing.
  static std::optional<YAML::Node> child(const YAML::Node& map, std::string_view key);
  // The child `key`, recording "missing required key" at the map when absent.
  std::optional<YAML::Node> required(const YAML::Node& map, std::string_view key, std::string_view what);

  std::optional<double> number(const YAML::Node& node, std::string_view what);  // finite
  std::optional<std::string> string(const YAML::Node& node, std::string_view what);
  std::optional<bool> boolean(const YAML::Node& node, std::string_view what);
  std::optional<Eigen::Vector3d> vector3(const YAML::Node& node, std::string_view what);
  // A sequence of exactly n finite numbers.
  std::optional<std::vector<double>> numbers(const YAML::Node& node, std::size_t n, std::string_view what);

 private:
  std::vector<Diagnostic> diagnostics_;
};

std::string describe(const YAML::Node& node);  // "a mapping", "the string 'abc'", ...

}  // namespace articula::scene::detail
