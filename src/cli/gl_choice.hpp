#pragma once
// How the commands that draw choose their OpenGL back end: --gl and --gl-device, or ARTICULA_GL
// and ARTICULA_GL_DEVICE where the option is not given, turned into a render::GlRequest; what the
// command line says about the choice (the back ends auto passed over, the one it took).
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "render/gl_context.hpp"

namespace CLI {
class App;
}

namespace articula::cli {

// Reads an environment variable (std::getenv in the commands, a table in tests); null: unset.
using Environment = std::function<const char*(const char*)>;
// This process's environment (std::getenv).
const char* processEnvironment(const char* name);

// What the command line said; empty: not given.
struct GlOptions {
  std::optional<std::string> backend;  // --gl: auto or a back end's name
  std::optional<int> device;           // --gl-device
};

// Adds --gl (unless withBackend is false) and --gl-device to a command.
void addGlOptions(CLI::App& command, GlOptions& options, bool withBackend = true);

// Every back end, built or not, in auto's order: the names --gl takes besides auto.
std::vector<render::GlBackend> everyGlBackend();

// The request the options make, each option taking the place of its variable. Throws InputError
// naming the option or the variable for a value that is no back end or no device index. It also
// calls quietenEgl().
render::GlRequest glRequest(const GlOptions& options, const Environment& environment);

// Sets EGL_LOG_LEVEL=fatal unless the user set it: Mesa's libEGL would otherwise print its own
// "libEGL warning:" lines, which only repeat, less clearly, the reason createGlContext gives. Call
// it before EGL is first used (libEGL reads it then).
void quietenEgl();

// The device index alone (--gl-device, else ARTICULA_GL_DEVICE); throws InputError as glRequest.
std::optional<int> glDevice(const GlOptions& options, const Environment& environment);

// "egl-surfaceless, llvmpipe (LLVM 15.0.6, 256 bits)", with the device between the two where
// there is one ("egl-device, EGL device 0 (software), llvmpipe ...").
std::string describe(const render::GlContext& context);

// Writes "articula: note: skipped BACK-END: REASON" to err for each back end auto passed over.
void noteSkippedGlBackends(const std::vector<std::string>& skipped, std::ostream& err);

}  // namespace articula::cli
