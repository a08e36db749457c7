#pragma once
// Internal to the scene module: reading yaml-cpp nodes into values while collecting located
// diagnostics. Never throws for bad input: each accessor records an error and returns nullopt.
#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/diagnostics.hpp"

namespace articula::scene::detail {

// A load records at most this many errors, then stops: a broken or hostile file cannot make the
// loader collect (and print) without end.
inline constexpr std::size_t kMaxErrors = 20;
// Deeper YAML nesting is refused before yaml-cpp's recursive parser sees it; a scene needs 8.
inline constexpr int kMaxYamlDepth = 64;
// Every number in a scene lies within +-kMaxMagnitude (1000 km in millimetres, 31 years in
// seconds): chained placements, interpolated curves and their extrapolation then stay finite.
inline constexpr double kMaxMagnitude = 1e9;

// How a closed set of names is spoken of in oneOf()'s messages.
struct Choice {
  std::string_view what{};   // the kind of name: "unknown WHAT 'x'"
  std::string label{};       // the value in messages about its type: "'units.length'"
  std::string context{};     // after the name: " in the joint of link 'arm'"
  std::string_view use{};    // the advice in parentheses when no name is close: "use a, b or c"
};

class YamlReader {
 public:
  // Thrown by error() when it records the kMaxErrors-th error (with a last "too many errors").
  struct TooManyErrors {};

  // file: the name every location carries, as the user gave it.
  explicit YamlReader(std::string file) : file_(std::move(file)) {}

  // Parses text as one YAML document (a null node when the text holds none). Records an error
  // and returns nullopt for a YAML syntax error (located; an unclosed bracket is reported where
  // it opens), a quoted string that is never closed (which yaml-cpp 0.7 silently accepts),
  // more than one document, nesting deeper than kMaxYamlDepth, and text that is not UTF-8.
  std::optional<YAML::Node> parse(std::string_view text);

  SourceLocation at(const YAML::Node& node) const;
  SourceLocation at(int line, int column) const { return {file_, line, column}; }
  SourceLocation wholeFile() const { return {file_, 0, 0}; }
  void error(const YAML::Node& node, std::string message, std::vector<std::string> notes = {});
  void error(SourceLocation where, std::string message, std::vector<std::string> notes = {});
  // Records diagnostics found by code that knows no YAML (the link tree), in their order.
  void report(std::vector<Diagnostic> found);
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

  std::optional<double> number(const YAML::Node& node,
                               std::string_view what);  // finite, |x| <= kMaxMagnitude
  std::optional<std::string> string(const YAML::Node& node, std::string_view what);
  std::optional<bool> boolean(const YAML::Node& node, std::string_view what);
  std::optional<Eigen::Vector3d> vector3(const YAML::Node& node, std::string_view what);
  // A sequence of exactly n finite numbers.
  std::optional<std::vector<double>> numbers(const YAML::Node& node, std::size_t n, std::string_view what);

  // The index in `names` of the string node holds. Records "LABEL must be a string" for any
  // other node, and "unknown WHAT 'x'CONTEXT" for a string not in `names`, followed by the likely
  // typo's correction, " (did you mean 'y'?)", or else " (use a, b or c)" (or choice.use).
  std::optional<std::size_t> oneOf(const YAML::Node& node, const Choice& choice,
                                   std::span<const std::string_view> names);
  // The same for a name already read (perhaps a part of node's string): records `unknown` and the
  // same suggestion at node when name is not in `names`.
  std::optional<std::size_t> choose(const YAML::Node& node, std::string_view name,
                                    std::span<const std::string_view> names, std::string unknown,
                                    std::string_view use = {});

 private:
  void syntaxError(std::string_view text, const YAML::Exception& e);

  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

std::string describe(const YAML::Node& node);  // "a mapping", "the string 'abc'", ...

}  // namespace articula::scene::detail
