#include "render/gl_context.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>

#include "common/error.hpp"
#include "render/gl.hpp"
#include "render/gl_backend_support.hpp"
#include "render/osmesa_context.hpp"

namespace articula::render {
namespace {

constexpr int kMajor = 3;
constexpr int kMinor = 3;
constexpr rlim_t kMinAddressSpace = rlim_t{1} << 30;  // 1 GiB, see createGlContext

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

// The extensions OpenGL 3.3 includes whose absence Mesa 22.3 does not survive: with one turned off
// by MESA_EXTENSION_OVERRIDE, eglCreateContext and OSMesaCreateContextAttribs die of SIGSEGV (most)
// or refuse the 3.3 context with no reason given (the rest). Measured one by one on both back
// ends (docs/RELIABILITY.md); turning off another extension (anisotropic filtering) is harmless.
constexpr std::array<std::string_view, 27> kCoreExtensions = {
    "GL_ARB_framebuffer_object", "GL_ARB_texture_float", "GL_ARB_texture_rg", "GL_ARB_depth_buffer_float",
    "GL_ARB_map_buffer_range", "GL_EXT_texture_array", "GL_EXT_transform_feedback", "GL_ARB_half_float_vertex",
    "GL_ARB_texture_compression_rgtc", "GL_ARB_shader_texture_lod", "GL_ARB_texture_buffer_object",
    "GL_ARB_texture_non_power_of_two", "GL_EXT_draw_buffers2", "GL_ARB_uniform_buffer_object",
    "GL_EXT_texture_sRGB", "GL_ARB_instanced_arrays", "GL_ARB_explicit_attrib_location", "GL_ARB_sync",
    "GL_ARB_texture_multisample", "GL_ARB_seamless_cube_map", "GL_ARB_occlusion_query2", "GL_ARB_timer_query",
    "GL_ARB_blend_func_extended", "GL_ARB_depth_clamp", "GL_ARB_provoking_vertex",
    "GL_ARB_fragment_coord_conventions", "GL_ARB_texture_swizzle"};

// Mesa's overrides that make it crash while it creates a context, refused before it is asked:
// a GLSL version below the 3.30 of articula's shaders, and an extension OpenGL 3.3 includes
// turned off.
void refuseCrashingOverrides(GlBackend backend) {
  const std::string prefix = std::string(errorPrefix(backend)) + ": ";
  if (const char* glsl = std::getenv("MESA_GLSL_VERSION_OVERRIDE"); glsl != nullptr && *glsl != '\0') {
    int version = 0;
    const std::string_view text(glsl);
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), version);
    if (ec == std::errc() && version < 330)
      throw EnvironmentError(prefix + "MESA_GLSL_VERSION_OVERRIDE=" + std::string(text) +
                             " is below GLSL 3.30, which articula's shaders are written in (Mesa 22.3 crashes "
                             "creating a context with it); unset it or set 330 or more");
    (void)end;
  }
  if (const char* overrides = std::getenv("MESA_EXTENSION_OVERRIDE"); overrides != nullptr) {
    const std::string_view text(overrides);
    for (std::size_t start = 0; start < text.size();) {
      const std::size_t space = std::min(text.find(' ', start), text.size());
      const std::string_view word = text.substr(start, space - start);
      start = space + 1;
      if (word.size() < 2 || word[0] != '-') continue;
      const std::string_view extension = word.substr(1);
      if (std::find(kCoreExtensions.begin(), kCoreExtensions.end(), extension) != kCoreExtensions.end())
        throw EnvironmentError(prefix + "MESA_EXTENSION_OVERRIDE=" + std::string(text) + " turns off " +
                               std::string(extension) +
                               ", which OpenGL 3.3 includes and articula needs (Mesa 22.3 crashes creating a "
                               "context without it); unset MESA_EXTENSION_OVERRIDE or take " + std::string(word) +
                               " out of it");
    }
  }
}

std::unique_ptr<GlContext> createBackend(GlBackend backend, std::optional<int> device,
                                         DeviceChoice choice) {
  refuseCrashingOverrides(backend);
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
  // What the context says it is is not all it must offer: the shading language the shaders are
  // written in, and every entry point the renderer calls (glad leaves a missing one null, and a
  // call through it is a crash, not an error).
  const std::string glsl = glString(GL_SHADING_LANGUAGE_VERSION);
  int glslMajor = 0, glslMinor = 0;
  if (std::sscanf(glsl.c_str(), "%d.%d", &glslMajor, &glslMinor) != 2 || glslMajor * 100 + glslMinor < 330)
    throw EnvironmentError(std::string(errorPrefix(backend_)) + ": the context's GLSL version is '" + glsl +
                           "', below the 3.30 articula's shaders are written in (from '" + renderer_ + "')");
  // The renderer's calls (src/render/*.cpp), as glad names their pointers.
#define ARTICULA_ENTRY(name) std::pair<const char*, const void*>{#name, reinterpret_cast<const void*>(glad_##name)}
  const std::pair<const char*, const void*> entryPoints[] = {
      ARTICULA_ENTRY(glActiveTexture),
      ARTICULA_ENTRY(glAttachShader),
      ARTICULA_ENTRY(glBindBuffer),
      ARTICULA_ENTRY(glBindFramebuffer),
      ARTICULA_ENTRY(glBindRenderbuffer),
      ARTICULA_ENTRY(glBindTexture),
      ARTICULA_ENTRY(glBindVertexArray),
      ARTICULA_ENTRY(glBlendFunc),
      ARTICULA_ENTRY(glBlitFramebuffer),
      ARTICULA_ENTRY(glBufferData),
      ARTICULA_ENTRY(glCheckFramebufferStatus),
      ARTICULA_ENTRY(glClear),
      ARTICULA_ENTRY(glClearBufferfv),
      ARTICULA_ENTRY(glClearBufferuiv),
      ARTICULA_ENTRY(glClearColor),
      ARTICULA_ENTRY(glCompileShader),
      ARTICULA_ENTRY(glCreateProgram),
      ARTICULA_ENTRY(glCreateShader),
      ARTICULA_ENTRY(glCullFace),
      ARTICULA_ENTRY(glDeleteBuffers),
      ARTICULA_ENTRY(glDeleteFramebuffers),
      ARTICULA_ENTRY(glDeleteProgram),
      ARTICULA_ENTRY(glDeleteRenderbuffers),
      ARTICULA_ENTRY(glDeleteShader),
      ARTICULA_ENTRY(glDeleteTextures),
      ARTICULA_ENTRY(glDeleteVertexArrays),
      ARTICULA_ENTRY(glDepthFunc),
      ARTICULA_ENTRY(glDepthMask),
      ARTICULA_ENTRY(glDetachShader),
      ARTICULA_ENTRY(glDisable),
      ARTICULA_ENTRY(glDrawArrays),
      ARTICULA_ENTRY(glDrawBuffer),
      ARTICULA_ENTRY(glDrawBuffers),
      ARTICULA_ENTRY(glDrawElements),
      ARTICULA_ENTRY(glEnable),
      ARTICULA_ENTRY(glEnableVertexAttribArray),
      ARTICULA_ENTRY(glFramebufferRenderbuffer),
      ARTICULA_ENTRY(glFramebufferTexture2D),
      ARTICULA_ENTRY(glFrontFace),
      ARTICULA_ENTRY(glGenerateMipmap),
      ARTICULA_ENTRY(glGenBuffers),
      ARTICULA_ENTRY(glGenFramebuffers),
      ARTICULA_ENTRY(glGenRenderbuffers),
      ARTICULA_ENTRY(glGenTextures),
      ARTICULA_ENTRY(glGenVertexArrays),
      ARTICULA_ENTRY(glGetProgramInfoLog),
      ARTICULA_ENTRY(glGetShaderInfoLog),
      ARTICULA_ENTRY(glGetError),
      ARTICULA_ENTRY(glGetFloatv),
      ARTICULA_ENTRY(glGetIntegerv),
      ARTICULA_ENTRY(glGetProgramiv),
      ARTICULA_ENTRY(glGetShaderiv),
      ARTICULA_ENTRY(glGetString),
      ARTICULA_ENTRY(glGetStringi),
      ARTICULA_ENTRY(glGetTexLevelParameteriv),
      ARTICULA_ENTRY(glGetUniformLocation),
      ARTICULA_ENTRY(glLinkProgram),
      ARTICULA_ENTRY(glPixelStorei),
      ARTICULA_ENTRY(glPolygonOffset),
      ARTICULA_ENTRY(glReadBuffer),
      ARTICULA_ENTRY(glReadPixels),
      ARTICULA_ENTRY(glRenderbufferStorage),
      ARTICULA_ENTRY(glRenderbufferStorageMultisample),
      ARTICULA_ENTRY(glScissor),
      ARTICULA_ENTRY(glShaderSource),
      ARTICULA_ENTRY(glTexImage2D),
      ARTICULA_ENTRY(glTexImage2DMultisample),
      ARTICULA_ENTRY(glTexParameterf),
      ARTICULA_ENTRY(glTexParameterfv),
      ARTICULA_ENTRY(glTexParameteri),
      ARTICULA_ENTRY(glUniform1f),
      ARTICULA_ENTRY(glUniform1i),
      ARTICULA_ENTRY(glUniform1ui),
      ARTICULA_ENTRY(glUniform2f),
      ARTICULA_ENTRY(glUniform3f),
      ARTICULA_ENTRY(glUniformMatrix3fv),
      ARTICULA_ENTRY(glUniformMatrix4fv),
      ARTICULA_ENTRY(glUseProgram),
      ARTICULA_ENTRY(glVertexAttribPointer),
      ARTICULA_ENTRY(glViewport)};
#undef ARTICULA_ENTRY
  for (const auto& [entry, pointer] : entryPoints)
    if (pointer == nullptr)
      throw EnvironmentError(std::string(errorPrefix(backend_)) + ": the context has no " + entry +
                             ", which OpenGL 3.3 includes and the renderer calls (from '" + renderer_ + "')");
}

std::unique_ptr<GlContext> createGlContext(const GlRequest& request,
                                           std::vector<std::string>* skipped) {
  // Under an address-space limit (ulimit -v) llvmpipe dies of SIGSEGV when one of its allocations
  // fails, at context creation or in the middle of a frame, instead of reporting it: measured on
  // Mesa 22.3 with 2 rasteriser threads, caps of 250, 400 and 550 MiB crashed and 700 MiB and
  // more rendered the UR5 at 1280x720. Below kMinAddressSpace no context is asked for.
  rlimit limit{};
  if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && limit.rlim_cur < kMinAddressSpace)
    throw EnvironmentError("GL: the address space is limited to " + std::to_string(limit.rlim_cur >> 20) +
                           " MiB (ulimit -v), less than the " + std::to_string(kMinAddressSpace >> 20) +
                           " MiB a GL context needs here: Mesa's software rasteriser crashes when an "
                           "allocation fails; raise the limit or remove it");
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
