#include "render/targets.hpp"

#include <algorithm>
#include <array>
#include <string>

#include "common/error.hpp"

namespace articula::render {
namespace {

constexpr int kMsaaSamples = 4;

// samples 0: single-sample storage; 1 or more: multisample storage (even of 1 sample, which a
// multisampled texture beside it needs to match).
Renderbuffer makeRenderbuffer(GLenum format, int width, int height, int samples) {
  Renderbuffer rb = Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
  if (samples > 0)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return rb;
}

// A single-sample RGBA8 texture, bilinear, clamped to its edges.
Texture makeColorTexture(int width, int height) {
  Texture texture = Texture::create();
  glBindTexture(GL_TEXTURE_2D, texture.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  return texture;
}

}  // namespace

int ShadowMap::sizeFor(const Settings& settings) {
  const int longest = std::max(settings.width, settings.height);
  return !settings.shadows ? 1 : longest >= 1600 ? 2048 : 1024;
}

ShadowMap::ShadowMap(int size) : size_(size) {
  texture_ = Texture::create();
  glBindTexture(GL_TEXTURE_2D, texture_.id());
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, size_, size_, 0, GL_DEPTH_COMPONENT,
               GL_UNSIGNED_INT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
  const float border[4] = {1, 1, 1, 1};  // outside the light's frustum: lit
  glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glBindTexture(GL_TEXTURE_2D, 0);
  framebuffer_ = Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, texture_.id(), 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  checkFramebuffer(GL_FRAMEBUFFER, "shadow map");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

GroundCache::GroundCache(int width, int height) {
  color_ = makeColorTexture(width, height);
  depth_ = makeRenderbuffer(GL_DEPTH_COMPONENT24, width, height, 0);
  framebuffer_ = Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_.id(), 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_.id());
  checkFramebuffer(GL_FRAMEBUFFER, "ground cache");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

RenderTargets::RenderTargets(int width, int height, AntiAliasing antiAliasing)
    : width_(width), height_(height), antiAliasing_(antiAliasing) {
  const int w = width, h = height;
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  if (w > maxSize || h > maxSize)
    throw EnvironmentError("GL: " + std::to_string(w) + "x" + std::to_string(h) +
                           " is larger than the largest render target, " + std::to_string(maxSize));
  // The output: single-sample RGBA8, read back once per frame.
  outputColor_ = makeRenderbuffer(GL_RGBA8, w, h, 0);
  outputFbo_ = Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, outputFbo_.id());
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                            outputColor_.id());
  switch (antiAliasing) {
    case AntiAliasing::None:  // drawn into directly
      outputDepth_ = makeRenderbuffer(GL_DEPTH_COMPONENT24, w, h, 0);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                outputDepth_.id());
      checkFramebuffer(GL_FRAMEBUFFER, "output");
      break;
    case AntiAliasing::Msaa: {
      outputDepth_ = makeRenderbuffer(GL_DEPTH_COMPONENT24, w, h, 0);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, outputDepth_.id());
      checkFramebuffer(GL_FRAMEBUFFER, "output");
      GLint maxSamples = 0, maxTextureSamples = 0;
      glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
      glGetIntegerv(GL_MAX_COLOR_TEXTURE_SAMPLES, &maxTextureSamples);
      samples_ = std::max(1, std::min({kMsaaSamples, static_cast<int>(maxSamples),
                                       static_cast<int>(maxTextureSamples)}));
      // A texture, not a renderbuffer: the composite reads its samples directly, which spares a
      // resolve blit into a texture of its own (the same bytes, ~2% of a frame on the heavy arm).
      msaaColor_ = Texture::create();
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, msaaColor_.id());
      glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples_, GL_RGBA8, w, h, GL_TRUE);
      // GL may give more samples than asked for: the composite averages as many as there are.
      glGetTexLevelParameteriv(GL_TEXTURE_2D_MULTISAMPLE, 0, GL_TEXTURE_SAMPLES, &samples_);
      glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
      msaaDepth_ = makeRenderbuffer(GL_DEPTH_COMPONENT24, w, h, samples_);
      msaaFbo_ = Framebuffer::create();
      glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo_.id());
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D_MULTISAMPLE,
                             msaaColor_.id(), 0);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                msaaDepth_.id());
      checkFramebuffer(GL_FRAMEBUFFER, "multisampled scene");
      break;
    }
    case AntiAliasing::Fxaa:
      checkFramebuffer(GL_FRAMEBUFFER, "output");
      sceneColor_ = makeColorTexture(w, h);
      sceneDepth_ = makeRenderbuffer(GL_DEPTH_COMPONENT24, w, h, 0);
      sceneFbo_ = Framebuffer::create();
      glBindFramebuffer(GL_FRAMEBUFFER, sceneFbo_.id());
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, sceneColor_.id(),
                             0);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                sceneDepth_.id());
      checkFramebuffer(GL_FRAMEBUFFER, "scene");
      break;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

GLuint RenderTargets::scene() const {
  switch (antiAliasing_) {
    case AntiAliasing::None:
      return outputFbo_.id();
    case AntiAliasing::Msaa:
      return msaaFbo_.id();
    case AntiAliasing::Fxaa:
      return sceneFbo_.id();
  }
  return outputFbo_.id();  // not reached: the switch covers every value
}

void RenderTargets::resolve(const FxaaProgram& fxaa, GLuint emptyVao) const {
  switch (antiAliasing_) {
    case AntiAliasing::None:
      break;
    case AntiAliasing::Msaa:  // composited by the renderer
      break;
    case AntiAliasing::Fxaa:
      glBindFramebuffer(GL_FRAMEBUFFER, outputFbo_.id());
      glViewport(0, 0, width_, height_);
      fxaa.use();
      glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kSceneTextureUnit));
      glBindTexture(GL_TEXTURE_2D, sceneColor_.id());
      glBindVertexArray(emptyVao);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindVertexArray(0);
      break;
  }
}

PassTargets::PassTargets(int width, int height, PassSet passes) : width_(width), height_(height) {
  framebuffer_ = Framebuffer::create();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  const auto attach = [&](Renderbuffer& rb, bool wanted, GLenum format, GLenum attachment) {
    if (!wanted) return GLenum{GL_NONE};
    rb = makeRenderbuffer(format, width, height, 0);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, rb.id());
    return attachment;
  };
  const std::array<GLenum, 3> drawBuffers = {
      attach(depth_, passes.has(Pass::Depth), GL_R32F, kDepthAttachment),
      attach(ids_, passes.has(Pass::Ids), GL_R16UI, kIdsAttachment),
      attach(normals_, passes.has(Pass::Normals), GL_RGBA16, kNormalsAttachment)};
  zBuffer_ = makeRenderbuffer(GL_DEPTH_COMPONENT24, width, height, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, zBuffer_.id());
  glDrawBuffers(static_cast<GLsizei>(drawBuffers.size()), drawBuffers.data());
  checkFramebuffer(GL_FRAMEBUFFER, "passes");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void PassTargets::bindAndClear() const {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  glViewport(0, 0, width_, height_);
  const GLfloat zero[4] = {0, 0, 0, 0};
  const GLuint none[4] = {0, 0, 0, 0};
  const GLfloat far = 1;
  // Draw buffers that are GL_NONE ignore their clear.
  glClearBufferfv(GL_COLOR, 0, zero);
  glClearBufferuiv(GL_COLOR, 1, none);
  glClearBufferfv(GL_COLOR, 2, zero);
  glClearBufferfv(GL_DEPTH, 0, &far);
}

}  // namespace articula::render
