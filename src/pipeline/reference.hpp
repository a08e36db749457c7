#pragma once
// Golden-image checks over files: a frame's reference images (the frame's own name and its
// alternatives), one frame judged against them, the lines `compare` and `render --reference`
// print, and the JUnit XML and JSON reports.
//
// Alternatives: beside REF/frame_0042.png a reference folder may hold frame_0042.alt1.png,
// frame_0042.alt2.png, ... (STEM.altN.EXT, N = 1, 2, ... in any order, gaps allowed): accepted
// baselines of the same frame, e.g. one per rasteriser (llvmpipe, a GPU). A frame is alike when
// any one of them is; they are tried in order, the frame's own name first, then N ascending.
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "image/image.hpp"
#include "image/metric.hpp"
#include "io/png.hpp"
#include "pipeline/frame_writer.hpp"
#include "pipeline/frames.hpp"
#include "pipeline/rendered_frame.hpp"

namespace articula::pipeline {

// For a name STEM.altN.EXT (N one or more digits, not 0): STEM.EXT, the frame it is an
// alternative of; nothing for any other name.
std::optional<std::string> alternativeOf(const std::string& fileName);

// The references of `relative` (a file name, or a path inside folder) in folder: folder/relative
// if it exists, then each alternative that exists, N ascending. Empty when there is none.
std::vector<std::filesystem::path> referencesOf(const std::filesystem::path& folder,
                                                const std::filesystem::path& relative);

enum class FrameStatus {
  Alike,             // one of the references is alike
  Differ,            // none is
  MissingReference,  // the frame has no reference
  MissingActual,     // a reference has no frame to compare with (compare of two folders)
};
std::string_view name(FrameStatus status);  // "alike", "differ", "missing reference", "missing actual"

struct Tried {
  std::filesystem::path reference;
  image::Verdict verdict;
};

struct FrameCheck {
  std::string name;  // the frame's file name, or its path inside the compared folders ('/'-separated)
  FrameStatus status = FrameStatus::MissingReference;
  std::filesystem::path actual;     // the image checked: the file compared, or the frame written
  std::filesystem::path reference;  // Alike: the reference that matched; Differ: the closest
  std::vector<Tried> tried;         // every reference compared, in order (Alike: the match is last)
  std::optional<std::filesystem::path> diff;  // the difference image written, if any
  double seconds = 0;               // the time the comparison took
  const image::Verdict* verdict() const;  // the matched or closest reference's, or null
};

// Judges actual against each of references in turn until one is alike (Alike; its verdict is
// the last tried), else Differ with the closest (by the metric's score) as `reference`. An empty
// list gives MissingReference. Throws InputError as io::readPng for a bad reference file, and
// for an SSIM of images smaller than the window.
FrameCheck checkImage(std::string name, const image::Image& actual, const std::vector<std::filesystem::path>& references,
                      const image::MetricOptions& options);

// The difference image of a Differ check against its closest reference (image::diffImage at the
// pixel threshold), written atomically to `diff` when the sizes agree; records it in check.diff.
void writeDiff(FrameCheck& check, const image::Image& actual, const std::filesystem::path& diff);

// The line printed for one frame: "frame_0042.png: differ: SSIM 0.951234 (limit 0.995); ...;
// diff out/frame_0042.diff.png", "frame_0042.png: alike (frame_0042.alt1.png): ...",
// "frame_0042.png: missing reference tests/golden/frame_0042.png".
std::string describe(const FrameCheck& check, const std::filesystem::path& referenceFolder);

// Whether a check gets a line of its own: it is not alike, or an alternative matched.
bool notable(const FrameCheck& check);

struct Tally {
  std::size_t alike = 0, differ = 0, missingReference = 0, missingActual = 0;
};
Tally tally(const std::vector<FrameCheck>& checks);
// "compared 120 frames with tests/golden (ssim, limit 0.995): 118 alike, 2 differ"
// (", 1 without a reference, 1 without a frame" when there are such).
std::string summary(const std::vector<FrameCheck>& checks, const std::filesystem::path& referenceFolder,
                    const image::MetricOptions& options);

// What a report says besides the frames.
struct ReportHeader {
  std::string suite;                  // "compare REF ACT", "render ur5"
  std::filesystem::path reference;    // the reference folder or file
  std::filesystem::path actual;       // the folder or file checked (render: the output folder)
  image::MetricOptions options;
};

// A report's format, by the file's extension: .xml JUnit XML, .json JSON. Throws InputError for
// any other name (before anything is compared).
enum class ReportFormat { JUnit, Json };
ReportFormat reportFormat(const std::filesystem::path& file);

// The report's text. JUnit: one <testsuites> with one <testsuite> (tests, failures = Differ,
// errors = missing frames), one <testcase> per frame named by its name, a Differ one with a
// <failure> whose message is the verdict and whose text names the references and the diff, a
// missing one with an <error>. JSON: {"articula", "suite", "metric", "threshold", "reference",
// "actual", "summary": {...}, "frames": [{"name", "status", "score", "reference", "actual",
// "diff", "line", "tried": [...]}]}.
std::string reportText(ReportFormat format, const ReportHeader& header, const std::vector<FrameCheck>& checks);
// Writes reportText to file atomically (io::writeOutputFile), its folder created.
void writeReport(const std::filesystem::path& file, const ReportHeader& header, const std::vector<FrameCheck>& checks);

// `render --reference`: each rendered frame's colour image held against its references, on the
// encoder's worker threads; a frame alike is not written, a differing one is (every file of it,
// through the FrameWriter) with its difference image beside it (frame_0042.diff.png).
class ReferenceRun {
 public:
  // The references of frame f are folder/<the colour file's name of frame f>.
  ReferenceRun(std::filesystem::path folder, OutputPattern colour, image::MetricOptions options);

  // Throws InputError naming every frame of `frames` without a reference ("missing reference
  // frame ...: REF/frame_0042.png"), one per line, and for an SSIM of frames too small for it.
  void requireReferences(const std::vector<int>& frames, int width, int height) const;

  // Checks the frame; writes its files and diff when it differs. Thread-safe. Returns the line
  // for the progress output ("alike", "differs -> PATH").
  std::string check(const RenderedFrame& frame, FrameWriter& writer);

  // Every check so far, in frame order.
  std::vector<FrameCheck> results() const;
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path folder_;
  OutputPattern colour_, diff_;
  image::MetricOptions options_;
  mutable std::mutex mutex_;
  std::vector<std::pair<int, FrameCheck>> checks_;
};

}  // namespace articula::pipeline
