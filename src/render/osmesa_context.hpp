#pragma once
// The one place that knows about OSMesa, behind GlContext. Mesa removed OSMesa in 25.1, so it is
// optional at build time (ARTICULA_WITH_OSMESA) and opened at run time, not linked: linking it
// loaded LLVM before main on every run (70-80 ms of relocations here), whichever back end was
// used, and a binary built with it would not start where it is missing. EGL surfaceless gives
// the same llvmpipe.
#include <cstdint>
#include <string>
#include <vector>

#include "render/gl_context.hpp"

struct osmesa_context;  // OSMesa's opaque context (GL/osmesa.h: OSMesaContext)

namespace articula::render {

// The functions of libOSMesa that the context uses (GL/osmesa.h has their types).
struct OsmesaLibrary {
  osmesa_context* (*createContextAttribs)(const int* attribs, osmesa_context* share) = nullptr;
  void (*destroyContext)(osmesa_context* context) = nullptr;
  unsigned char (*makeCurrent)(osmesa_context* context, void* buffer, unsigned type, int width,
                               int height) = nullptr;
  osmesa_context* (*getCurrentContext)() = nullptr;
  GlContext::ProcAddress (*getProcAddress)(const char* name) = nullptr;
};

// Opens `file` and looks up those functions; throws EnvironmentError naming the file and why. The
// contexts open the environment's ARTICULA_OSMESA_LIBRARY if set, else the build's (the CMake
// variable of that name, libOSMesa.so.8), once per process.
OsmesaLibrary openOsmesaLibrary(const std::string& file);

// An off-screen OpenGL 3.3+ core-profile context (llvmpipe gives 4.5) with its own small RGBA8
// colour buffer. Rendering is meant to go into framebuffer objects; the context's own buffer only
// exists because OSMesa needs one to make a context current.
//
// The constructor creates the context and makes it current on the calling thread; it throws
// EnvironmentError ("OSMesa: ...", naming what was asked for) if that fails. Declare it before
// any GL object so that it outlives them all. Not copyable, not movable (GL objects refer to it).
// createGlContext() returns one for the `osmesa` back end.
class OsmesaContext final : public GlContext {
 public:
  explicit OsmesaContext(int width = 8, int height = 8);
  ~OsmesaContext() override;
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;


 private:
  void bindToThread() override;
  void releaseFromThread() noexcept override;
  bool isBoundToThread() const override;
  ProcAddressLoader procAddressLoader() const override;

  osmesa_context* context_ = nullptr;
  int width_;
  int height_;
  std::vector<std::uint8_t> colorBuffer_;
};

}  // namespace articula::render
