#pragma once
// One class per shader program: it compiles its variant from shaders/, looks its uniforms up once,
// and offers a typed setter per input. A setter changes the program in use, so call use() first
// (GL 3.3 has no glProgramUniform). A default-constructed program is one this renderer's settings
// did not need: it is false, and none of its members may be called.
#include <Eigen/Core>
#include <string_view>

#include "geometry/frame_setup.hpp"
#include "render/gl.hpp"
#include "render/gl_objects.hpp"

namespace articula::render {

// What every program shares: the GL program and the lookup of its uniforms.
class ShaderProgram {
 public:
  explicit operator bool() const { return static_cast<bool>(program_); }
  void use() const;  // glUseProgram

 protected:
  ShaderProgram() = default;
  // Compiles "#version", `defines`, common.glsl, (lighting.glsl if `lit`,) then each stage's file.
  // Throws EnvironmentError ("GL: cannot compile shader ..." / "GL: cannot link program ...").
  ShaderProgram(std::string_view name, std::string_view vertex, std::string_view fragment, bool lit,
                std::string_view defines);
  GLuint id() const { return program_.id(); }
  GLint location(const char* uniform) const;

 private:
  Program program_;
};

// The light's colours (linear RGB radiances) that lighting.glsl adds up.
struct LightRadiances {
  Eigen::Vector3f key = Eigen::Vector3f::Ones();
  Eigen::Vector3f fill = Eigen::Vector3f::Zero();
  Eigen::Vector3f skyAmbient = Eigen::Vector3f::Zero();
  Eigen::Vector3f groundAmbient = Eigen::Vector3f::Zero();
};

// The uniforms of lighting.glsl, part of every program that lights a surface.
class LightingUniforms {
 public:
  LightingUniforms() = default;
  explicit LightingUniforms(GLuint program);

  void setRadiances(const LightRadiances& radiances) const;
  // The frame's lights, camera and shadow-map lookup (a square map of shadowMapSize texels).
  void setFrame(const geometry::FrameSetup& frame, int shadowMapSize) const;
  void setShadowMapUnit(int textureUnit) const;

 private:
  GLint keyDirection_ = -1, keyRadiance_ = -1, fillDirection_ = -1, fillRadiance_ = -1,
        skyAmbient_ = -1, groundAmbient_ = -1, cameraPosition_ = -1, viewDirection_ = -1,
        orthographic_ = -1, shadowMap_ = -1, shadowMatrix_ = -1, shadowNormalOffset_ = -1,
        shadowTexel_ = -1;
};

// What a MeshProgram variant adds.
struct MeshProgramOptions {
  bool material = false;  // the inputs of textures, vertex colours and glTF factors
  // Depth tested after the shader, not before: faster on llvmpipe under multisampling, where only
  // then are the pixel groups that no sample covers left unshaded (mesh.frag). Needs
  // GL_ARB_shader_storage_buffer_object (MeshProgram::supportsLateDepthTest).
  bool lateDepthTest = false;
};

// mesh.vert + mesh.frag: lit meshes (the figure), or unlit ones (the axis triads). With material
// (lit only), the variant for parts with a texture, vertex colours or glTF factors.
class MeshProgram : public ShaderProgram {
 public:
  enum class Shading { Lit, LitWithShadows, Unlit };
  using Options = MeshProgramOptions;
  MeshProgram() = default;
  MeshProgram(std::string_view name, Shading shading, Options options = {});
  // Whether the current context can build the lateDepthTest variant.
  static bool supportsLateDepthTest();

  const LightingUniforms& lighting() const { return lighting_; }
  void setViewProjection(const Eigen::Matrix4d& worldToClip) const;
  void setModel(const Eigen::Matrix4d& X_WM) const;
  void setNormalMatrix(const Eigen::Matrix3d& normal_WM) const;  // inverse transpose of X_WM's
  void setBaseColor(const Eigen::Vector3f& linearRgb) const;
  // The material variant's: the texture unit of the base-colour texture, and the Blinn-Phong
  // exponent and metallic factor of lighting.glsl's shadeMetal.
  void setBaseColorTextureUnit(int textureUnit) const;
  void setSurface(float shininess, float metallic) const;

 private:
  LightingUniforms lighting_;
  GLint model_ = -1, normalMatrix_ = -1, viewProjection_ = -1, baseColor_ = -1, baseColorTexture_ = -1,
        shininess_ = -1, metallic_ = -1;
};

// passes.vert + passes.frag: depth, ids and normals of the figure, into three targets at once.
class PassesProgram : public ShaderProgram {
 public:
  PassesProgram() = default;
  explicit PassesProgram(std::string_view name);

  void setView(const Eigen::Matrix4d& worldToEye, const Eigen::Matrix4d& worldToClip) const;
  void setModel(const Eigen::Matrix4d& X_WM) const;
  void setNormalMatrix(const Eigen::Matrix3d& normal_WM) const;  // inverse transpose of X_WM's
  void setId(unsigned id) const;

 private:
  GLint model_ = -1, normalMatrix_ = -1, viewProjection_ = -1, view_ = -1, id_ = -1;
};

// ground.vert + ground.frag: a rectangle of the ground with its grid, fading into the background.
class GroundProgram : public ShaderProgram {
 public:
  GroundProgram() = default;
  GroundProgram(std::string_view name, bool shadows, bool transparentBackground);

  const LightingUniforms& lighting() const { return lighting_; }
  // The background it fades into (sRGB) over a viewport of the given size in pixels.
  void setBackground(const Eigen::Vector3f& bottom, const Eigen::Vector3f& top, int width,
                     int height) const;
  // The camera, the lights and everything about the ground that the frame decides.
  void setFrame(const geometry::FrameSetup& frame, int shadowMapSize) const;
  // The rectangle to draw: corner + [0,1] edgeA + [0,1] edgeB, world metres.
  void setRectangle(const Eigen::Vector3d& corner, const Eigen::Vector3d& edgeA,
                    const Eigen::Vector3d& edgeB) const;

 private:
  LightingUniforms lighting_;
  GLint ground_ = -1, corner_ = -1, edgeA_ = -1, edgeB_ = -1, viewProjection_ = -1, lit_ = -1,
        shadowed_ = -1, lineLit_ = -1, lineShadowed_ = -1, gridStep_ = -1, gridFade_ = -1,
        groundFade_ = -1, backgroundBottom_ = -1, backgroundTop_ = -1, viewportSize_ = -1;
};

// shadow.vert + shadow.frag: depth only, from the key light.
class ShadowProgram : public ShaderProgram {
 public:
  ShadowProgram() = default;
  explicit ShadowProgram(std::string_view name);

  void setLightModelViewProjection(const Eigen::Matrix4d& modelToLightClip) const;

 private:
  GLint lightModelViewProjection_ = -1;
};

// fullscreen.vert + background.frag: the vertical gradient behind everything.
class BackgroundProgram : public ShaderProgram {
 public:
  BackgroundProgram() = default;
  explicit BackgroundProgram(std::string_view name);

  void setColors(const Eigen::Vector3f& bottom, const Eigen::Vector3f& top) const;  // sRGB

 private:
  GLint bottom_ = -1, top_ = -1;
};

// fullscreen.vert + composite.frag: the multisampled figure layer, premultiplied, its samples
// averaged, over the ground and background (the caller sets the blend and the scissor).
class CompositeProgram : public ShaderProgram {
 public:
  CompositeProgram() = default;
  explicit CompositeProgram(std::string_view name);

  // The unit the layer's GL_TEXTURE_2D_MULTISAMPLE is bound to, and its samples per pixel.
  void setFigure(int textureUnit, int samples) const;

 private:
  GLint figure_ = -1, samples_ = -1;
};

// fullscreen.vert + fxaa.frag: fast approximate anti-aliasing of a single-sample scene texture.
class FxaaProgram : public ShaderProgram {
 public:
  FxaaProgram() = default;
  explicit FxaaProgram(std::string_view name);

  // The texture unit of the scene and its size in pixels.
  void setScene(int textureUnit, int width, int height) const;

 private:
  GLint scene_ = -1, texel_ = -1;
};

}  // namespace articula::render
