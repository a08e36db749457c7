#include "render/programs.hpp"

#include <string>

#include "render/shaders.hpp"

namespace articula::render {
namespace {

constexpr std::string_view kGlslVersion = "#version 330 core\n";

void setVec3(GLint location, const Eigen::Vector3f& v) {
  glUniform3f(location, v.x(), v.y(), v.z());
}
void setVec3(GLint location, const Eigen::Vector3d& v) {
  setVec3(location, Eigen::Vector3f(v.cast<float>()));
}
void setVec2(GLint location, const Eigen::Vector2d& v) {
  glUniform2f(location, static_cast<float>(v.x()), static_cast<float>(v.y()));
}
void setMat4(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
}
void setMat3(GLint location, const Eigen::Matrix3d& m) {
  const Eigen::Matrix3f f = m.cast<float>();
  glUniformMatrix3fv(location, 1, GL_FALSE, f.data());
}

std::string define(std::string_view name, bool on) {
  return "#define " + std::string(name) + (on ? " 1\n" : " 0\n");
}

}  // namespace

ShaderProgram::ShaderProgram(std::string_view name, std::string_view vertex,
                             std::string_view fragment, bool lit, std::string_view defines) {
  const std::string_view common = embeddedShader("common.glsl");
  const Shader vs = compileShader(GL_VERTEX_SHADER,
                                  {kGlslVersion, defines, common, embeddedShader(vertex)}, vertex);
  const Shader fs =
      lit ? compileShader(GL_FRAGMENT_SHADER,
                          {kGlslVersion, defines, common, embeddedShader("lighting.glsl"),
                           embeddedShader(fragment)},
                          fragment)
          : compileShader(GL_FRAGMENT_SHADER,
                          {kGlslVersion, defines, common, embeddedShader(fragment)}, fragment);
  program_ = linkProgram({&vs, &fs}, name);
}

void ShaderProgram::use() const {
  glUseProgram(program_.id());
}

GLint ShaderProgram::location(const char* uniform) const {
  return glGetUniformLocation(program_.id(), uniform);
}

LightingUniforms::LightingUniforms(GLuint program)
    : keyDirection_(glGetUniformLocation(program, "uKeyDirection")),
      keyRadiance_(glGetUniformLocation(program, "uKeyRadiance")),
      fillDirection_(glGetUniformLocation(program, "uFillDirection")),
      fillRadiance_(glGetUniformLocation(program, "uFillRadiance")),
      skyAmbient_(glGetUniformLocation(program, "uSkyAmbient")),
      groundAmbient_(glGetUniformLocation(program, "uGroundAmbient")),
      cameraPosition_(glGetUniformLocation(program, "uCameraPosition")),
      viewDirection_(glGetUniformLocation(program, "uViewDirection")),
      orthographic_(glGetUniformLocation(program, "uOrthographic")),
      shadowMap_(glGetUniformLocation(program, "uShadowMap")),
      shadowMatrix_(glGetUniformLocation(program, "uShadowMatrix")),
      shadowNormalOffset_(glGetUniformLocation(program, "uShadowNormalOffset")),
      shadowTexel_(glGetUniformLocation(program, "uShadowTexel")) {}

void LightingUniforms::setRadiances(const LightRadiances& radiances) const {
  setVec3(keyRadiance_, radiances.key);
  setVec3(fillRadiance_, radiances.fill);
  setVec3(skyAmbient_, radiances.skyAmbient);
  setVec3(groundAmbient_, radiances.groundAmbient);
}

void LightingUniforms::setFrame(const geometry::FrameSetup& frame, int shadowMapSize) const {
  setVec3(keyDirection_, frame.keyDirection);
  setVec3(fillDirection_, frame.fillDirection);
  setVec3(cameraPosition_, frame.cameraPosition);
  setVec3(viewDirection_, frame.viewDirection);
  glUniform1i(orthographic_, frame.orthographic ? 1 : 0);
  setMat4(shadowMatrix_, frame.shadowTexture);
  glUniform1f(shadowNormalOffset_, static_cast<float>(frame.shadowNormalOffset));
  glUniform2f(shadowTexel_, 1.0f / static_cast<float>(shadowMapSize),
              1.0f / static_cast<float>(shadowMapSize));
}

void LightingUniforms::setShadowMapUnit(int textureUnit) const {
  glUniform1i(shadowMap_, textureUnit);
}

MeshProgram::MeshProgram(std::string_view name, Shading shading, Options options)
    : ShaderProgram(name, "mesh.vert", "mesh.frag", true,
                    (options.lateDepthTest
                         ? "#extension GL_ARB_shader_storage_buffer_object : require\n"
                         : "") +
                        define("LATE_DEPTH_TEST", options.lateDepthTest) +
                        define("SHADOWS", shading == Shading::LitWithShadows) +
                        define("UNLIT", shading == Shading::Unlit) +
                        define("MATERIAL", options.material && shading != Shading::Unlit)),
      lighting_(id()),
      model_(location("uModel")),
      normalMatrix_(location("uNormalMatrix")),
      viewProjection_(location("uViewProjection")),
      baseColor_(location("uBaseColor")),
      baseColorTexture_(location("uBaseColorTexture")),
      shininess_(location("uShininess")),
      metallic_(location("uMetallic")) {}

bool MeshProgram::supportsLateDepthTest() {
  constexpr GLenum kMaxFragmentShaderStorageBlocks = 0x90DA;  // GL 4.3, not in the 3.3 loader
  if (!hasGlExtension("GL_ARB_shader_storage_buffer_object")) return false;
  GLint blocks = 0;
  glGetIntegerv(kMaxFragmentShaderStorageBlocks, &blocks);
  return blocks >= 1;
}

void MeshProgram::setViewProjection(const Eigen::Matrix4d& worldToClip) const {
  setMat4(viewProjection_, worldToClip);
}
void MeshProgram::setModel(const Eigen::Matrix4d& X_WM) const {
  setMat4(model_, X_WM);
}
void MeshProgram::setNormalMatrix(const Eigen::Matrix3d& normal_WM) const {
  setMat3(normalMatrix_, normal_WM);
}
void MeshProgram::setBaseColor(const Eigen::Vector3f& linearRgb) const {
  setVec3(baseColor_, linearRgb);
}
void MeshProgram::setBaseColorTextureUnit(int textureUnit) const {
  glUniform1i(baseColorTexture_, textureUnit);
}
void MeshProgram::setSurface(float shininess, float metallic) const {
  glUniform1f(shininess_, shininess);
  glUniform1f(metallic_, metallic);
}

PassesProgram::PassesProgram(std::string_view name)
    : ShaderProgram(name, "passes.vert", "passes.frag", false, ""),
      model_(location("uModel")),
      normalMatrix_(location("uNormalMatrix")),
      viewProjection_(location("uViewProjection")),
      view_(location("uView")),
      id_(location("uId")) {}

void PassesProgram::setView(const Eigen::Matrix4d& worldToEye, const Eigen::Matrix4d& worldToClip) const {
  setMat4(view_, worldToEye);
  setMat4(viewProjection_, worldToClip);
}
void PassesProgram::setModel(const Eigen::Matrix4d& X_WM) const {
  setMat4(model_, X_WM);
}
void PassesProgram::setNormalMatrix(const Eigen::Matrix3d& normal_WM) const {
  setMat3(normalMatrix_, normal_WM);
}
void PassesProgram::setId(unsigned id) const {
  glUniform1ui(id_, id);
}

GroundProgram::GroundProgram(std::string_view name, bool shadows, bool transparentBackground)
    : ShaderProgram(name, "ground.vert", "ground.frag", true,
                    define("SHADOWS", shadows) + define("TRANSPARENT", transparentBackground)),
      lighting_(id()),
      ground_(location("uGround")),
      corner_(location("uCorner")),
      edgeA_(location("uEdgeA")),
      edgeB_(location("uEdgeB")),
      viewProjection_(location("uViewProjection")),
      lit_(location("uGroundLit")),
      shadowed_(location("uGroundShadowed")),
      lineLit_(location("uLineLit")),
      lineShadowed_(location("uLineShadowed")),
      gridStep_(location("uGridStep")),
      gridFade_(location("uGridFade")),
      groundFade_(location("uGroundFade")),
      backgroundBottom_(location("uBackgroundBottom")),
      backgroundTop_(location("uBackgroundTop")),
      viewportSize_(location("uViewportSize")) {}

void GroundProgram::setBackground(const Eigen::Vector3f& bottom, const Eigen::Vector3f& top,
                                  int width, int height) const {
  setVec3(backgroundBottom_, bottom);
  setVec3(backgroundTop_, top);
  glUniform2f(viewportSize_, static_cast<float>(width), static_cast<float>(height));
}

void GroundProgram::setFrame(const geometry::FrameSetup& frame, int shadowMapSize) const {
  setMat4(viewProjection_, frame.viewProjection);
  lighting_.setFrame(frame, shadowMapSize);
  setVec3(lit_, frame.groundLit);
  setVec3(shadowed_, frame.groundShadowed);
  setVec3(lineLit_, frame.lineLit);
  setVec3(lineShadowed_, frame.lineShadowed);
  setVec3(ground_, frame.ground);
  glUniform1f(gridStep_, static_cast<float>(frame.gridStep));
  setVec2(gridFade_, frame.gridFade);
  setVec2(groundFade_, frame.groundFade);
}

void GroundProgram::setRectangle(const Eigen::Vector3d& corner, const Eigen::Vector3d& edgeA,
                                 const Eigen::Vector3d& edgeB) const {
  setVec3(corner_, corner);
  setVec3(edgeA_, edgeA);
  setVec3(edgeB_, edgeB);
}

ShadowProgram::ShadowProgram(std::string_view name)
    : ShaderProgram(name, "shadow.vert", "shadow.frag", false, ""),
      lightModelViewProjection_(location("uLightModelViewProjection")) {}

void ShadowProgram::setLightModelViewProjection(const Eigen::Matrix4d& modelToLightClip) const {
  setMat4(lightModelViewProjection_, modelToLightClip);
}

BackgroundProgram::BackgroundProgram(std::string_view name)
    : ShaderProgram(name, "fullscreen.vert", "background.frag", false, ""),
      bottom_(location("uBackgroundBottom")),
      top_(location("uBackgroundTop")) {}

void BackgroundProgram::setColors(const Eigen::Vector3f& bottom, const Eigen::Vector3f& top) const {
  setVec3(bottom_, bottom);
  setVec3(top_, top);
}

CompositeProgram::CompositeProgram(std::string_view name)
    : ShaderProgram(name, "fullscreen.vert", "composite.frag", false, ""),
      figure_(location("uFigure")),
      samples_(location("uSamples")) {}

void CompositeProgram::setFigure(int textureUnit, int samples) const {
  glUniform1i(figure_, textureUnit);
  glUniform1i(samples_, samples);
}

FxaaProgram::FxaaProgram(std::string_view name)
    : ShaderProgram(name, "fullscreen.vert", "fxaa.frag", false, ""),
      scene_(location("uScene")),
      texel_(location("uTexel")) {}

void FxaaProgram::setScene(int textureUnit, int width, int height) const {
  glUniform1i(scene_, textureUnit);
  glUniform2f(texel_, 1.0f / static_cast<float>(width), 1.0f / static_cast<float>(height));
}

}  // namespace articula::render
