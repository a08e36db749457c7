#include "render/osmesa_context.hpp"

#include "render/gl.hpp"
// gl.hpp first: osmesa.h needs GL's types.
#include <GL/osmesa.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <string_view>

#include "common/error.hpp"

namespace articula::render {
namespace {

constexpr int kMajor = 3;
constexpr int kMinor = 3;
constexpr int kDepthBits = 24;

// The variables by which Mesa's environment decides what OSMesa can create, "NAME=value, ...",
// for the message when it creates nothing.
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

std::string glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s != nullptr ? std::string(reinterpret_cast<const char*>(s)) : std::string();
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width),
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
    makeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
  renderer_ = glString(GL_RENDERER);
  version_ = glString(GL_VERSION);
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < kMajor * 10 + kMinor) {
    OSMesaDestroyContext(context_);
    throw EnvironmentError("OSMesa: asked for an OpenGL 3.3 core-profile context, got '" +
                           version_ + "' from '" + renderer_ + "'");
  }
}

OsmesaContext::~OsmesaContext() {
  OSMesaDestroyContext(context_);
}

bool OsmesaContext::isCurrent() const {
  return OSMesaGetCurrentContext() == context_;
}

void OsmesaContext::makeCurrent() {
  if (isCurrent()) return;
  if (OSMesaMakeCurrent(context_, colorBuffer_.data(), GL_UNSIGNED_BYTE, width_, height_) ==
      GL_FALSE) {
    throw EnvironmentError("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(width_) +
                           "x" + std::to_string(height_) + " RGBA8 buffer");
  }
}

std::unique_ptr<GlContext> createGlContext() {
  return std::make_unique<OsmesaContext>();
}

}  // namespace articula::render
