// `articula compare`: two PNG files, or two folders of them, held against a metric's limits;
// exit 1 when they differ, 2 when a frame is on one side only; a difference image and a report
// on request.
#include <algorithm>
#include <cctype>
#include <ostream>
#include <set>
#include <string>
#include <system_error>

#include "cli/commands.hpp"
#include "cli/run.hpp"
#include "common/error.hpp"
#include "image/compare.hpp"
#include "io/output_file.hpp"
#include "io/png.hpp"
#include "pipeline/reference.hpp"

namespace articula::cli {
namespace {

namespace fs = std::filesystem;

bool isPng(const fs::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension == ".png";
}

// The PNG files under folder, recursively (hidden files and folders left out, symbolic links to
// folders not followed), as '/'-separated paths relative to it.
std::set<std::string> pngFiles(const fs::path& folder) {
  std::set<std::string> files;
  std::error_code ec;
  fs::recursive_directory_iterator it(folder, ec), end;
  if (ec) throw FileError(folder, "cannot read the folder: " + ec.message());
  for (; it != end; it.increment(ec)) {
    if (ec) throw FileError(folder, "cannot read the folder: " + ec.message());
    const fs::path& path = it->path();
    if (path.filename().string().starts_with(".")) {
      if (it->is_directory(ec)) it.disable_recursion_pending();
      continue;
    }
    if (it->is_regular_file(ec) && isPng(path)) files.insert(path.lexically_relative(folder).generic_string());
  }
  return files;
}

// The frames of a reference folder: its PNG files with each alternative (STEM.altN.png) folded
// into the frame it is an alternative of.
std::set<std::string> referenceFrames(const fs::path& folder) {
  std::set<std::string> frames;
  for (const std::string& file : pngFiles(folder)) {
    const fs::path relative(file);
    const std::optional<std::string> base = pipeline::alternativeOf(relative.filename().string());
    frames.insert(base ? (relative.parent_path() / *base).generic_string() : file);
  }
  return frames;
}

// --report, when given.
void report(const CompareOptions& options, const image::MetricOptions& metric, const std::vector<pipeline::FrameCheck>& checks) {
  if (!options.metric.report) return;
  pipeline::writeReport(*options.metric.report,
                        {.suite = "compare " + options.reference.string() + " " + options.actual.string(),
                         .reference = options.reference,
                         .actual = options.actual,
                         .options = metric},
                        checks);
}

fs::path diffName(const std::string& frame) {
  return fs::path(frame).replace_extension(".diff.png");
}

int compareFolders(const CompareOptions& options, const image::MetricOptions& metric, std::ostream& out,
                   std::ostream& err) {
  const std::set<std::string> references = referenceFrames(options.reference);
  const std::set<std::string> actuals = pngFiles(options.actual);
  // The diffs go into a folder of their own: in an input folder they would be frames the next
  // comparison reads. The report replaces no input image.
  io::InputFiles folders, images;
  folders.add(options.reference);
  folders.add(options.actual);
  if (options.diff) folders.refuse(*options.diff, "--diff");
  for (const std::string& name : pngFiles(options.reference)) images.add(options.reference / name);
  for (const std::string& name : actuals) images.add(options.actual / name);
  if (options.metric.report) images.refuse(*options.metric.report, "--report");
  std::set<std::string> names = references;
  names.insert(actuals.begin(), actuals.end());
  std::vector<pipeline::FrameCheck> checks;
  for (const std::string& name : names) {
    const fs::path actual = options.actual / name;
    if (!actuals.contains(name)) {
      pipeline::FrameCheck c;
      c.name = name;
      c.status = pipeline::FrameStatus::MissingActual;
      c.actual = actual;
      c.reference = options.reference / name;
      checks.push_back(std::move(c));
      continue;
    }
    const image::Image image = io::readPng(actual);
    pipeline::FrameCheck c = pipeline::checkImage(name, image, pipeline::referencesOf(options.reference, name), metric);
    c.actual = actual;
    if (c.status == pipeline::FrameStatus::MissingReference) c.reference = options.reference / name;
    if (options.diff) pipeline::writeDiff(c, image, *options.diff / diffName(name));
    checks.push_back(std::move(c));
  }
  for (const pipeline::FrameCheck& c : checks)
    if (pipeline::notable(c)) out << pipeline::describe(c, options.reference) << '\n';
  out << pipeline::summary(checks, options.reference, metric) << '\n';
  report(options, metric, checks);
  const pipeline::Tally t = pipeline::tally(checks);
  for (const pipeline::FrameCheck& c : checks) {
    if (c.status == pipeline::FrameStatus::MissingReference)
      err << (options.reference / c.name).string() << ": error: no reference for " << c.actual.string() << '\n';
    if (c.status == pipeline::FrameStatus::MissingActual)
      err << c.actual.string() << ": error: no frame to hold against the reference " << c.reference.string() << '\n';
  }
  if (t.missingReference + t.missingActual > 0) return kBadInput;
  return t.differ > 0 ? kNegative : kOk;
}

}  // namespace

int compareCommand(const CompareOptions& options, std::ostream& out, std::ostream& err) {
  const image::MetricOptions metric = metricOptions(options.metric);
  std::error_code ec;
  const bool referenceFolder = fs::is_directory(options.reference, ec), actualFolder = fs::is_directory(options.actual, ec);
  if (referenceFolder != actualFolder)
    throw InputError("compare: give two PNG files or two folders, not a " + std::string(referenceFolder ? "folder" : "file") +
                     " and a " + (actualFolder ? "folder" : "file"));
  if (referenceFolder) return compareFolders(options, metric, out, err);

  // Two files; the reference's alternatives (REF.alt1.png ...) count too.
  std::vector<fs::path> references = pipeline::referencesOf(options.reference.parent_path(), options.reference.filename());
  io::InputFiles inputs;
  for (const fs::path& file : references) inputs.add(file);
  inputs.add(options.reference);
  inputs.add(options.actual);
  if (options.diff) inputs.refuse(*options.diff, "--diff");
  if (options.metric.report) inputs.refuse(*options.metric.report, "--report");
  if (options.diff && options.metric.report && *options.diff == *options.metric.report)
    throw InputError("--diff and --report both name '" + options.diff->string() + "' (name two files)");
  if (references.empty() || references.front() != options.reference) (void)io::readPng(options.reference);  // its error
  const image::Image actual = io::readPng(options.actual);
  pipeline::FrameCheck c = pipeline::checkImage(options.actual.filename().string(), actual, references, metric);
  c.actual = options.actual;
  std::string line = pipeline::describe(c, options.reference.parent_path());
  line.erase(0, c.name.size() + 2);  // one image: the verdict alone, as before folders
  out << line << '\n';
  if (options.diff && c.verdict()->sameSize) {
    const image::Image reference = io::readPng(c.reference);
    io::writePng(image::diffImage(reference, actual, metric.pixel.threshold), *options.diff);
    c.diff = *options.diff;
  }
  report(options, metric, {c});
  return c.status == pipeline::FrameStatus::Alike ? kOk : kNegative;
}

}  // namespace articula::cli
