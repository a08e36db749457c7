#pragma once
// The two error types that cross module boundaries (see ../shared/STYLE.md, "Errors").
// Scene-file problems are not exceptions but located diagnostics (scene/diagnostics.hpp).
#include <stdexcept>
#include <string>

namespace articula {

// Bad input that is not scene text: a mesh or PNG file that is missing, unreadable or corrupt,
// a bad command-line value. The message names the file. Exit code 2.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The environment failed: no GL context, a shader that does not compile, an output folder that
// cannot be written, a full disk. The message starts with the subsystem ("OSMesa: ", "GL: ",
// "png: ") and names the path where there is one. Exit code 3.
struct EnvironmentError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace articula
