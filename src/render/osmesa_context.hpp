#pragma once
// The one place that knows about OSMesa, behind GlContext. Mesa has deprecated OSMesa; an EGL
// surfaceless context on llvmpipe is the likely replacement, another implementation of GlContext.
#include <cstdint>
#include <string>
#include <vector>

#include "render/gl_context.hpp"

struct osmesa_context;  // OSMesa's opaque context (GL/osmesa.h: OSMesaContext)

namespace articula::render {

// An off-screen OpenGL 3.3+ core-profile context (llvmpipe gives 4.5) with its own small RGBA8
// colour buffer. Rendering is meant to go into framebuffer objects; the context's own buffer only
// exists because OSMesa needs one to make a context current.
//
// The constructor creates the context and makes it current on the calling thread; it throws
// EnvironmentError ("OSMesa: ...", naming what was asked for) if that fails. Declare it before
// any GL object so that it outlives them all. Not copyable, not movable (GL objects refer to it).
// createGlContext() returns one.
class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(int width = 8, int height = 8);
  ~OsmesaContext() override;
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes this context current on the calling thread (a no-op if it already is). Throws
  // EnvironmentError if OSMesa refuses.
  void makeCurrent() override;
  bool isCurrent() const override;

  const std::string& glRenderer() const override {
    return renderer_;
  }  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& glVersion() const override {
    return version_;
  }  // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"

 private:
  osmesa_context* context_ = nullptr;
  int width_;
  int height_;
  std::vector<std::uint8_t> colorBuffer_;
  std::string renderer_;
  std::string version_;
};

}  // namespace articula::render
