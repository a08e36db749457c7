#include "scene/yaml_reader.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

namespace articula::scene::detail {
namespace {

// A line and column (1-based; 0 for none), before the reader gives it its file.
struct TextPosition {
  int line = 0;
  int column = 0;
};

TextPosition positionOf(const YAML::Mark& mark) {
  if (mark.is_null()) return {};
  return {mark.line + 1, mark.column + 1};
}

// Where the parse stops, for the checks yaml-cpp does not make.
struct StructureError {
  TextPosition where;
  std::string message;
  std::vector<std::string> notes;
};

// A pass over yaml-cpp's parse events (linear in the text: an alias is one event, never an
// expansion) that checks what yaml-cpp lets through or cannot survive.
class StructureCheck final : public YAML::EventHandler {
 public:
  explicit StructureCheck(std::string_view text) : text_(text) {}

  YAML::Mark documentStart;

  void OnDocumentStart(const YAML::Mark& mark) override { documentStart = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t,
                const std::string&) override {
    if (tag == "!") checkClosed(mark);  // "!" is yaml-cpp's tag for a quoted (non-plain) scalar
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    enter(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    enter(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  // The parser recurses once per level and emits this event before it goes deeper, so stopping
  // here bounds its stack; yaml-cpp 0.7's own limit is 2000 levels, reported as "bad file".
  void enter(const YAML::Mark& mark) {
    if (++depth_ > kMaxYamlDepth)
      throw StructureError{positionOf(mark),
                           "YAML nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels",
                           {"a scene needs fewer than 10 levels of lists and mappings"}};
  }

  // yaml-cpp 0.7 ends a quoted string that has no closing quote at the end of the file, without
  // an error; the rest of the file would silently become that string.
  void checkClosed(const YAML::Mark& mark) {
    if (mark.pos < 0) return;
    std::size_t i = static_cast<std::size_t>(mark.pos);
    // The mark of an anchored or tagged scalar is at its '&anchor' or '!tag'.
    while (i < text_.size() && (text_[i] == '&' || text_[i] == '!')) {
      while (i < text_.size() && text_[i] != ' ' && text_[i] != '\t' && text_[i] != '\n') ++i;
      while (i < text_.size() && (text_[i] == ' ' || text_[i] == '\t')) ++i;
    }
    if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\'')) return;
    const char quote = text_[i];
    for (std::size_t j = i + 1; j < text_.size(); ++j) {
      if (quote == '"' && text_[j] == '\\') {
        ++j;  // an escaped character, perhaps a quote
      } else if (text_[j] == quote) {
        if (quote == '\'' && j + 1 < text_.size() && text_[j + 1] == '\'') {
          ++j;  // '' is a quote inside a single-quoted string
        } else {
          return;
        }
      }
    }
    const TextPosition where = lineAndColumn(i);
    throw StructureError{
        where, std::string("YAML syntax error: this string has no closing ") + quote, {}};
  }

  TextPosition lineAndColumn(std::size_t offset) const {
    TextPosition where{1, 1};
    for (std::size_t k = 0; k < offset && k < text_.size(); ++k) {
      if (text_[k] == '\n') {
        ++where.line;
        where.column = 1;
      } else {
        ++where.column;
      }
    }
    return where;
  }

  std::string_view text_;
  int depth_ = 0;
};

// The innermost '[' or '{' that is never closed, by a scan that knows YAML's quotes and comments
// well enough for scene files; nullopt when it finds none of kind `open`.
std::optional<TextPosition> unclosedBracket(std::string_view text, char open) {
  struct Open {
    char c;
    TextPosition where;
  };
  std::vector<Open> stack;
  TextPosition at{1, 1};
  char previous = '\n';  // the last character that was not a space
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const bool valueStart = previous == '\n' || previous == ':' || previous == '-' ||
                            previous == ',' || previous == '[' || previous == '{' ||
                            previous == '?';
    if (c == '#' && (i == 0 || text[i - 1] == ' ' || text[i - 1] == '\t' || text[i - 1] == '\n')) {
      while (i < text.size() && text[i] != '\n') ++i;
      if (i < text.size()) {
        ++at.line;
        at.column = 1;
        previous = '\n';
      }
      continue;
    }
    if ((c == '"' || c == '\'') && valueStart) {
      // Skip the quoted string (across lines).
      for (++i, ++at.column; i < text.size(); ++i) {
        if (text[i] == '\n') {
          ++at.line;
          at.column = 1;
          continue;
        }
        ++at.column;
        if (c == '"' && text[i] == '\\') {
          ++i;
          ++at.column;
        } else if (text[i] == c) {
          if (c == '\'' && i + 1 < text.size() && text[i + 1] == '\'') {
            ++i;
            ++at.column;
          } else {
            break;
          }
        }
      }
      previous = c;
      continue;
    }
    if ((c == '[' || c == '{') && (valueStart || !stack.empty())) stack.push_back({c, at});
    if ((c == ']' || c == '}') && !stack.empty() && stack.back().c == (c == ']' ? '[' : '{'))
      stack.pop_back();
    if (c == '\n') {
      ++at.line;
      at.column = 1;
      previous = '\n';
      continue;
    }
    ++at.column;
    if (c != ' ' && c != '\t' && c != '\r') previous = c;
  }
  if (stack.empty() || stack.back().c != open) return std::nullopt;
  return stack.back().where;
}

}  // namespace

std::optional<YAML::Node> YamlReader::parse(std::string_view text) {
  // yaml-cpp decodes UTF-16 and UTF-32 too, but then its columns and offsets no longer match the
  // bytes every message quotes; and a NUL byte means a binary file.
  if (text.size() >= 2 &&
      ((text[0] == '\xff' && text[1] == '\xfe') || (text[0] == '\xfe' && text[1] == '\xff'))) {
    error(wholeFile(), "the file is UTF-16 or UTF-32 text: save the scene as UTF-8");
    return std::nullopt;
  }
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    const std::string_view before = text.substr(0, nul);
    const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
    const std::size_t lineStart =
        before.rfind('\n') == std::string_view::npos ? 0 : before.rfind('\n') + 1;
    error(at(line, static_cast<int>(nul - lineStart) + 1),
          "the file holds a NUL byte: a scene is UTF-8 text (is this a binary file?)");
    return std::nullopt;
  }
  try {
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    StructureCheck check(text);
    int documents = 0;
    while (parser.HandleNextDocument(check)) {
      if (++documents == 2) {
        const TextPosition start = positionOf(check.documentStart);
        error(at(start.line, start.column),
              "a second YAML document starts here: a scene file holds one document",
              {"remove the '---' line, or split the file into one scene per file"});
        return std::nullopt;
      }
    }
  } catch (const StructureError& e) {
    error(at(e.where.line, e.where.column), e.message, e.notes);
    return std::nullopt;
  } catch (const YAML::Exception& e) {
    syntaxError(text, e);
    return std::nullopt;
  }
  try {
    return YAML::Load(std::string(text));
  } catch (const YAML::Exception& e) {
    syntaxError(text, e);
    return std::nullopt;
  }
}

void YamlReader::syntaxError(std::string_view text, const YAML::Exception& e) {
  TextPosition where = positionOf(e.mark);
  std::string message = "YAML syntax error: " + e.msg;
  std::vector<std::string> notes;
  const bool sequence = e.msg == YAML::ErrorMsg::END_OF_SEQ_FLOW;
  if (sequence || e.msg == YAML::ErrorMsg::END_OF_MAP_FLOW) {
    // yaml-cpp reports where it gave up looking, usually the end of the file; the bracket that
    // opened the list or mapping is what needs the fix.
    if (const auto opened = unclosedBracket(text, sequence ? '[' : '{')) {
      where = *opened;
      message = std::string("YAML syntax error: this '") + (sequence ? '[' : '{') +
                "' is never closed by a '" + (sequence ? ']' : '}') + "'";
    }
  } else if (where.line > 0) {
    const std::string_view line = sourceLine(text, where.line);
    const std::size_t indent = line.find_first_not_of(" \t");
    if (line.substr(0, indent == std::string_view::npos ? line.size() : indent).find('\t') !=
        std::string_view::npos)
      notes.push_back("this line is indented with a tab: YAML indents with spaces only");
    else if (e.msg == YAML::ErrorMsg::END_OF_MAP || e.msg == YAML::ErrorMsg::END_OF_SEQ)
      notes.push_back(
          "this line is indented differently from the entries above it: "
          "the entries of one mapping or list start in the same column");
  }
  error(at(where.line, where.column), std::move(message), std::move(notes));
}

SourceLocation YamlReader::at(const YAML::Node& node) const {
  const TextPosition where = positionOf(node.Mark());
  return at(where.line, where.column);
}

void YamlReader::error(const YAML::Node& node, std::string message, std::vector<std::string> notes) {
  error(at(node), std::move(message), std::move(notes));
}

void YamlReader::error(SourceLocation where, std::string message, std::vector<std::string> notes) {
  diagnostics_.push_back({where, std::move(message), std::move(notes)});
  if (diagnostics_.size() == kMaxErrors) {
    diagnostics_.push_back({wholeFile(),
                            "too many errors (" + std::to_string(kMaxErrors) + "), stopping here",
                            {}});
    throw TooManyErrors{};
  }
}

void YamlReader::report(std::vector<Diagnostic> found) {
  for (Diagnostic& d : found) error(std::move(d.where), std::move(d.message), std::move(d.notes));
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
  const std::vector<std::string_view> names(allowed.begin(), allowed.end());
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
      error(key, "unknown key '" + name + "' in " + std::string(what) + didYouMean(name, names));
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
    // yaml-cpp refuses a number too large for a double (1e999) like a word; say which it is.
    const std::string& s = node.Scalar();
    char* end = nullptr;
    errno = 0;
    const double parsed = std::strtod(s.c_str(), &end);
    if (!s.empty() && end == s.c_str() + s.size() && errno == ERANGE && std::isinf(parsed)) {
      error(node,
            std::string(what) + " must be a finite number, not " + s + " (too large for a double)");
      return std::nullopt;
    }
    error(node, std::string(what) + " must be a number, not " + describe(node));
    return std::nullopt;
  }
  if (!std::isfinite(value)) {
    error(node, std::string(what) + " must be a finite number, not " + node.Scalar());
    return std::nullopt;
  }
  if (std::abs(value) > kMaxMagnitude) {
    error(node, std::string(what) + " must lie between -1e9 and 1e9, not " + node.Scalar(),
          {"larger numbers make poses and curves overflow to infinity"});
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

std::optional<std::size_t> YamlReader::oneOf(const YAML::Node& node, const Choice& choice,
                                             std::span<const std::string_view> names) {
  const std::optional<std::string> name = string(node, choice.label);
  if (!name) return std::nullopt;
  return choose(node, *name, names,
                "unknown " + std::string(choice.what) + " '" + *name + "'" + choice.context, choice.use);
}

std::optional<std::size_t> YamlReader::choose(const YAML::Node& node, std::string_view name,
                                              std::span<const std::string_view> names,
                                              std::string unknown, std::string_view use) {
  const auto found = std::find(names.begin(), names.end(), name);
  if (found != names.end()) return static_cast<std::size_t>(found - names.begin());
  std::string suggestion = didYouMean(name, names);
  if (suggestion.empty())
    suggestion = " (" + (use.empty() ? "use " + nameList(names) : std::string(use)) + ")";
  error(node, std::move(unknown) + suggestion);
  return std::nullopt;
}

}  // namespace articula::scene::detail
