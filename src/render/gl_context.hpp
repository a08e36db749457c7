#pragma once
// The seam between the renderer and whatever gives it an OpenGL context: OSMesa today, an EGL
// surfaceless context later. The renderer names only GlContext; which implementation
// createGlContext() returns is chosen when the library is built.
#include <memory>
#include <string>

namespace articula::render {

// An off-screen OpenGL 3.3+ core-profile context. Rendering goes into framebuffer objects, never
// into a window. Create it before any GL object and destroy it after them all.
class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread (a no-op if it already is). Throws
  // EnvironmentError (prefixed with the back end, e.g. "OSMesa: ") if that fails.
  virtual void makeCurrent() = 0;
  virtual bool isCurrent() const = 0;

  virtual const std::string& glRenderer() const = 0;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15...)"
  virtual const std::string& glVersion() const = 0;   // GL_VERSION, e.g. "4.5 (Core Profile) ..."

 protected:
  GlContext() = default;
};

// Creates the build's context and makes it current on the calling thread. Throws
// EnvironmentError (prefixed with the back end) if it cannot.
std::unique_ptr<GlContext> createGlContext();

}  // namespace articula::render
