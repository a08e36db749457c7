#pragma once
// Located diagnostics in compiler style for scene files:
//   scene.yaml:12:13: error: unknown parent link 'forarm' (did you mean 'forearm'?)
//      12 |     parent: forarm
//         |             ^
// Every error of one load is collected, then the load stops with a SceneError holding them all.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace articula::scene {

struct SourceLocation {
  int line = 0;    // 1-based; 0 when unknown (the whole file)
  int column = 0;  // 1-based
};

struct Diagnostic {
  SourceLocation where;
  std::string message;
  std::vector<std::string> notes;  // printed as "note: ..." lines after the caret
};

// Formats diagnostics against the file's text: "file:line:col: error: message", the source line
// and a caret under the column, then the notes.
std::string formatDiagnostics(std::string_view fileName, std::string_view text,
                              const std::vector<Diagnostic>& diagnostics);

// Line `line` (1-based) of text without its line ending ("\n" or "\r\n"); empty past the end.
std::string_view sourceLine(std::string_view text, int line);

// Thrown by the scene loader when the file has errors; what() is the formatted text.
class SceneError : public std::runtime_error {
 public:
  SceneError(std::string formatted, std::vector<Diagnostic> diagnostics)
      : std::runtime_error(std::move(formatted)), diagnostics_(std::move(diagnostics)) {}
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// The candidate closest to word by edit distance, when it is close enough to be a likely typo;
// empty otherwise. For "did you mean ...?" notes.
std::string closestMatch(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace articula::scene
