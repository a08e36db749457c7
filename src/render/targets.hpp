#pragma once
// Where the passes draw: the key light's shadow map, the scene target for the chosen
// anti-aliasing (a 4x multisampled texture and depth for the figure alone, a texture for FXAA, or
// the output itself), the single-sample output that is read back, the FXAA pass from the one into
// the other, and the single-sample targets of depth, ids and normals.
#include "render/gl.hpp"
#include "render/gl_objects.hpp"
#include "render/passes.hpp"
#include "render/programs.hpp"
#include "render/renderer.hpp"

namespace articula::render {

// The texture unit from which the FXAA resolve samples the scene, and the MSAA composite the
// figure layer.
constexpr int kSceneTextureUnit = 0;

// A square depth texture sampled with depth comparison (outside it: lit), and its framebuffer.
class ShadowMap {
 public:
  ShadowMap() = default;
  // Throws EnvironmentError ("GL: framebuffer 'shadow map' is incomplete ...").
  explicit ShadowMap(int size);

  // Big enough that a shadow texel stays under about one output pixel for a figure filling the
  // view, modest enough that the depth pass stays cheap; 1 when shadows are off (the sampler
  // still needs a complete texture).
  static int sizeFor(const Settings& settings);

  int size() const { return size_; }
  GLuint texture() const { return texture_.id(); }
  GLuint framebuffer() const { return framebuffer_.id(); }

 private:
  Texture texture_;
  Framebuffer framebuffer_;
  int size_ = 1;
};

// The colour targets of one width x height image.
class RenderTargets {
 public:
  RenderTargets() = default;
  // Throws EnvironmentError ("GL: WxH is larger than the largest render target, N", or
  // "GL: framebuffer '...' is incomplete ...").
  RenderTargets(int width, int height, AntiAliasing antiAliasing);

  // The framebuffer the figure is drawn into (with depth): with MSAA the multisampled figure
  // layer, otherwise the one the whole scene is drawn into.
  GLuint scene() const;
  // With MSAA only the figure is multisampled: the ground and the background need no more than
  // one sample (their edges are the figure's, the grid is anti-aliased in its shader), so they
  // are drawn into the single-sample output (with a depth buffer of its own), and the figure
  // layer is composited over them, its samples averaged as they are read (composite.frag).
  bool layered() const { return antiAliasing_ == AntiAliasing::Msaa; }
  // The framebuffer the ground and background are drawn into (with depth).
  GLuint ground() const { return layered() ? outputFbo_.id() : scene(); }
  // With MSAA: the figure layer, a multisampled RGBA8 texture (premultiplied), and its samples
  // per pixel.
  GLuint figureSamplesTexture() const { return msaaColor_.id(); }
  int figureSamples() const { return samples_; }
  // Makes the output hold the final image: the FXAA pass drawn with `fxaa` over `emptyVao` (the
  // full-screen triangle makes its vertices from gl_VertexID); nothing otherwise.
  void resolve(const FxaaProgram& fxaa, GLuint emptyVao) const;
  // The single-sample RGBA8 framebuffer that holds the final image.
  GLuint output() const { return outputFbo_.id(); }

 private:
  int width_ = 0, height_ = 0;
  AntiAliasing antiAliasing_ = AntiAliasing::None;
  int samples_ = 1;
  Renderbuffer msaaDepth_, outputColor_, outputDepth_, sceneDepth_;
  Texture sceneColor_, msaaColor_;
  Framebuffer msaaFbo_, sceneFbo_, outputFbo_;
};

// A single-sample RGBA8 texture and a depth buffer to draw into it: what the ground and background
// looked like, kept while the camera stays put (renderer.cpp, layeredGround), copied from by a
// blit.
class GroundCache {
 public:
  GroundCache() = default;
  // Throws EnvironmentError ("GL: framebuffer 'ground cache' is incomplete ...").
  GroundCache(int width, int height);

  explicit operator bool() const { return static_cast<bool>(framebuffer_); }
  GLuint framebuffer() const { return framebuffer_.id(); }
  GLuint texture() const { return color_.id(); }

 private:
  Texture color_;
  Renderbuffer depth_;
  Framebuffer framebuffer_;
};

// The targets of the depth, ids and normals pass: single-sample renderbuffers, one colour
// attachment per pass (depth R32F at attachment 0, ids R16UI at 1, normals RGBA16 at 2, the
// passes not asked for absent and their draw buffers GL_NONE) and a depth buffer of their own.
class PassTargets {
 public:
  static constexpr GLenum kDepthAttachment = GL_COLOR_ATTACHMENT0, kIdsAttachment = GL_COLOR_ATTACHMENT1,
                          kNormalsAttachment = GL_COLOR_ATTACHMENT2;

  PassTargets() = default;
  // Throws EnvironmentError ("GL: framebuffer 'passes' is incomplete ...").
  PassTargets(int width, int height, PassSet passes);

  explicit operator bool() const { return static_cast<bool>(framebuffer_); }
  GLuint framebuffer() const { return framebuffer_.id(); }
  // Binds the framebuffer for drawing and clears every target to 0 (depth buffer to 1).
  void bindAndClear() const;

 private:
  int width_ = 0, height_ = 0;
  Renderbuffer depth_, ids_, normals_, zBuffer_;
  Framebuffer framebuffer_;
};

}  // namespace articula::render
