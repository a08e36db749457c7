#include "render/gl_context.hpp"

#include <array>
#include <cstdlib>
#include <string>

#include "common/error.hpp"
#include "render/gl.hpp"
#include "render/gl_backend_support.hpp"
#include "render/osmesa_context.hpp"

namespace articula::render {
namespace {

constexpr int kMajor = 3;
constexpr int kMinor = 3;

// The context current on this thread, as far as articula's contexts know.
thread_local GlContext* currentContext = nullptr;
// The get-proc-address that filled glad's (process-wide) pointers; another back end's context
// needs them filled again by its own.
GlContext::ProcAddressLoader loadedWith = nullptr;

constexpr std::array kBuilt = {GlBackend::EglDevice, GlBackend::EglSurfaceless,
#if ARTICULA_WITH_OSMESA
                               GlBackend::Osmesa
#endif
};

std::string glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

std::unique_ptr<GlContext> createBackend(GlBackend backend, std::optional<int> device,
                                         DeviceChoice choice) {
  switch (backend) {
    case GlBackend::EglDevice:
      return createEglDeviceContext(device, choice);
    case GlBackend::EglSurfaceless:
      return createEglSurfacelessContext();
    case GlBackend::Osmesa:
#if ARTICULA_WITH_OSMESA
      return std::make_unique<OsmesaContext>();
#else
      throw EnvironmentError(
          "OSMesa: this build of articula has no OSMesa back end (libOSMesa was not found when it "
          "was built, or ARTICULA_WITH_OSMESA was OFF); use egl-surfaceless or egl-device");
#endif
  }
  throw EnvironmentError("GL: unknown back end");
}

}  // namespace

std::string_view name(GlBackend backend) {
  switch (backend) {
    case GlBackend::EglDevice:
      return "egl-device";
    case GlBackend::EglSurfaceless:
      return "egl-surfaceless";
    case GlBackend::Osmesa:
      return "osmesa";
  }
  return "unknown";
}

std::string_view errorPrefix(GlBackend backend) {
  switch (backend) {
    case GlBackend::EglDevice:
      return "EGL device";
    case GlBackend::EglSurfaceless:
      return "EGL surfaceless";
    case GlBackend::Osmesa:
      return "OSMesa";
  }
  return "GL";
}

std::string mesaEnvironment() {
  std::string set;
  for (const char* name : {"GALLIUM_DRIVER", "MESA_GL_VERSION_OVERRIDE",
                           "MESA_GLSL_VERSION_OVERRIDE", "LIBGL_ALWAYS_SOFTWARE"}) {
    if (const char* value = std::getenv(name)) {
      if (!set.empty()) set += ", ";
      set += std::string(name) + "=" + value;
    }
  }
  return set;
}

std::optional<GlBackend> parseGlBackend(std::string_view text) {
  for (const GlBackend backend :
       {GlBackend::EglDevice, GlBackend::EglSurfaceless, GlBackend::Osmesa})
    if (name(backend) == text) return backend;
  return std::nullopt;
}

std::span<const GlBackend> builtGlBackends() {
  return kBuilt;
}

GlContext::~GlContext() {
  if (currentContext == this) currentContext = nullptr;
}

bool GlContext::isCurrent() const {
  return currentContext == this && isBoundToThread();
}

void GlContext::makeCurrent() {
  if (isCurrent()) return;
  // Two libraries that each believe a context of theirs is current would both dispatch GL calls:
  // the other back end's context leaves the thread first.
  if (currentContext != nullptr && currentContext->procAddressLoader() != procAddressLoader())
    currentContext->releaseFromThread();
  currentContext = nullptr;
  bindToThread();
  currentContext = this;
  if (loadedWith != procAddressLoader()) {
    loadedWith = nullptr;
    if (gladLoadGL(procAddressLoader()) == 0)
      throw EnvironmentError(std::string(errorPrefix(backend_)) +
                             ": cannot load the OpenGL entry points (the context gives no "
                             "GL_VERSION)");
    loadedWith = procAddressLoader();
  }
}

void GlContext::forgetIfCurrent() noexcept {
  if (currentContext != this) return;
  releaseFromThread();
  currentContext = nullptr;
}

void GlContext::finishCreation() {
  makeCurrent();
  renderer_ = glString(GL_RENDERER);
  version_ = glString(GL_VERSION);
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  if (major * 10 + minor < kMajor * 10 + kMinor || (profile & GL_CONTEXT_CORE_PROFILE_BIT) == 0)
    throw EnvironmentError(std::string(errorPrefix(backend_)) +
                           ": asked for an OpenGL 3.3 core-profile context, got '" + version_ +
                           "' from '" + renderer_ + "'");
}

std::unique_ptr<GlContext> createGlContext(const GlRequest& request,
                                           std::vector<std::string>* skipped) {
  if (request.backend) return createBackend(*request.backend, request.device, DeviceChoice::AnyDevice);
  // auto uses a software EGL device only when asked for by index: surfaceless is the same llvmpipe.
  const DeviceChoice choice = request.device ? DeviceChoice::AnyDevice : DeviceChoice::HardwareOnly;
  std::string reasons;
  std::vector<std::string> passed;
  for (const GlBackend backend : builtGlBackends()) {
    try {
      std::unique_ptr<GlContext> context = createBackend(backend, request.device, choice);
      if (skipped != nullptr) skipped->insert(skipped->end(), passed.begin(), passed.end());
      return context;
    } catch (const EnvironmentError& e) {
      std::string why = e.what();
      const std::string prefix = std::string(errorPrefix(backend)) + ": ";
      if (why.rfind(prefix, 0) == 0) why.erase(0, prefix.size());
      passed.push_back(std::string(name(backend)) + ": " + why);
      reasons += (reasons.empty() ? "" : "; ") + passed.back();
    }
  }
  throw EnvironmentError("GL: no OpenGL back end works here: " + reasons);
}

}  // namespace articula::render
