#include "render/egl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <mutex>
#include <string_view>
#include <utility>
#include <vector>

#include "common/error.hpp"

namespace articula::render {
namespace {

constexpr EGLint kMajor = 3;
constexpr EGLint kMinor = 3;

std::string eglErrorName(EGLint code) {
  switch (code) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
    case EGL_BAD_DEVICE_EXT: return "EGL_BAD_DEVICE_EXT";
    default: {
      char hex[32];
      std::snprintf(hex, sizeof hex, "EGL error 0x%04x", static_cast<unsigned>(code));
      return hex;
    }
  }
}

std::string lastEglError() {
  return eglErrorName(eglGetError());
}

// Whether the space-separated extension list has `extension` as one of its words.
bool hasExtension(const char* list, std::string_view extension) {
  if (list == nullptr) return false;
  std::string_view rest(list);
  while (!rest.empty()) {
    const std::size_t end = std::min(rest.find(' '), rest.size());
    if (rest.substr(0, end) == extension) return true;
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
  return false;
}

template <typename Function>
Function eglProc(const char* name) {
  return reinterpret_cast<Function>(eglGetProcAddress(name));
}

// Throws unless EGL's client extensions have every one of `needed`; an empty list means GLVND's
// libEGL found no vendor library at all.
void requireClientExtensions(std::string_view prefix, std::initializer_list<std::string_view> needed) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  std::string missing;
  for (const std::string_view extension : needed)
    if (!hasExtension(client, extension))
      missing += (missing.empty() ? "" : ", ") + std::string(extension);
  if (missing.empty()) return;
  if (client == nullptr || *client == '\0')
    throw EnvironmentError(std::string(prefix) + ": libEGL has no EGL driver, so no " + missing +
                           " (GLVND finds drivers in /usr/share/glvnd/egl_vendor.d; Debian: "
                           "libegl-mesa0, or NVIDIA's driver)");
  throw EnvironmentError(std::string(prefix) + ": the EGL driver lacks " + missing);
}

// eglGetPlatformDisplay gives the same display for the same device. A display, once initialised,
// stays so until the process ends, never eglTerminate'd: that would unload Mesa's driver
// (swrast_dri.so), whose few hundred bytes of never-freed state would then leak from an unmapped
// library that no sanitizer suppression can name, and the next context on that display would pay
// the driver's start-up again.
std::mutex displayMutex;
std::set<EGLDisplay> initialisedDisplays;

void initializeDisplay(EGLDisplay display, std::string_view prefix, const std::string& what) {
  if (display == EGL_NO_DISPLAY)
    throw EnvironmentError(std::string(prefix) + ": eglGetPlatformDisplayEXT failed for " + what +
                           " (" + lastEglError() + ")");
  const std::lock_guard lock(displayMutex);
  if (initialisedDisplays.contains(display)) return;
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) == EGL_FALSE) {
    const std::string error = lastEglError();
    const std::string environment = mesaEnvironment();
    throw EnvironmentError(std::string(prefix) + ": eglInitialize failed for " + what + " (" +
                           error + ")" +
                           (environment.empty()
                                ? std::string()
                                : "; Mesa's environment has " + environment + ", which may forbid it"));
  }
  initialisedDisplays.insert(display);
}

// An OpenGL 3.3 core context on an initialised display, without a config where the display allows
// (Mesa's device and surfaceless displays have no configs at all).
EGLContext createContext(EGLDisplay display, std::string_view prefix, const std::string& what) {
  const std::string where = " on " + what;
  if (eglBindAPI(EGL_OPENGL_API) == EGL_FALSE)
    throw EnvironmentError(std::string(prefix) + ": eglBindAPI(EGL_OPENGL_API) failed" + where +
                           " (" + lastEglError() + "): the driver has no desktop OpenGL");
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context"))
    throw EnvironmentError(std::string(prefix) + ": the EGL driver lacks EGL_KHR_surfaceless_context" +
                           where + ", which drawing without a surface needs");
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
    const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
    EGLint count = 0;
    if (eglChooseConfig(display, wanted, &config, 1, &count) == EGL_FALSE || count == 0)
      throw EnvironmentError(std::string(prefix) + ": no OpenGL EGL config" + where +
                             " and no EGL_KHR_no_config_context");
  }
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION,
                               kMajor,
                               EGL_CONTEXT_MINOR_VERSION,
                               kMinor,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
  const EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) {
    const std::string error = lastEglError();
    const std::string environment = mesaEnvironment();
    throw EnvironmentError(std::string(prefix) + ": eglCreateContext failed for an OpenGL " +
                           std::to_string(kMajor) + "." + std::to_string(kMinor) +
                           " core-profile context" + where + " (" + error + ")" +
                           (environment.empty()
                                ? std::string()
                                : "; Mesa's environment has " + environment + ", which may forbid it"));
  }
  return context;
}

struct Device {
  EGLDeviceEXT handle = nullptr;
  int index = 0;  // in EGL's enumeration
  bool software = false;
  std::optional<EGLAttrib> cudaDevice;  // EGL_NV_device_cuda's ordinal
  std::string file;                     // DRM render node or card, if any

  std::string description() const {
    std::string detail = software ? "software" : "hardware";
    if (cudaDevice) detail += ", CUDA device " + std::to_string(*cudaDevice);
    if (!file.empty()) detail += ", " + file;
    return "EGL device " + std::to_string(index) + " (" + detail + ")";
  }
};

std::vector<Device> queryDevices() {
  constexpr std::string_view prefix = "EGL device";
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  requireClientExtensions(prefix, {hasExtension(client, "EGL_EXT_device_base")
                                       ? "EGL_EXT_device_base"
                                       : "EGL_EXT_device_enumeration",
                                   "EGL_EXT_platform_device", "EGL_EXT_platform_base"});
  const auto queryDevicesExt = eglProc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  const auto queryString = eglProc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  const auto queryAttribute = eglProc<PFNEGLQUERYDEVICEATTRIBEXTPROC>("eglQueryDeviceAttribEXT");
  EGLint count = 0;
  if (queryDevicesExt == nullptr || queryDevicesExt(0, nullptr, &count) == EGL_FALSE)
    throw EnvironmentError("EGL device: eglQueryDevicesEXT failed (" + lastEglError() + ")");
  std::vector<EGLDeviceEXT> handles(static_cast<std::size_t>(count));
  if (count > 0 && queryDevicesExt(count, handles.data(), &count) == EGL_FALSE)
    throw EnvironmentError("EGL device: eglQueryDevicesEXT failed (" + lastEglError() + ")");
  std::vector<Device> devices;
  for (int i = 0; i < count; ++i) {
    Device d;
    d.handle = handles[static_cast<std::size_t>(i)];
    d.index = i;
    const char* extensions = queryString != nullptr ? queryString(d.handle, EGL_EXTENSIONS) : nullptr;
    d.software = hasExtension(extensions, "EGL_MESA_device_software");
    EGLAttrib cuda = 0;
    if (hasExtension(extensions, "EGL_NV_device_cuda") && queryAttribute != nullptr &&
        queryAttribute(d.handle, EGL_CUDA_DEVICE_NV, &cuda) == EGL_TRUE)
      d.cudaDevice = cuda;
    for (const EGLint fileName : {EGL_DRM_RENDER_NODE_FILE_EXT, EGL_DRM_DEVICE_FILE_EXT}) {
      const char* file = nullptr;
      if (fileName == EGL_DRM_RENDER_NODE_FILE_EXT
              ? hasExtension(extensions, "EGL_EXT_device_drm_render_node")
              : hasExtension(extensions, "EGL_EXT_device_drm"))
        file = queryString(d.handle, fileName);
      if (file != nullptr && d.file.empty()) d.file = file;
    }
    eglGetError();  // a device without a file leaves an error that is no one's
    devices.push_back(std::move(d));
  }
  return devices;
}

// CUDA_VISIBLE_DEVICES as CUDA reads it: the leading integers (an entry that is not one, such as
// a GPU UUID, ends the list). Empty when the variable is not set.
std::optional<std::vector<long>> cudaVisibleDevices() {
  const char* value = std::getenv("CUDA_VISIBLE_DEVICES");
  if (value == nullptr) return std::nullopt;
  std::vector<long> ids;
  std::string_view rest(value);
  while (!rest.empty()) {
    const std::size_t end = std::min(rest.find(','), rest.size());
    const std::string entry(rest.substr(0, end));
    char* parsed = nullptr;
    const long id = std::strtol(entry.c_str(), &parsed, 10);
    if (entry.empty() || *parsed != '\0' || id < 0) break;
    ids.push_back(id);
    rest.remove_prefix(std::min(end + 1, rest.size()));
  }
  return ids;
}

// The devices an index counts, in order. With CUDA_VISIBLE_DEVICES set and an NVIDIA driver that
// maps EGL devices to CUDA (EGL_NV_device_cuda), the CUDA-visible GPUs in CUDA's order, as on a
// Slurm node: EGL enumerates every GPU in its own order, whatever CUDA_VISIBLE_DEVICES says. The
// driver reports the ordinal in the process's CUDA numbering (devices hidden by the variable give
// none); should it report all GPUs with physical ordinals instead, the variable's list picks them.
// Otherwise every EGL device in EGL's order.
std::vector<const Device*> countedDevices(const std::vector<Device>& devices, std::string& basis) {
  std::vector<const Device*> cuda;
  for (const Device& d : devices)
    if (d.cudaDevice) cuda.push_back(&d);
  const std::optional<std::vector<long>> visible = cudaVisibleDevices();
  std::vector<const Device*> counted;
  if (visible && !cuda.empty()) {
    std::sort(cuda.begin(), cuda.end(),
              [](const Device* a, const Device* b) { return *a->cudaDevice < *b->cudaDevice; });
    basis = "CUDA-visible GPU (CUDA_VISIBLE_DEVICES=" + std::string(std::getenv("CUDA_VISIBLE_DEVICES")) + ")";
    if (cuda.size() > visible->size()) {
      for (const long id : *visible)
        for (const Device* d : cuda)
          if (*d->cudaDevice == id) counted.push_back(d);
      return counted;
    }
    return cuda;
  }
  basis = "EGL device";
  for (const Device& d : devices) counted.push_back(&d);
  return counted;
}

std::string countOf(std::size_t n, const std::string& what) {
  return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
}

}  // namespace

EglContext::EglContext(GlBackend backend, void* display, std::string device)
    : GlContext(backend), display_(display), device_(std::move(device)) {
  const std::string_view prefix = errorPrefix(backend);
  const std::string what = device_.empty() ? "Mesa's surfaceless platform" : device_;
  initializeDisplay(display_, prefix, what);
  try {
    context_ = createContext(display_, prefix, what);
    finishCreation();
  } catch (...) {
    forgetIfCurrent();
    if (context_ != nullptr) eglDestroyContext(display_, context_);
    throw;
  }
}

EglContext::~EglContext() {
  forgetIfCurrent();
  eglDestroyContext(display_, context_);
}

std::unique_ptr<EglContext> EglContext::surfaceless() {
  requireClientExtensions("EGL surfaceless", {"EGL_MESA_platform_surfaceless", "EGL_EXT_platform_base"});
  const auto getPlatformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  return std::unique_ptr<EglContext>(new EglContext(GlBackend::EglSurfaceless, display, {}));
}

std::unique_ptr<EglContext> EglContext::onDevice(std::optional<int> index, DeviceChoice choice) {
  const std::vector<Device> devices = queryDevices();
  std::string basis;
  const std::vector<const Device*> counted = countedDevices(devices, basis);
  const Device* chosen = nullptr;
  if (index) {
    if (*index < 0 || static_cast<std::size_t>(*index) >= counted.size())
      throw EnvironmentError(
          "EGL device: device " + std::to_string(*index) + " was asked for, but there " +
          (counted.size() == 1 ? "is " : "are ") + countOf(counted.size(), basis) +
          (counted.empty() ? std::string()
                           : counted.size() == 1 ? " (index 0)"
                                                 : " (indices 0 to " + std::to_string(counted.size() - 1) + ")"));
    chosen = counted[static_cast<std::size_t>(*index)];
  } else {
    const auto hardware = std::find_if(counted.begin(), counted.end(),
                                       [](const Device* d) { return !d->software; });
    if (hardware != counted.end())
      chosen = *hardware;
    else if (choice == DeviceChoice::AnyDevice && !counted.empty())
      chosen = counted.front();
    else if (counted.empty())
      throw EnvironmentError("EGL device: no " + basis + " found");
    else
      throw EnvironmentError("EGL device: no hardware EGL device (" +
                             countOf(counted.size(), "software device") + ")");
  }
  const auto getPlatformDisplay = eglProc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, chosen->handle, nullptr);
  return std::unique_ptr<EglContext>(new EglContext(GlBackend::EglDevice, display, chosen->description()));
}

void EglContext::bindToThread() {
  if (eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_) == EGL_FALSE)
    throw EnvironmentError(std::string(errorPrefix(backend())) + ": eglMakeCurrent failed" +
                           (device_.empty() ? std::string() : " on " + device_) + " (" +
                           lastEglError() + ")");
}

void EglContext::releaseFromThread() noexcept {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

bool EglContext::isBoundToThread() const {
  return eglGetCurrentContext() == context_;
}

GlContext::ProcAddressLoader EglContext::procAddressLoader() const {
  return &eglGetProcAddress;
}

std::unique_ptr<GlContext> createEglDeviceContext(std::optional<int> device, DeviceChoice choice) {
  return EglContext::onDevice(device, choice);
}

std::unique_ptr<GlContext> createEglSurfacelessContext() {
  return EglContext::surfaceless();
}

}  // namespace articula::render
