#pragma once
// The error types that cross module boundaries: bad input (exit 2) and a failed environment
// (exit 3). Scene-file problems are not exceptions but located diagnostics (scene/diagnostics.hpp).
#include <filesystem>
#include <stdexcept>
#include <string>
#include <utility>

namespace articula {

// Bad input that is not scene text: a mesh or PNG file that is missing, unreadable or corrupt,
// a bad command-line value. The message names the file. Exit code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Bad input found in one file (missing, unreadable, corrupt). what() is "<path>: <reason>"; the
// command line prints it as "<path>: error: <reason>", the form of a located scene diagnostic
// without a line and column.
class FileError : public InputError {
 public:
  FileError(std::filesystem::path path, std::string reason)
      : InputError(path.string() + ": " + reason), path_(std::move(path)), reason_(std::move(reason)) {}
  const std::filesystem::path& path() const { return path_; }
  const std::string& reason() const { return reason_; }

 private:
  std::filesystem::path path_;
  std::string reason_;
};

// Throws FileError(path, reason): the one way io reports a bad file.
[[noreturn]] inline void fileError(const std::filesystem::path& path, std::string reason) {
  throw FileError(path, std::move(reason));
}

// The environment failed: no GL context, a shader that does not compile, an output folder that
// cannot be written, a full disk. The message starts with the subsystem ("OSMesa: ", "GL: ",
// "png: ") and names the path where there is one. Exit code 3.
struct EnvironmentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace articula
