#include "pipeline/reference.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <iomanip>
#include <map>
#include <span>
#include <sstream>
#include <stdexcept>

#include "common/error.hpp"
#include "image/compare.hpp"
#include "image/ssim.hpp"
#include "io/json.hpp"
#include "io/output_file.hpp"

namespace articula::pipeline {
namespace {

namespace fs = std::filesystem;

// N of a ".altN" tail, or 0 when the text is no such tail.
unsigned alternativeNumber(std::string_view tail) {
  if (tail.size() < 5 || tail.substr(0, 4) != ".alt" || tail[4] == '0') return 0;
  unsigned n = 0;
  for (const char c : tail.substr(4)) {
    if (!std::isdigit(static_cast<unsigned char>(c)) || n > 100000000) return 0;
    n = n * 10 + static_cast<unsigned>(c - '0');
  }
  return n;
}

std::string threshold(const image::MetricOptions& options) {
  std::ostringstream out;
  switch (options.metric) {
    case image::Metric::Pixel:
      out << options.pixel.threshold << "/255 over at most " << options.pixel.maxFraction << " of the pixels";
      break;
    case image::Metric::Ssim: out << "SSIM at least " << options.minSsim; break;
  }
  return out.str();
}

std::string xmlEscaped(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default:
        // XML 1.0 allows no control characters but tab, newline and carriage return.
        if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += '?';
        } else {
          out += c;
        }
    }
  }
  return out;
}

std::string seconds(double s) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << s;
  return out.str();
}

double totalSeconds(const std::vector<FrameCheck>& checks) {
  double total = 0;
  for (const FrameCheck& c : checks) total += c.seconds;
  return total;
}

// What a failure's or error's text says: the references tried and their verdicts, the actual
// image and the diff.
std::string details(const FrameCheck& check) {
  std::ostringstream out;
  for (const Tried& t : check.tried) out << "reference " << t.reference.string() << ": " << t.verdict.line << '\n';
  if (check.tried.empty() && !check.reference.empty())
    out << "reference " << check.reference.string() << (check.status == FrameStatus::MissingReference ? " (missing)" : "") << '\n';
  if (!check.actual.empty()) out << "actual " << check.actual.string() << '\n';
  if (check.diff) out << "diff " << check.diff->string() << '\n';
  return out.str();
}

std::string junit(const ReportHeader& header, const std::vector<FrameCheck>& checks) {
  const Tally t = tally(checks);
  const std::size_t errors = t.missingReference + t.missingActual;
  std::ostringstream out;
  const std::string counts = " tests=\"" + std::to_string(checks.size()) + "\" failures=\"" + std::to_string(t.differ) +
                             "\" errors=\"" + std::to_string(errors) + "\"";
  const std::string time = " time=\"" + seconds(totalSeconds(checks)) + "\"";
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"articula\"" << counts << time << ">\n"
      << "  <testsuite name=\"" << xmlEscaped(header.suite) << "\"" << counts << " skipped=\"0\"" << time << ">\n"
      << "    <properties>\n"
      << "      <property name=\"metric\" value=\"" << image::name(header.options.metric) << "\"/>\n"
      << "      <property name=\"threshold\" value=\"" << xmlEscaped(threshold(header.options)) << "\"/>\n"
      << "      <property name=\"reference\" value=\"" << xmlEscaped(header.reference.string()) << "\"/>\n"
      << "      <property name=\"actual\" value=\"" << xmlEscaped(header.actual.string()) << "\"/>\n"
      << "    </properties>\n";
  for (const FrameCheck& c : checks) {
    out << "    <testcase name=\"" << xmlEscaped(c.name) << "\" classname=\"" << xmlEscaped(header.suite)
        << "\" time=\"" << seconds(c.seconds) << "\"";
    const image::Verdict* v = c.verdict();
    switch (c.status) {
      case FrameStatus::Alike: out << "/>\n"; continue;
      case FrameStatus::Differ:
        out << ">\n      <failure type=\"differ\" message=\"" << xmlEscaped(v ? v->line : "differ") << "\">"
            << xmlEscaped(details(c)) << "</failure>\n";
        break;
      case FrameStatus::MissingReference:
      case FrameStatus::MissingActual:
        out << ">\n      <error type=\"" << (c.status == FrameStatus::MissingReference ? "missing-reference" : "missing-actual")
            << "\" message=\"" << name(c.status) << "\">" << xmlEscaped(details(c)) << "</error>\n";
        break;
    }
    out << "    </testcase>\n";
  }
  out << "  </testsuite>\n</testsuites>\n";
  return out.str();
}

void jsonPath(std::ostream& out, const std::optional<fs::path>& path) {
  if (path && !path->empty()) {
    io::json::string(out, path->string());
  } else {
    out << "null";
  }
}

std::string json(const ReportHeader& header, const std::vector<FrameCheck>& checks) {
  const Tally t = tally(checks);
  std::ostringstream out;
  out << "{\n  \"articula\": ";
  io::json::string(out, ARTICULA_VERSION);
  out << ",\n  \"suite\": ";
  io::json::string(out, header.suite);
  out << ",\n  \"metric\": ";
  io::json::string(out, image::name(header.options.metric));
  out << ",\n  \"threshold\": ";
  switch (header.options.metric) {
    case image::Metric::Pixel:
      out << "{\"levels\": " << header.options.pixel.threshold << ", \"max_fraction\": ";
      io::json::number(out, header.options.pixel.maxFraction);
      out << "}";
      break;
    case image::Metric::Ssim:
      out << "{\"min_ssim\": ";
      io::json::number(out, header.options.minSsim);
      out << "}";
      break;
  }
  out << ",\n  \"reference\": ";
  io::json::string(out, header.reference.string());
  out << ",\n  \"actual\": ";
  io::json::string(out, header.actual.string());
  out << ",\n  \"summary\": {\"frames\": " << checks.size() << ", \"alike\": " << t.alike << ", \"differ\": " << t.differ
      << ", \"missing_reference\": " << t.missingReference << ", \"missing_actual\": " << t.missingActual << "},\n"
      << "  \"frames\": [";
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const FrameCheck& c = checks[i];
    const image::Verdict* v = c.verdict();
    out << (i ? ",\n    " : "\n    ") << "{\"name\": ";
    io::json::string(out, c.name);
    out << ", \"status\": ";
    io::json::string(out, name(c.status));
    out << ", \"score\": ";
    if (v && v->sameSize) {
      io::json::number(out, v->score);
    } else {
      out << "null";
    }
    out << ", \"reference\": ";
    jsonPath(out, c.reference);
    out << ", \"actual\": ";
    jsonPath(out, c.actual);
    out << ", \"diff\": ";
    jsonPath(out, c.diff);
    out << ", \"line\": ";
    if (v) {
      io::json::string(out, v->line);
    } else {
      out << "null";
    }
    out << ", \"tried\": [";
    for (std::size_t k = 0; k < c.tried.size(); ++k) {
      out << (k ? ", " : "") << "{\"reference\": ";
      io::json::string(out, c.tried[k].reference.string());
      out << ", \"alike\": " << (c.tried[k].verdict.alike ? "true" : "false") << ", \"score\": ";
      io::json::number(out, c.tried[k].verdict.score);
      out << "}";
    }
    out << "]}";
  }
  out << (checks.empty() ? "]\n}\n" : "\n  ]\n}\n");
  return out.str();
}

}  // namespace

std::optional<std::string> alternativeOf(const std::string& fileName) {
  const fs::path p(fileName);
  const std::string stem = p.stem().string();  // "frame_0042.alt1"
  const std::size_t dot = stem.rfind('.');
  if (dot == std::string::npos || dot == 0 || alternativeNumber(std::string_view(stem).substr(dot)) == 0)
    return std::nullopt;
  return stem.substr(0, dot) + p.extension().string();
}

std::vector<fs::path> referencesOf(const fs::path& folder, const fs::path& relative) {
  std::vector<fs::path> found;
  const fs::path own = folder / relative;
  std::error_code ec;
  if (fs::is_regular_file(own, ec)) found.push_back(own);
  const std::string stem = relative.stem().string(), extension = relative.extension().string();
  std::map<unsigned, fs::path> alternatives;
  for (const auto& entry : fs::directory_iterator(own.parent_path(), ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() <= stem.size() + extension.size() || file.compare(0, stem.size(), stem) != 0 ||
        file.compare(file.size() - extension.size(), extension.size(), extension) != 0)
      continue;
    const unsigned n = alternativeNumber(
        std::string_view(file).substr(stem.size(), file.size() - stem.size() - extension.size()));
    if (n > 0 && entry.is_regular_file(ec)) alternatives.emplace(n, entry.path());
  }
  for (const auto& [n, path] : alternatives) found.push_back(path);
  return found;
}

std::string_view name(FrameStatus status) {
  switch (status) {
    case FrameStatus::Alike: return "alike";
    case FrameStatus::Differ: return "differ";
    case FrameStatus::MissingReference: return "missing reference";
    case FrameStatus::MissingActual: return "missing actual";
  }
  return "";  // unreachable: every status is listed above
}

const image::Verdict* FrameCheck::verdict() const {
  for (const Tried& t : tried)
    if (t.reference == reference) return &t.verdict;
  return nullptr;
}

FrameCheck checkImage(std::string name, const image::Image& actual, const std::vector<fs::path>& references,
                      const image::MetricOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  FrameCheck check;
  check.name = std::move(name);
  for (const fs::path& file : references) {
    const image::Image reference = io::readPng(file);
    if (options.metric == image::Metric::Ssim && reference.width == actual.width && reference.height == actual.height &&
        (actual.width < image::kSsimWindow || actual.height < image::kSsimWindow))
      fileError(file, "--metric ssim needs images of at least 11x11 pixels (its window); this one is " +
                          std::to_string(actual.width) + "x" + std::to_string(actual.height));
    check.tried.push_back({file, image::judge(reference, actual, options)});
    const image::Verdict& v = check.tried.back().verdict;
    const image::Verdict* closest = check.verdict();
    if (v.alike || !closest || (v.sameSize && (!closest->sameSize || image::better(options.metric, v.score, closest->score))))
      check.reference = file;
    if (v.alike) break;
  }
  if (!check.tried.empty()) check.status = check.tried.back().verdict.alike ? FrameStatus::Alike : FrameStatus::Differ;
  check.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return check;
}

void writeDiff(FrameCheck& check, const image::Image& actual, const fs::path& diff) {
  const image::Verdict* v = check.verdict();
  if (check.status != FrameStatus::Differ || !v || !v->sameSize) return;
  // The options do not travel with the check: the diff marks what the pixel metric's default
  // threshold counts, whatever the metric (docs/cli.md, "compare").
  const image::Image reference = io::readPng(check.reference);
  io::writePng(image::diffImage(reference, actual, image::CompareOptions{}.threshold), diff);
  check.diff = diff;
}

std::string describe(const FrameCheck& check, const fs::path& referenceFolder) {
  std::string line = check.name + ": ";
  const image::Verdict* v = check.verdict();
  switch (check.status) {
    case FrameStatus::Alike:
      // "alike: ..." becomes "alike (frame_0042.alt1.png): ..." when an alternative matched.
      if (check.tried.size() > 1) return line + "alike (" + check.reference.filename().string() + ")" + v->line.substr(5);
      return line + v->line;
    case FrameStatus::Differ:
      line += v->line;
      if (check.tried.size() > 1)
        line += " (closest of " + std::to_string(check.tried.size()) + " references: " + check.reference.filename().string() + ")";
      if (check.diff) line += "; diff " + check.diff->string();
      return line;
    case FrameStatus::MissingReference: return line + "missing reference " + (referenceFolder / check.name).string();
    case FrameStatus::MissingActual: return line + "missing actual frame " + check.actual.string();
  }
  return line;
}

bool notable(const FrameCheck& check) {
  return check.status != FrameStatus::Alike || check.tried.size() > 1;
}

Tally tally(const std::vector<FrameCheck>& checks) {
  Tally t;
  for (const FrameCheck& c : checks) {
    switch (c.status) {
      case FrameStatus::Alike: ++t.alike; break;
      case FrameStatus::Differ: ++t.differ; break;
      case FrameStatus::MissingReference: ++t.missingReference; break;
      case FrameStatus::MissingActual: ++t.missingActual; break;
    }
  }
  return t;
}

std::string summary(const std::vector<FrameCheck>& checks, const fs::path& referenceFolder,
                    const image::MetricOptions& options) {
  const Tally t = tally(checks);
  std::ostringstream out;
  out << "compared " << checks.size() << (checks.size() == 1 ? " frame" : " frames") << " with "
      << referenceFolder.string() << " (" << image::name(options.metric) << ", " << threshold(options)
      << "): " << t.alike << " alike, " << t.differ << " differ";
  if (t.missingReference > 0) out << ", " << t.missingReference << " without a reference";
  if (t.missingActual > 0) out << ", " << t.missingActual << " without a frame";
  return out.str();
}

ReportFormat reportFormat(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".xml") return ReportFormat::JUnit;
  if (extension == ".json") return ReportFormat::Json;
  throw InputError("--report '" + file.string() + "': name a .xml file (JUnit XML) or a .json file");
}

std::string reportText(ReportFormat format, const ReportHeader& header, const std::vector<FrameCheck>& checks) {
  switch (format) {
    case ReportFormat::JUnit: return junit(header, checks);
    case ReportFormat::Json: return json(header, checks);
  }
  return "";  // unreachable: every format is listed above
}

void writeReport(const fs::path& file, const ReportHeader& header, const std::vector<FrameCheck>& checks) {
  const std::string text = reportText(reportFormat(file), header, checks);
  io::writeOutputFile(file, std::as_bytes(std::span(text)),
                      {.subsystem = "report", .sync = false, .failAfterBytesForTesting = std::nullopt});
}

ReferenceRun::ReferenceRun(fs::path folder, OutputPattern colour, image::MetricOptions options)
    : folder_(std::move(folder)), colour_(colour), diff_(colour.beside(".diff.png")), options_(options) {}

void ReferenceRun::requireReferences(const std::vector<int>& frames, int width, int height) const {
  if (options_.metric == image::Metric::Ssim && (width < image::kSsimWindow || height < image::kSsimWindow))
    throw InputError("--metric ssim needs frames of at least 11x11 pixels (its window), not " + std::to_string(width) +
                     "x" + std::to_string(height));
  std::string missing;
  std::size_t count = 0;
  for (const int f : frames) {
    const fs::path name = fs::path(colour_.path(f)).filename();
    if (!referencesOf(folder_, name).empty()) continue;
    if (++count <= 10) missing += "\n  " + (folder_ / name).string();
  }
  if (count == 0) return;
  if (count > 10) missing += "\n  ... and " + std::to_string(count - 10) + " more";
  throw InputError("--reference " + folder_.string() + ": " + std::to_string(count) + " of " +
                   std::to_string(frames.size()) + " frames have no reference (--update-reference writes them):" + missing);
}

std::string ReferenceRun::check(const RenderedFrame& frame, FrameWriter& writer) {
  const fs::path colour = colour_.path(frame.frame);
  FrameCheck c = checkImage(colour.filename().string(), frame.images.color, referencesOf(folder_, colour.filename()), options_);
  std::string line = "alike";
  if (c.status == FrameStatus::Differ) {
    writer.write(frame);
    c.actual = fs::absolute(colour);
    writeDiff(c, frame.images.color, fs::absolute(diff_.path(frame.frame)));
    line = "differs: " + c.actual.string();
  }
  std::lock_guard lock(mutex_);
  checks_.emplace_back(frame.frame, std::move(c));
  return line;
}

std::vector<FrameCheck> ReferenceRun::results() const {
  std::lock_guard lock(mutex_);
  std::vector<std::pair<int, FrameCheck>> sorted = checks_;
  std::sort(sorted.begin(), sorted.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<FrameCheck> out;
  for (auto& [f, c] : sorted) out.push_back(std::move(c));
  return out;
}

}  // namespace articula::pipeline
