#include "cli/gl_choice.hpp"

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdlib>
#include <ostream>
#include <string_view>

#include "common/error.hpp"

namespace articula::cli {
namespace {

// "auto, egl-device, egl-surfaceless or osmesa".
std::string acceptedNames() {
  std::string names = "auto";
  const std::vector<render::GlBackend> backends = everyGlBackend();
  for (std::size_t i = 0; i < backends.size(); ++i)
    names += (i + 1 == backends.size() ? " or " : ", ") + std::string(render::name(backends[i]));
  return names;
}

}  // namespace

const char* processEnvironment(const char* name) {
  return std::getenv(name);
}

std::vector<render::GlBackend> everyGlBackend() {
  return {render::GlBackend::EglDevice, render::GlBackend::EglSurfaceless, render::GlBackend::Osmesa};
}

void addGlOptions(CLI::App& command, GlOptions& options, bool withBackend) {
  if (withBackend)
    command.add_option("--gl", options.backend,
                       "OpenGL back end: " + acceptedNames() + " [$ARTICULA_GL, else auto]");
  command.add_option("--gl-device", options.device,
                     "EGL device index for egl-device (CUDA_VISIBLE_DEVICES order when set) "
                     "[$ARTICULA_GL_DEVICE, else the first GPU]");
}

std::optional<int> glDevice(const GlOptions& options, const Environment& environment) {
  if (options.device) return options.device;
  const char* value = environment("ARTICULA_GL_DEVICE");
  if (value == nullptr || *value == '\0') return std::nullopt;
  const std::string_view text(value);
  int device = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), device);
  if (error != std::errc() || end != text.data() + text.size())
    throw InputError("ARTICULA_GL_DEVICE=" + std::string(text) + " is not a device index (0 is the first EGL device)");
  return device;
}

render::GlRequest glRequest(const GlOptions& options, const Environment& environment) {
  render::GlRequest request;
  request.device = glDevice(options, environment);
  std::optional<std::string> value;
  std::string what;  // how the user named it, for the message
  if (options.backend) {
    value = *options.backend;
    what = "--gl '" + *value + "'";
  } else if (const char* variable = environment("ARTICULA_GL"); variable != nullptr && *variable != '\0') {
    value = variable;
    what = "ARTICULA_GL=" + *value;
  }
  if (value && *value != "auto") {
    request.backend = render::parseGlBackend(*value);
    if (!request.backend) throw InputError(what + ": no such GL back end (use " + acceptedNames() + ")");
  }
  quietenEgl();
  return request;
}

void quietenEgl() {
  ::setenv("EGL_LOG_LEVEL", "fatal", 0);
}

std::string describe(const render::GlContext& context) {
  std::string text(render::name(context.backend()));
  if (!context.device().empty()) text += ", " + context.device();
  return text + ", " + context.glRenderer();
}

void noteSkippedGlBackends(const std::vector<std::string>& skipped, std::ostream& err) {
  for (const std::string& line : skipped) err << "articula: note: skipped " << line << '\n';
}

}  // namespace articula::cli
