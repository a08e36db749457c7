#pragma once
// Located diagnostics in compiler style for scene files:
//   scene.yaml:12:13: error: unknown parent link 'forarm' (did you mean 'forearm'?)
//      12 |     parent: forarm
//         |             ^
// Every error of one load is collected, then the load stops with a SceneError holding them all.
// Each diagnostic names its own file, so that errors found later in other modules (a mesh that
// fails to load) and by other readers print in the same form.
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace articula::scene {

struct SourceLocation {
  std::string file;  // as the user named it
  int line = 0;      // 1-based; 0 when unknown (the whole file)
  int column = 0;    // 1-based
};

struct Diagnostic {
  SourceLocation where;
  std::string message;
  std::vector<std::string> notes;  // printed as "note: ..." lines after the caret
};

// A file's text already in memory (the scene being parsed), so that its lines need not be read
// again, and cannot have changed on disk since.
struct SourceText {
  std::string_view file;  // as in SourceLocation::file
  std::string_view text;
};

// Formats diagnostics, each against its own file: "file:line:col: error: message", the source
// line and a caret under the column, then the notes ("file: note: ..."). The source line comes
// from `inMemory` when the diagnostic is in that file, else from the file on disk; for a file that
// cannot be read, only the "file:line:col: error:" line and the notes are printed.
std::string formatDiagnostics(const std::vector<Diagnostic>& diagnostics,
                              std::optional<SourceText> inMemory = std::nullopt);

// Line `line` (1-based) of text without its line ending ("\n" or "\r\n"); empty past the end.
std::string_view sourceLine(std::string_view text, int line);

// Thrown by the scene loader when the file has errors; what() is the formatted text.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string formatted, std::vector<Diagnostic> diagnostics)
      : std::runtime_error(std::move(formatted)), diagnostics_(std::move(diagnostics)) {}
  // Formatted with formatDiagnostics, source lines read from disk.
  explicit SceneError(std::vector<Diagnostic> diagnostics)
      : SceneError(formatDiagnostics(diagnostics), diagnostics) {}
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// The candidate closest to word by edit distance (the first of equals), when it is close enough
// to be a likely typo (at most a third of word's letters changed); empty otherwise. The work is
// bounded whatever the input: distances are computed in a band up to the best so far, and once
// kSuggestionCells entries have been computed, the remaining candidates are not compared (a
// scene of some hundred thousand long names may then get no suggestion; docs/RELIABILITY.md).
inline constexpr std::size_t kSuggestionCells = std::size_t{1} << 24;
std::string closestMatch(std::string_view word, std::span<const std::string_view> candidates);

// " (did you mean 'candidate'?)" for the closestMatch, empty when there is none: the one wording
// of every suggestion a message makes.
// A name from the file as messages quote it: 'name'.
inline std::string quote(std::string_view name) {
  // Appended piece by piece: "'" + std::string(name) + "'" trips GCC 12's false -Wrestrict.
  std::string quoted;
  quoted.reserve(name.size() + 2);
  quoted += '\'';
  quoted += name;
  quoted += '\'';
  return quoted;
}

std::string didYouMean(std::string_view word, std::span<const std::string_view> candidates);
std::string didYouMean(std::string_view word, const std::vector<std::string>& candidates);

// "a, b or c": a closed set of names as messages list it (beforeLast ", ": "a, b, c").
std::string nameList(std::span<const std::string_view> names, std::string_view beforeLast = " or ");

}  // namespace articula::scene
