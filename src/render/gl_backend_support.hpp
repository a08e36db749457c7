#pragma once
// What the back ends behind GlContext share and what createGlContext() needs from them; only
// render's context sources include this.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "render/gl_context.hpp"

namespace articula::render {

// The subsystem prefix of a back end's errors: "EGL device", "EGL surfaceless", "OSMesa".
std::string_view errorPrefix(GlBackend backend);

// The variables by which Mesa's environment decides what it can create, "NAME=value, ...", for
// the message when a context cannot be created; empty if none is set.
std::string mesaEnvironment();

// Whether egl-device without an index may take a software device (Mesa's llvmpipe device).
enum class DeviceChoice { HardwareOnly, AnyDevice };

// The EGL back ends (egl_context.cpp); they throw EnvironmentError ("EGL device: ...", "EGL
// surfaceless: ...") naming what was asked for and why it failed.
std::unique_ptr<GlContext> createEglDeviceContext(std::optional<int> device, DeviceChoice choice);
std::unique_ptr<GlContext> createEglSurfacelessContext();

}  // namespace articula::render
