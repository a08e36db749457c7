// Recorded trajectories: CSV split by hand (one header, one sample a row: nothing a library would
// add), JSON through nlohmann::json, then the same checks on both (times increasing, finite values,
// a value per joint per sample).
#include "scene/read_trajectory.hpp"

#include <nlohmann/json.hpp>

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "scene/input_text.hpp"
#include "scene/reader_context.hpp"

namespace articula::scene::detail {
namespace {

std::string numberText(double v) {
  std::ostringstream s;
  s.precision(15);
  s << v;
  return s.str();
}

class Collector {
 public:
  Collector(std::string file, std::vector<Diagnostic>& diagnostics) : file_(std::move(file)), out_(diagnostics) {}
  void error(int line, int column, std::string message, std::vector<std::string> notes = {}) {
    out_.push_back({{file_, line, column}, std::move(message), std::move(notes)});
    failed_ = true;
  }
  void error(const SourceLocation& where, std::string message) {
    out_.push_back({where, std::move(message), {}});
    failed_ = true;
  }
  bool failed() const { return failed_; }
  // Errors of one file beyond this many say nothing new: a broken recording fails on every row.
  bool full() const { return out_.size() >= kMaxErrors - 1; }

 private:
  std::string file_;
  std::vector<Diagnostic>& out_;
  bool failed_ = false;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The cells of one CSV line with their 1-based columns.
std::vector<std::pair<std::string_view, int>> cells(std::string_view line) {
  std::vector<std::pair<std::string_view, int>> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    out.emplace_back(trim(raw), static_cast<int>(start + lead + 1));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

void readCsv(std::string_view text, Trajectory& t, Collector& errors) {
  std::vector<std::string_view> lines;
  for (std::size_t start = 0; start < text.size();) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  const auto header = cells(lines[0]);
  if (header[0].first != "time") {
    errors.error(1, header[0].second, "the first column of a trajectory must be 'time', not '" + std::string(header[0].first) + "'",
                 {"a CSV trajectory starts with a header: time,<joint names...>"});
    return;
  }
  if (header.size() < 2) {
    errors.error(1, 1, "the trajectory's header names no joint: give time,<joint names...>");
    return;
  }
  std::set<std::string_view> seen;
  for (std::size_t c = 1; c < header.size(); ++c) {
    const auto& [name, column] = header[c];
    if (name.empty()) errors.error(1, column, "column " + std::to_string(c + 1) + " of the header has no joint name");
    else if (!seen.insert(name).second) errors.error(1, column, "joint '" + std::string(name) + "' has two columns");
    t.joints.emplace_back(name);
    t.jointWhere.push_back({t.file, 1, column});
  }
  if (errors.failed()) return;
  t.values.assign(t.joints.size(), {});
  for (std::size_t l = 1; l < lines.size() && !errors.full(); ++l) {
    const int lineNumber = static_cast<int>(l + 1);
    if (trim(lines[l]).empty()) continue;
    const auto row = cells(lines[l]);
    if (row.size() != header.size()) {
      errors.error(lineNumber, 1, "this row has " + std::to_string(row.size()) + " values, the header " +
                                      std::to_string(header.size()) + " columns (time and " +
                                      std::to_string(header.size() - 1) + " joints)");
      continue;
    }
    std::vector<double> numbers;
    bool ok = true;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const auto& [cell, column] = row[c];
      double v = 0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      const std::string name = c == 0 ? "time" : t.joints[c - 1];
      if (cell.empty() || ec != std::errc() || end != cell.data() + cell.size()) {
        std::string message(1, '\'');
        message.append(cell).append("' in column '").append(name).append("' is not a number");
        errors.error(lineNumber, column, std::move(message));
        ok = false;
      } else if (!std::isfinite(v)) {
        std::string message = "the value of '" + name + "' is ";
        message.append(cell).append(": a trajectory holds finite numbers");
        errors.error(lineNumber, column, std::move(message));
        ok = false;
      }
      numbers.push_back(v);
    }
    if (!ok) continue;
    t.times.push_back(numbers[0]);
    t.sampleLine.push_back(lineNumber);
    std::vector<int> columns;
    for (std::size_t c = 1; c < row.size(); ++c) {
      t.values[c - 1].push_back(numbers[c]);
      columns.push_back(row[c].second);
    }
    t.cellColumn.push_back(std::move(columns));
  }
}

// nlohmann's "[json.exception.parse_error.101] parse error at line 3, column 1: syntax error ..."
// as our message: what comes after the location.
std::string jsonReason(const std::string& what) {
  const std::size_t column = what.find("column ");
  const std::size_t colon = what.find(": ", column == std::string::npos ? 0 : column);
  return colon == std::string::npos ? what : what.substr(colon + 2);
}

std::optional<double> jsonSeconds(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  if (!v.is_object()) return std::nullopt;
  // ROS 2 writes {sec, nanosec}, ROS 1 {secs, nsecs}.
  for (const auto& [sec, nsec] : {std::pair{"sec", "nanosec"}, std::pair{"secs", "nsecs"}}) {
    if (v.contains(sec) && v[sec].is_number_integer()) {
      const double nanos = v.contains(nsec) && v[nsec].is_number() ? v[nsec].get<double>() : 0.0;
      return static_cast<double>(v[sec].get<long long>()) + nanos * 1e-9;
    }
  }
  return std::nullopt;
}

void readJson(std::string_view text, Trajectory& t, Collector& errors) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    int line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < e.byte && i < text.size(); ++i) {
      if (text[i] == '\n') {
        ++line;
        column = 1;
      } else {
        ++column;
      }
    }
    errors.error(line, column, "malformed JSON: " + jsonReason(e.what()));
    return;
  }
  const SourceLocation file{t.file, 0, 0};
  if (!doc.is_object() || !doc.contains("joint_names") || !doc.contains("points")) {
    errors.error(file, "a JSON trajectory is an object with 'joint_names' and 'points' (ROS trajectory_msgs/JointTrajectory)");
    return;
  }
  const nlohmann::json& names = doc["joint_names"];
  if (!names.is_array() || names.empty()) {
    errors.error(file, "'joint_names' must be a non-empty list of joint names");
    return;
  }
  std::set<std::string> seen;
  for (std::size_t j = 0; j < names.size(); ++j) {
    if (!names[j].is_string()) {
      errors.error(file, "joint_names[" + std::to_string(j) + "] is not a string");
      continue;
    }
    const std::string name = names[j].get<std::string>();
    if (!seen.insert(name).second) errors.error(file, "joint '" + name + "' is named twice in 'joint_names'");
    t.joints.push_back(name);
    t.jointWhere.push_back(file);
  }
  const nlohmann::json& points = doc["points"];
  if (!points.is_array()) {
    errors.error(file, "'points' must be a list");
    return;
  }
  if (errors.failed()) return;
  t.values.assign(t.joints.size(), {});
  for (std::size_t p = 0; p < points.size() && !errors.full(); ++p) {
    const nlohmann::json& point = points[p];
    const std::string what = "points[" + std::to_string(p) + "]";
    if (!point.is_object() || !point.contains("positions") || !point.contains("time_from_start")) {
      errors.error(file, what + " needs 'positions' and 'time_from_start'");
      continue;
    }
    const auto time = jsonSeconds(point["time_from_start"]);
    if (!time) {
      errors.error(file, what + ".time_from_start must be seconds, {sec, nanosec} or {secs, nsecs}");
      continue;
    }
    const nlohmann::json& positions = point["positions"];
    if (!positions.is_array() || positions.size() != t.joints.size()) {
      errors.error(file, what + ".positions has " +
                             (positions.is_array() ? std::to_string(positions.size()) + " values" : std::string("no list")) +
                             ", 'joint_names' " + std::to_string(t.joints.size()) + " joints");
      continue;
    }
    bool ok = true;
    for (std::size_t j = 0; j < positions.size(); ++j) {
      if (!positions[j].is_number() || !std::isfinite(positions[j].get<double>())) {
        errors.error(file, what + ".positions[" + std::to_string(j) + "] (" + t.joints[j] + ") is not a finite number");
        ok = false;
      }
    }
    if (!ok) continue;
    t.times.push_back(*time);
    t.sampleLine.push_back(0);
    for (std::size_t j = 0; j < positions.size(); ++j) t.values[j].push_back(positions[j].get<double>());
  }
}

}  // namespace

SourceLocation Trajectory::where(std::size_t sample, std::size_t joint) const {
  if (!csv) return {file, 0, 0};
  return {file, sampleLine[sample], cellColumn[sample][joint]};
}

std::string Trajectory::label(std::size_t sample, std::size_t joint) const {
  if (csv) return "the value of '" + joints[joint] + "'";
  return "points[" + std::to_string(sample) + "].positions[" + std::to_string(joint) + "] (" + joints[joint] + ")";
}

std::optional<Trajectory> readTrajectoryFile(const std::filesystem::path& path, const std::string& shownName,
                                             std::vector<Diagnostic>& diagnostics) {
  Trajectory t;
  t.file = shownName;
  Collector errors(shownName, diagnostics);
  const std::string extension = path.extension().string();
  if (extension != ".csv" && extension != ".json") {
    errors.error(0, 0, "a trajectory is a .csv or a .json file, not '" + extension + "'");
    return std::nullopt;
  }
  t.csv = extension == ".csv";
  std::string reason;
  const std::optional<std::string> read = detail::readInputText(path, "the trajectory file", reason);
  if (!read) {
    errors.error(0, 0, reason);
    return std::nullopt;
  }
  const std::string& content = *read;
  if (trim(content).find_first_not_of("\n\r \t") == std::string_view::npos) {
    errors.error(0, 0, "the trajectory file is empty",
                 {t.csv ? "a CSV trajectory has a header time,<joint names...> and one row per sample"
                        : "a JSON trajectory has 'joint_names' and 'points'"});
    return std::nullopt;
  }
  if (t.csv) readCsv(content, t, errors);
  else readJson(content, t, errors);
  if (errors.failed()) return std::nullopt;
  if (t.times.empty()) {
    errors.error(0, 0, "the trajectory has no samples");
    return std::nullopt;
  }
  for (std::size_t k = 1; k < t.times.size(); ++k) {
    const double previous = t.times[k - 1], now = t.times[k];
    std::string why;
    if (!(now > previous))
      why = numberText(now) + (now == previous ? " repeats" : " comes after") + " time " + numberText(previous) +
            ": a trajectory's times must increase";
    else if (now - previous < kMinKeySpacing)
      why = numberText(now) + " comes " + numberText(now - previous) + " s after time " + numberText(previous) +
            ": a trajectory's times must be at least 1e-09 s apart";
    if (!why.empty()) {
      const std::string at = t.csv ? "" : "points[" + std::to_string(k) + "]: ";
      errors.error(SourceLocation{t.file, t.csv ? t.sampleLine[k] : 0, t.csv ? 1 : 0}, at + "time " + why);
      return std::nullopt;
    }
  }
  return t;
}

}  // namespace articula::scene::detail
