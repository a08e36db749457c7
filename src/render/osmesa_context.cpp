#include "render/osmesa_context.hpp"

#include "render/gl.hpp"
// gl.hpp first: osmesa.h needs GL's types, and its own #include <GL/gl.h> is then skipped (glad
// defines that header's guard), so the macros it would define come from here.
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "common/error.hpp"
#include "render/gl_backend_support.hpp"

namespace articula::render {
namespace {

constexpr int kMajor = 3;
constexpr int kMinor = 3;
constexpr int kDepthBits = 24;

// The library, opened the first time an OSMesa context is asked for: ARTICULA_OSMESA_LIBRARY
// from the environment (a Mesa of one's own) or the build's.
const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary library = [] {
    const char* file = std::getenv("ARTICULA_OSMESA_LIBRARY");
    return openOsmesaLibrary(file != nullptr && *file != '\0' ? file : ARTICULA_OSMESA_LIBRARY);
  }();
  return library;
}

template <typename Function>
Function symbol(void* library, const char* name, const std::string& file) {
  void* address = dlsym(library, name);
  if (address == nullptr)
    throw EnvironmentError("OSMesa: " + file + " has no " + name +
                           ", which every libOSMesa has: is it libOSMesa?");
  return reinterpret_cast<Function>(address);
}

}  // namespace

OsmesaLibrary openOsmesaLibrary(const std::string& file) {
  // Never closed: Mesa's drivers do not expect to be unloaded.
  void* library = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    const char* why = dlerror();
    throw EnvironmentError("OSMesa: cannot load " + file + " (" + (why ? why : "unknown reason") +
                           "); Debian: apt install libosmesa6, or use an EGL back end (Mesa 25.1 "
                           "and later have no OSMesa)");
  }
  try {
    return {
        .createContextAttribs = symbol<decltype(&OSMesaCreateContextAttribs)>(
            library, "OSMesaCreateContextAttribs", file),
        .destroyContext =
            symbol<decltype(&OSMesaDestroyContext)>(library, "OSMesaDestroyContext", file),
        .makeCurrent = symbol<decltype(&OSMesaMakeCurrent)>(library, "OSMesaMakeCurrent", file),
        .getCurrentContext =
            symbol<decltype(&OSMesaGetCurrentContext)>(library, "OSMesaGetCurrentContext", file),
        .getProcAddress =
            symbol<decltype(&OSMesaGetProcAddress)>(library, "OSMesaGetProcAddress", file),
    };
  } catch (...) {
    dlclose(library);  // not libOSMesa: nothing of it is in use
    throw;
  }
}

OsmesaContext::OsmesaContext(int width, int height)
    : GlContext(GlBackend::Osmesa),
      width_(width),
      height_(height),
      colorBuffer_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         kDepthBits,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         kMajor,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         kMinor,
                         0};
  // libOSMesa 22.3 (Debian 12) has these two drivers; for any other GALLIUM_DRIVER,
  // OSMesaCreateContextAttribs dereferences a null screen and the process dies of SIGSEGV.
  if (const char* driver = std::getenv("GALLIUM_DRIVER"); driver != nullptr && *driver != '\0' &&
                                                          std::string_view(driver) != "llvmpipe" &&
                                                          std::string_view(driver) != "softpipe") {
    throw EnvironmentError("OSMesa: GALLIUM_DRIVER=" + std::string(driver) +
                           " names a driver that libOSMesa does not have (it has llvmpipe and "
                           "softpipe); unset GALLIUM_DRIVER or set it to llvmpipe");
  }
  context_ = osmesa().createContextAttribs(attribs, nullptr);
  if (context_ == nullptr) {
    const std::string environment = mesaEnvironment();
    throw EnvironmentError(
        "OSMesa: OSMesaCreateContextAttribs failed for an OpenGL " + std::to_string(kMajor) + "." +
        std::to_string(kMinor) + " core-profile context (RGBA8, " + std::to_string(kDepthBits) +
        "-bit depth); libOSMesa from Mesa with the llvmpipe driver is needed (Debian: libosmesa6)" +
        (environment.empty()
             ? std::string()
             : "; Mesa's environment has " + environment + ", which may forbid it"));
  }
  try {
    finishCreation();
  } catch (...) {
    forgetIfCurrent();
    osmesa().destroyContext(context_);
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  forgetIfCurrent();
  osmesa().destroyContext(context_);
}

bool OsmesaContext::isBoundToThread() const {
  return osmesa().getCurrentContext() == context_;
}

void OsmesaContext::releaseFromThread() noexcept {
  osmesa().makeCurrent(nullptr, nullptr, 0, 0, 0);
}

GlContext::ProcAddressLoader OsmesaContext::procAddressLoader() const {
  return osmesa().getProcAddress;
}

void OsmesaContext::bindToThread() {
  if (osmesa().makeCurrent(context_, colorBuffer_.data(), GL_UNSIGNED_BYTE, width_, height_) ==
      GL_FALSE) {
    throw EnvironmentError("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(width_) +
                           "x" + std::to_string(height_) + " RGBA8 buffer");
  }
}

}  // namespace articula::render
