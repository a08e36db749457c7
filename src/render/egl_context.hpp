#pragma once
// The EGL back ends behind GlContext: a context on an EGL device (EGL_EXT_platform_device: a GPU,
// or Mesa's software device) or on Mesa's surfaceless platform (EGL_MESA_platform_surfaceless:
// llvmpipe with no display and no /dev/dri). Both need no window system and no surface: the
// renderer draws into framebuffer objects. EGL comes from GLVND's libEGL, which loads the vendor
// (Mesa, NVIDIA) at run time.
#include <optional>
#include <string>

#include "render/gl_backend_support.hpp"
#include "render/gl_context.hpp"

namespace articula::render {

// An OpenGL 3.3+ core-profile context without a surface. The factories create it and make it
// current on the calling thread; they throw EnvironmentError ("EGL device: ..." or "EGL
// surfaceless: ...", naming what was asked for and the EGL error by name) if they cannot. Not
// copyable, not movable (GL objects refer to it).
class EglContext final : public GlContext {
 public:
  // The EGL device with that index (see GlRequest::device for how it is counted, and which device
  // an empty index takes).
  static std::unique_ptr<EglContext> onDevice(std::optional<int> index, DeviceChoice choice);
  static std::unique_ptr<EglContext> surfaceless();

  ~EglContext() override;
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  std::string device() const override {
    return device_;
  }  // e.g. "EGL device 0 (software)"; empty for surfaceless

 private:
  // EGLDisplay and EGLContext are pointers; EGL's headers stay in the source.
  EglContext(GlBackend backend, void* display, std::string device);

  void bindToThread() override;
  void releaseFromThread() noexcept override;
  bool isBoundToThread() const override;
  ProcAddressLoader procAddressLoader() const override;

  void* display_;
  void* context_ = nullptr;
  std::string device_;
};

}  // namespace articula::render
