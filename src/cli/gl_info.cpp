// `articula gl-info`: which OpenGL back ends this build has and which of them work here. It makes
// one context of each in turn (and one as auto would), so what it says is what render would find.
#include <algorithm>
#include <memory>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "io/json.hpp"
#include "cli/run.hpp"
#include "common/error.hpp"

namespace articula::cli {
namespace {

struct Trial {
  render::GlBackend backend = render::GlBackend::EglDevice;
  bool built = false;
  std::optional<std::string> error;  // why it fails (also for one not built); empty: it works
  std::string device, renderer, version;
};

Trial attempt(const render::GlRequest& request, std::vector<std::string>* skipped) {
  Trial trial;
  if (request.backend) trial.backend = *request.backend;
  try {
    const std::unique_ptr<render::GlContext> context = render::createGlContext(request, skipped);
    trial.backend = context->backend();
    trial.device = context->device();
    trial.renderer = context->glRenderer();
    trial.version = context->glVersion();
  } catch (const EnvironmentError& e) {
    trial.error = e.what();
  }
  return trial;
}

void printJson(const std::vector<Trial>& trials, const Trial& automatic, std::ostream& out) {
  out << "{\n  \"backends\": [";
  for (std::size_t i = 0; i < trials.size(); ++i) {
    const Trial& t = trials[i];
    out << (i == 0 ? "\n" : ",\n") << "    {\"name\": ";
    io::json::string(out, render::name(t.backend));
    out << ", \"built\": " << (t.built ? "true" : "false") << ", \"works\": " << (t.error ? "false" : "true");
    if (t.error) {
      out << ", \"error\": ";
      io::json::string(out, *t.error);
    } else {
      out << ", \"device\": ";
      io::json::string(out, t.device);
      out << ", \"renderer\": ";
      io::json::string(out, t.renderer);
      out << ", \"version\": ";
      io::json::string(out, t.version);
    }
    out << '}';
  }
  out << "\n  ],\n  \"auto\": ";
  if (automatic.error)
    out << "null";
  else
    io::json::string(out, render::name(automatic.backend));
  out << "\n}\n";
}

void printText(const std::vector<Trial>& trials, const Trial& automatic, const std::vector<std::string>& skipped,
               std::ostream& out) {
  std::size_t width = 0;
  for (const Trial& t : trials) width = std::max(width, render::name(t.backend).size());
  for (const Trial& t : trials) {
    const std::string name(render::name(t.backend));
    out << name << std::string(width + 2 - name.size(), ' ');
    if (!t.built)
      out << "not in this build\n";
    else if (t.error)
      out << "fails: " << *t.error << '\n';
    else
      out << "works: " << (t.device.empty() ? "" : t.device + "; ") << t.renderer << "; " << t.version << '\n';
  }
  if (automatic.error) {
    out << "auto finds none of them\n";
    return;
  }
  out << "auto takes " << render::name(automatic.backend);
  for (const std::string& line : skipped) out << " (skipped " << line << ')';
  out << '\n';
}

}  // namespace

int glInfoCommand(const GlInfoOptions& options, std::ostream& out, std::ostream& err) {
  const std::optional<int> device = glDevice(options.gl, processEnvironment);
  quietenEgl();
  const std::span<const render::GlBackend> built = render::builtGlBackends();
  std::vector<Trial> trials;
  for (const render::GlBackend backend : everyGlBackend()) {
    const bool inBuild = std::find(built.begin(), built.end(), backend) != built.end();
    Trial trial = attempt({.backend = backend, .device = device}, nullptr);  // one not built says so
    trial.built = inBuild;
    trials.push_back(trial);
  }
  std::vector<std::string> skipped;
  const Trial automatic = attempt({.backend = std::nullopt, .device = device}, &skipped);

  if (options.json)
    printJson(trials, automatic, out);
  else
    printText(trials, automatic, skipped, out);
  if (std::any_of(trials.begin(), trials.end(), [](const Trial& t) { return t.built && !t.error; })) return kOk;
  err << "articula: error: gl-info: no OpenGL back end works here\n";
  return kEnvironment;
}

}  // namespace articula::cli
