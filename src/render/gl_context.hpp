#pragma once
// The seam between the renderer and whatever gives it an OpenGL context: an EGL device (a GPU, or
// Mesa's software device), EGL surfaceless (llvmpipe with no display and no /dev/dri) or OSMesa
// (optional at build time: Mesa removed it in 25.1). The renderer names only GlContext; which back
// end createGlContext() uses is chosen at run time.
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace articula::render {

// The back ends, in the order `auto` tries them.
enum class GlBackend { EglDevice, EglSurfaceless, Osmesa };

// "egl-device", "egl-surfaceless", "osmesa": the names on the command line and in ARTICULA_GL.
std::string_view name(GlBackend backend);
// The back end with that name, or nothing (also for "auto", which is no back end).
std::optional<GlBackend> parseGlBackend(std::string_view name);
// The back ends this build has, in auto's order (OSMesa only when it was found at build time).
std::span<const GlBackend> builtGlBackends();

// What the caller asks for. An empty backend is `auto`.
struct GlRequest {
  std::optional<GlBackend> backend;
  // For egl-device only (ignored by the others): the index of the EGL device, counted among the
  // CUDA-visible GPUs when CUDA_VISIBLE_DEVICES is set and the driver maps devices to CUDA
  // (EGL_NV_device_cuda), else among all EGL devices, software ones included. Empty: the first
  // hardware device (for a back end asked for by name, the first device if none is hardware).
  std::optional<int> device;
};

// An off-screen OpenGL 3.3+ core-profile context. Rendering goes into framebuffer objects, never
// into a window. Create it before any GL object and destroy it after them all. Several may exist
// in one process, of different back ends: making one current reloads the GL entry points when the
// previous one came from another back end.
class GlContext {
 public:
  // A back end's get-proc-address (eglGetProcAddress, OSMesaGetProcAddress).
  using ProcAddress = void (*)();
  using ProcAddressLoader = ProcAddress (*)(const char* name);

  virtual ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread (a no-op if it already is). Throws
  // EnvironmentError (prefixed with the back end, e.g. "OSMesa: ") if that fails.
  void makeCurrent();
  bool isCurrent() const;

  GlBackend backend() const {
    return backend_;
  }
  // Which device the context is on, e.g. "EGL device 0 (software)"; empty where that does not
  // apply (surfaceless, OSMesa).
  virtual std::string device() const {
    return {};
  }
  const std::string& glRenderer() const {
    return renderer_;
  }  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& glVersion() const {
    return version_;
  }  // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"

 protected:
  explicit GlContext(GlBackend backend) : backend_(backend) {}

  // For the constructors of the back ends, once their context exists: makes it current, loads the
  // GL entry points and checks that it is a 3.3+ core-profile context. Throws EnvironmentError
  // (prefixed with the back end, e.g. "OSMesa: asked for an OpenGL 3.3 core-profile context, got
  // ...") if not.
  void finishCreation();
  // For the destructors of the back ends, before they destroy their context.
  void forgetIfCurrent() noexcept;

 private:
  // The back end's own make-current (throws EnvironmentError), its release of the calling
  // thread's context, whether its context is the one current, and its get-proc-address.
  virtual void bindToThread() = 0;
  virtual void releaseFromThread() noexcept = 0;
  virtual bool isBoundToThread() const = 0;
  virtual ProcAddressLoader procAddressLoader() const = 0;

  GlBackend backend_;
  std::string renderer_;
  std::string version_;
};

// Creates a context as asked for and makes it current on the calling thread.
// auto (an empty request.backend) tries egl-device (hardware devices only, unless request.device
// names one), then egl-surfaceless, then osmesa, and keeps going past one that fails; `skipped`
// (if given) receives one line per back end it passed over, e.g. "egl-device: no hardware EGL
// device (1 software device)". Throws EnvironmentError if all fail (naming every reason), or if a
// back end asked for by name fails or is not in this build (naming it and why); and, before
// trying any, under an address-space limit (ulimit -v) below 1 GiB, under which Mesa crashes
// rather than fails. Mesa overrides that crash it (MESA_GLSL_VERSION_OVERRIDE below 330,
// MESA_EXTENSION_OVERRIDE turning off an extension OpenGL 3.3 includes) fail each back end
// before Mesa is asked; a context without GLSL 3.30 or one of the entry points the renderer calls
// fails its back end.
std::unique_ptr<GlContext> createGlContext(const GlRequest& request = {},
                                           std::vector<std::string>* skipped = nullptr);

}  // namespace articula::render
