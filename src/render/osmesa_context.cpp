#include "render/osmesa_context.hpp"

#include "render/gl.hpp"
// gl.hpp first: osmesa.h needs GL's types, and its own #include <GL/gl.h> is then skipped (glad
// defines that header's guard), so the macros it would define come from here.
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#include <GL/osmesa.h>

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

}  // namespace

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
  context_ = OSMesaCreateContextAttribs(attribs, nullptr);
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
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  forgetIfCurrent();
  OSMesaDestroyContext(context_);
}

bool OsmesaContext::isBoundToThread() const {
  return OSMesaGetCurrentContext() == context_;
}

void OsmesaContext::releaseFromThread() noexcept {
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

GlContext::ProcAddressLoader OsmesaContext::procAddressLoader() const {
  return &OSMesaGetProcAddress;
}

void OsmesaContext::bindToThread() {
  if (OSMesaMakeCurrent(context_, colorBuffer_.data(), GL_UNSIGNED_BYTE, width_, height_) ==
      GL_FALSE) {
    throw EnvironmentError("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(width_) +
                           "x" + std::to_string(height_) + " RGBA8 buffer");
  }
}

}  // namespace articula::render
