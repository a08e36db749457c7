#include "render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "common/error.hpp"
#include "render/gl.hpp"
#include "render/gl_objects.hpp"
#include "render/osmesa_context.hpp"
#include "image/color.hpp"
#include "render/readback.hpp"
#include "render/shaders.hpp"

namespace articula::render {

using image::linearToSrgb;
using image::srgbToLinear;
using image::toneMap;

namespace {

Eigen::Vector3f fromSrgb8(int r, int g, int b) {
  return {srgbToLinear(static_cast<float>(r) / 255.0f),
          srgbToLinear(static_cast<float>(g) / 255.0f),
          srgbToLinear(static_cast<float>(b) / 255.0f)};
}

// The look, in one place. Radiances and albedos are linear RGB; background colours are sRGB.
struct Look {
  Eigen::Vector3f keyRadiance = 1.45f * Eigen::Vector3f(1.0f, 0.96f, 0.90f);
  Eigen::Vector3f fillRadiance = 0.40f * Eigen::Vector3f(0.82f, 0.90f, 1.0f);
  Eigen::Vector3f skyAmbient = 0.40f * Eigen::Vector3f(0.88f, 0.94f, 1.0f);
  Eigen::Vector3f groundAmbient = 0.14f * Eigen::Vector3f(1.0f, 0.96f, 0.90f);
  // The lit ground comes out close to the background's lower colour, so that it fades into it.
  Eigen::Vector3f groundAlbedo = Eigen::Vector3f::Constant(0.45f);
  Eigen::Vector3f backgroundTop = Eigen::Vector3f(0.945f, 0.948f, 0.952f);
  Eigen::Vector3f backgroundBottom = Eigen::Vector3f(0.855f, 0.858f, 0.865f);
  Eigen::Vector3f gridLineAlbedo = Eigen::Vector3f::Constant(0.30f);
  std::array<Eigen::Vector3f, 3> axisColors = {fromSrgb8(235, 45, 35), fromSrgb8(40, 190, 50),
                                               fromSrgb8(35, 90, 240)};
  Eigen::Vector3f jointAxisColor = fromSrgb8(255, 200, 20);
};

std::string hex(GLenum value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04x", value);
  return text;
}

constexpr std::string_view kGlslVersion = "#version 330 core\n";
constexpr int kMsaaSamples = 4;

// A "nice" step (1, 2 or 5 times a power of ten) close to x.
double niceStep(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  const double m = x / p;
  return (m < 1.5 ? 1 : m < 3.5 ? 2 : m < 7.5 ? 5 : 10) * p;
}

struct GpuMesh {
  struct Part {
    GLsizei count = 0;
    std::size_t offsetBytes = 0;
    std::optional<Eigen::Vector3f> color;
  };
  VertexArray vao;
  Buffer vertices;
  Buffer indices;
  std::vector<Part> parts;
  geometry::Bounds bounds;
};

// One glDrawElements: a mesh part on a link, everything but the link pose resolved in advance.
struct DrawItem {
  GLuint vao = 0;
  GLsizei count = 0;
  std::size_t offsetBytes = 0;
  int link = 0;
  Eigen::Matrix4d X_LM = Eigen::Matrix4d::Identity();
  Eigen::Matrix3d normal_LM =
      Eigen::Matrix3d::Identity();  // inverse transpose of X_LM's linear part
  Eigen::Vector3f color = Eigen::Vector3f::Ones();
  bool mirrored = false;  // X_LM flips handedness: front faces wind clockwise
};

// glGetUniformLocation, but -1 (which glUniform ignores) for a program this variant did not build.
GLint uniformLocation(GLuint program, const char* name) {
  return program != 0 ? glGetUniformLocation(program, name) : -1;
}

struct LightingUniforms {
  GLint keyDirection, keyRadiance, fillDirection, fillRadiance, skyAmbient, groundAmbient,
      cameraPosition, viewDirection, orthographic, shadowMap, shadowMatrix, shadowNormalOffset,
      shadowTexel;
  void locate(GLuint p) {
    keyDirection = uniformLocation(p, "uKeyDirection");
    keyRadiance = uniformLocation(p, "uKeyRadiance");
    fillDirection = uniformLocation(p, "uFillDirection");
    fillRadiance = uniformLocation(p, "uFillRadiance");
    skyAmbient = uniformLocation(p, "uSkyAmbient");
    groundAmbient = uniformLocation(p, "uGroundAmbient");
    cameraPosition = uniformLocation(p, "uCameraPosition");
    viewDirection = uniformLocation(p, "uViewDirection");
    orthographic = uniformLocation(p, "uOrthographic");
    shadowMap = uniformLocation(p, "uShadowMap");
    shadowMatrix = uniformLocation(p, "uShadowMatrix");
    shadowNormalOffset = uniformLocation(p, "uShadowNormalOffset");
    shadowTexel = uniformLocation(p, "uShadowTexel");
  }
};

void setVec3(GLint location, const Eigen::Vector3f& v) {
  glUniform3f(location, v.x(), v.y(), v.z());
}
void setVec3(GLint location, const Eigen::Vector3d& v) {
  setVec3(location, Eigen::Vector3f(v.cast<float>()));
}
void setMat4(GLint location, const Eigen::Matrix4d& m) {
  const Eigen::Matrix4f f = m.cast<float>();
  glUniformMatrix4fv(location, 1, GL_FALSE, f.data());
}
void setMat3(GLint location, const Eigen::Matrix3d& m) {
  const Eigen::Matrix3f f = m.cast<float>();
  glUniformMatrix3fv(location, 1, GL_FALSE, f.data());
}

// Each stage is "#version", the variant's #defines, common.glsl, (lighting.glsl,) its own file.
Program buildProgram(std::string_view name, std::string_view vertex, std::string_view fragment,
                     bool lit, const std::string& defines = "") {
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
  return linkProgram({&vs, &fs}, name);
}

Renderbuffer makeRenderbuffer(GLenum format, int width, int height, int samples) {
  Renderbuffer rb = Renderbuffer::create();
  glBindRenderbuffer(GL_RENDERBUFFER, rb.id());
  if (samples > 1)
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, width, height);
  else
    glRenderbufferStorage(GL_RENDERBUFFER, format, width, height);
  glBindRenderbuffer(GL_RENDERBUFFER, 0);
  return rb;
}

// Everything per frame that does not depend on the instances: camera, lights, shadow frustum,
// ground.
struct FrameSetup {
  Eigen::Matrix4d viewProjection = Eigen::Matrix4d::Identity();
  Eigen::Vector3d cameraPosition = Eigen::Vector3d::Zero(),
                  viewDirection = -Eigen::Vector3d::UnitZ();
  bool orthographic = false;
  Eigen::Vector3d keyDirection = Eigen::Vector3d::UnitZ(), fillDirection = Eigen::Vector3d::UnitZ();
  Eigen::Matrix4d shadowTexture = Eigen::Matrix4d::Identity();  // world -> [0,1]^3
  Eigen::Matrix4d shadowClip = Eigen::Matrix4d::Identity();     // world -> light clip space
  double shadowNormalOffset = 0;
  // Final sRGB colours of the ground (see ground.frag).
  Eigen::Vector3f groundLit = Eigen::Vector3f::Zero(), groundShadowed = Eigen::Vector3f::Zero(),
                  lineLit = Eigen::Vector3f::Zero(), lineShadowed = Eigen::Vector3f::Zero();
  Eigen::Vector3d ground = Eigen::Vector3d::Zero();  // centre x, y and height z
  double groundHalfSize = 1, gridStep = 0.1;
  // Where on the ground the shadow can fall: corner + [0,1] edgeA + [0,1] edgeB.
  Eigen::Vector3d footprintCorner = Eigen::Vector3d::Zero(), footprintA = Eigen::Vector3d::Zero(),
                  footprintB = Eigen::Vector3d::Zero();
  Eigen::Vector2d gridFade = Eigen::Vector2d(1, 2), groundFade = Eigen::Vector2d(1, 2);
  double stageRadius = 1;  // sizes the axis triads
};

std::array<Eigen::Vector3d, 8> corners(const geometry::Bounds& b) {
  std::array<Eigen::Vector3d, 8> c;
  for (int i = 0; i < 8; ++i)
    c[static_cast<std::size_t>(i)] =
        Eigen::Vector3d((i & 1) ? b.max.x() : b.min.x(), (i & 2) ? b.max.y() : b.min.y(),
                        (i & 4) ? b.max.z() : b.min.z());
  return c;
}

}  // namespace

Eigen::Vector3f paletteColor(int index) {
  // Muted, mutually distinguishable hues that stay readable under light and shadow.
  static const std::array<Eigen::Vector3f, 8> palette = {
      fromSrgb8(76, 120, 168),  fromSrgb8(238, 133, 44), fromSrgb8(84, 162, 75),
      fromSrgb8(214, 84, 82),   fromSrgb8(94, 176, 172), fromSrgb8(226, 190, 60),
      fromSrgb8(168, 115, 160), fromSrgb8(157, 117, 93)};
  const int n = static_cast<int>(palette.size());
  return palette[static_cast<std::size_t>(((index % n) + n) % n)];
}

struct Renderer::Impl {
  // Declared first: the context outlives every GL object below.
  OsmesaContext context;
  Settings settings;
  Look look;
  int samples = 1;
  int shadowSize = 1;

  Program meshProgram, axesProgram, shadowProgram, groundProgram, groundShadowProgram,
      backgroundProgram, fxaaProgram;
  struct MeshUniforms {
    GLint model, normalMatrix, viewProjection, baseColor;
    LightingUniforms lighting;
    void locate(GLuint p) {
      model = uniformLocation(p, "uModel");
      normalMatrix = uniformLocation(p, "uNormalMatrix");
      viewProjection = uniformLocation(p, "uViewProjection");
      baseColor = uniformLocation(p, "uBaseColor");
      lighting.locate(p);
    }
  };
  MeshUniforms meshU{}, axesU{};
  GLint shadowMvpU = -1;
  struct GroundUniforms {
    GLint ground, corner, edgeA, edgeB, viewProjection, lit, shadowed, lineLit, lineShadowed,
        gridStep, gridFade, groundFade, backgroundBottom, backgroundTop, viewportSize;
    LightingUniforms lighting;
    void locate(GLuint p) {
      ground = uniformLocation(p, "uGround");
      corner = uniformLocation(p, "uCorner");
      edgeA = uniformLocation(p, "uEdgeA");
      edgeB = uniformLocation(p, "uEdgeB");
      viewProjection = uniformLocation(p, "uViewProjection");
      lit = uniformLocation(p, "uGroundLit");
      shadowed = uniformLocation(p, "uGroundShadowed");
      lineLit = uniformLocation(p, "uLineLit");
      lineShadowed = uniformLocation(p, "uLineShadowed");
      gridStep = uniformLocation(p, "uGridStep");
      gridFade = uniformLocation(p, "uGridFade");
      groundFade = uniformLocation(p, "uGroundFade");
      backgroundBottom = uniformLocation(p, "uBackgroundBottom");
      backgroundTop = uniformLocation(p, "uBackgroundTop");
      viewportSize = uniformLocation(p, "uViewportSize");
      lighting.locate(p);
    }
  };
  GroundUniforms groundU{}, groundShadowU{};
  GLint backgroundBottomU = -1, backgroundTopU = -1, fxaaTexelU = -1;

  std::vector<GpuMesh> meshes;
  GpuMesh shaft, head;   // unit cylinder and cone along +z, centred, for axis triads
  VertexArray emptyVao;  // the ground and full-screen passes make their vertices from gl_VertexID

  Texture shadowMap;
  Framebuffer shadowFbo;
  Renderbuffer msaaColor, msaaDepth, outputColor, outputDepth, sceneDepth;
  Texture sceneColor;
  Framebuffer msaaFbo, sceneFbo, outputFbo;

  std::vector<Instance> instances;
  std::vector<DrawItem> items;
  int maxLink = -1;
  std::optional<geometry::Bounds> stage;
  std::vector<JointAxis> jointAxes;

  explicit Impl(const Settings& s) : settings(s) {
    if (s.width <= 0 || s.height <= 0)
      throw std::invalid_argument("render: image size must be positive, got " +
                                  std::to_string(s.width) + "x" + std::to_string(s.height));
    buildPrograms();
    shaft = upload(geometry::makeCylinder(1, 1, 16));
    head = upload(geometry::makeCone(1, 1, 16));
    emptyVao = VertexArray::create();
    createShadowMap();
    createTargets();
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR)
      throw EnvironmentError("GL: error " + hex(error) +
                             " while creating the renderer's resources");
  }

  ~Impl() {
    try {
      context.makeCurrent();  // GL objects are deleted in this context, not in whichever is current
    } catch (...) {
    }
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  void buildPrograms() {
    const std::string shadows = settings.shadows ? "#define SHADOWS 1\n" : "#define SHADOWS 0\n";
    meshProgram =
        buildProgram("mesh", "mesh.vert", "mesh.frag", true, shadows + "#define UNLIT 0\n");
    if (settings.showFrames)
      axesProgram = buildProgram("axes", "mesh.vert", "mesh.frag", true,
                                 "#define SHADOWS 0\n#define UNLIT 1\n");
    if (settings.shadows)
      shadowProgram = buildProgram("shadow", "shadow.vert", "shadow.frag", false);
    if (settings.ground) {
      const std::string transparent =
          settings.transparentBackground ? "#define TRANSPARENT 1\n" : "#define TRANSPARENT 0\n";
      groundProgram = buildProgram("ground", "ground.vert", "ground.frag", true,
                                   "#define SHADOWS 0\n" + transparent);
      if (settings.shadows)
        groundShadowProgram = buildProgram("ground shadow", "ground.vert", "ground.frag", true,
                                           "#define SHADOWS 1\n" + transparent);
    }
    if (!settings.transparentBackground)
      backgroundProgram = buildProgram("background", "fullscreen.vert", "background.frag", false);
    if (settings.aa == AntiAliasing::Fxaa)
      fxaaProgram = buildProgram("fxaa", "fullscreen.vert", "fxaa.frag", false);

    const GLuint m = meshProgram.id();
    meshU.locate(m);
    axesU.locate(axesProgram.id());
    shadowMvpU = uniformLocation(shadowProgram.id(), "uLightModelViewProjection");
    groundU.locate(groundProgram.id());
    groundShadowU.locate(groundShadowProgram.id());
    backgroundBottomU = uniformLocation(backgroundProgram.id(), "uBackgroundBottom");
    backgroundTopU = uniformLocation(backgroundProgram.id(), "uBackgroundTop");
    fxaaTexelU = uniformLocation(fxaaProgram.id(), "uTexel");

    // Constant uniforms: texture units and the look (glUniform on program 0 is a harmless error,
    // so programs that this variant does not build are skipped).
    if (meshProgram) {
      glUseProgram(m);
      glUniform1i(meshU.lighting.shadowMap, 1);
      setLookUniforms(meshU.lighting);
    }
    if (axesProgram) {
      glUseProgram(axesProgram.id());
      setLookUniforms(axesU.lighting);
    }
    for (const auto& [program, u] :
         {std::pair{&groundProgram, &groundU}, {&groundShadowProgram, &groundShadowU}}) {
      if (!*program) continue;
      glUseProgram(program->id());
      glUniform1i(u->lighting.shadowMap, 1);
      setVec3(u->backgroundBottom, look.backgroundBottom);
      setVec3(u->backgroundTop, look.backgroundTop);
      glUniform2f(u->viewportSize, static_cast<float>(settings.width),
                  static_cast<float>(settings.height));
    }
    if (backgroundProgram) {
      glUseProgram(backgroundProgram.id());
      setVec3(backgroundBottomU, look.backgroundBottom);
      setVec3(backgroundTopU, look.backgroundTop);
    }
    if (fxaaProgram) {
      glUseProgram(fxaaProgram.id());
      glUniform1i(uniformLocation(fxaaProgram.id(), "uScene"), 0);
      glUniform2f(fxaaTexelU, 1.0f / static_cast<float>(settings.width),
                  1.0f / static_cast<float>(settings.height));
    }
    glUseProgram(0);
  }

  void setLookUniforms(const LightingUniforms& u) const {
    setVec3(u.keyRadiance, look.keyRadiance);
    setVec3(u.fillRadiance, look.fillRadiance);
    setVec3(u.skyAmbient, look.skyAmbient);
    setVec3(u.groundAmbient, look.groundAmbient);
  }

  void createShadowMap() {
    // Big enough that a shadow texel stays under about one output pixel for a figure filling the
    // view, modest enough that the depth pass stays cheap; 1x1 when shadows are off (the sampler
    // still needs a complete texture).
    const int longest = std::max(settings.width, settings.height);
    shadowSize = !settings.shadows ? 1 : longest >= 1600 ? 2048 : 1024;
    shadowMap = Texture::create();
    glBindTexture(GL_TEXTURE_2D, shadowMap.id());
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, shadowSize, shadowSize, 0,
                 GL_DEPTH_COMPONENT, GL_UNSIGNED_INT, nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1, 1, 1, 1};  // outside the light's frustum: lit
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, border);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glBindTexture(GL_TEXTURE_2D, 0);
    shadowFbo = Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo.id());
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadowMap.id(), 0);
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    checkFramebuffer(GL_FRAMEBUFFER, "shadow map");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  void createTargets() {
    const int w = settings.width, h = settings.height;
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
    if (w > maxSize || h > maxSize)
      throw EnvironmentError("GL: " + std::to_string(w) + "x" + std::to_string(h) +
                             " is larger than the largest render target, " +
                             std::to_string(maxSize));
    // The output: single-sample RGBA8, read back once per frame.
    outputColor = makeRenderbuffer(GL_RGBA8, w, h, 1);
    outputFbo = Framebuffer::create();
    glBindFramebuffer(GL_FRAMEBUFFER, outputFbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                              outputColor.id());
    if (settings.aa == AntiAliasing::None) {  // drawn into directly
      outputDepth = makeRenderbuffer(GL_DEPTH_COMPONENT24, w, h, 1);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                outputDepth.id());
    }
    checkFramebuffer(GL_FRAMEBUFFER, "output");

    if (settings.aa == AntiAliasing::Msaa) {
      GLint maxSamples = 0;
      glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
      samples = std::min(kMsaaSamples, static_cast<int>(maxSamples));
      msaaColor = makeRenderbuffer(GL_RGBA8, w, h, samples);
      msaaDepth = makeRenderbuffer(GL_DEPTH_COMPONENT24, w, h, samples);
      msaaFbo = Framebuffer::create();
      glBindFramebuffer(GL_FRAMEBUFFER, msaaFbo.id());
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER,
                                msaaColor.id());
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                msaaDepth.id());
      checkFramebuffer(GL_FRAMEBUFFER, "multisampled scene");
    } else if (settings.aa == AntiAliasing::Fxaa) {
      sceneColor = Texture::create();
      glBindTexture(GL_TEXTURE_2D, sceneColor.id());
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glBindTexture(GL_TEXTURE_2D, 0);
      sceneDepth = makeRenderbuffer(GL_DEPTH_COMPONENT24, w, h, 1);
      sceneFbo = Framebuffer::create();
      glBindFramebuffer(GL_FRAMEBUFFER, sceneFbo.id());
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, sceneColor.id(),
                             0);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                sceneDepth.id());
      checkFramebuffer(GL_FRAMEBUFFER, "scene");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  static GpuMesh upload(const geometry::Mesh& mesh) {
    GpuMesh gpu;
    gpu.bounds = geometry::bounds(mesh);
    std::vector<float> vertices;
    std::vector<std::uint32_t> indices;
    vertices.reserve(mesh.vertexCount() * 6);
    indices.reserve(mesh.triangleCount() * 3);
    for (const geometry::MeshPart& part : mesh.parts) {
      const auto base = static_cast<std::uint32_t>(vertices.size() / 6);
      for (std::size_t i = 0; i < part.positions.size(); ++i) {
        const Eigen::Vector3f& p = part.positions[i];
        const Eigen::Vector3f n =
            i < part.normals.size() ? part.normals[i] : Eigen::Vector3f::UnitZ();
        vertices.insert(vertices.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()});
      }
      GpuMesh::Part range;
      range.offsetBytes = indices.size() * sizeof(std::uint32_t);
      range.count = static_cast<GLsizei>(part.indices.size() / 3 * 3);
      range.color = part.color;
      for (std::size_t i = 0; i < static_cast<std::size_t>(range.count); ++i) {
        if (part.indices[i] >= part.positions.size())  // GL would read outside the buffer
          throw std::invalid_argument("render: mesh index " + std::to_string(part.indices[i]) +
                                      " out of range for a part of " +
                                      std::to_string(part.positions.size()) + " vertices");
        indices.push_back(base + part.indices[i]);
      }
      gpu.parts.push_back(range);
    }
    gpu.vao = VertexArray::create();
    gpu.vertices = Buffer::create();
    gpu.indices = Buffer::create();
    glBindVertexArray(gpu.vao.id());
    glBindBuffer(GL_ARRAY_BUFFER, gpu.vertices.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices.size() * sizeof(float)),
                 vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.indices.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(indices.size() * sizeof(std::uint32_t)), indices.data(),
                 GL_STATIC_DRAW);
    constexpr GLsizei stride = 6 * sizeof(float);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                          reinterpret_cast<const void*>(3 * sizeof(float)));
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    return gpu;
  }

  void rebuildItems() {
    items.clear();
    maxLink = -1;
    for (const Instance& instance : instances) {
      const GpuMesh& mesh = meshes[static_cast<std::size_t>(instance.mesh)];
      const Eigen::Matrix3d A = instance.X_LM.linear();
      for (const GpuMesh::Part& part : mesh.parts) {
        if (part.count == 0) continue;
        DrawItem item;
        item.vao = mesh.vao.id();
        item.count = part.count;
        item.offsetBytes = part.offsetBytes;
        item.link = instance.link;
        item.X_LM = instance.X_LM.matrix();
        item.normal_LM = A.inverse().transpose();
        item.color = instance.color ? *instance.color
                     : part.color   ? *part.color
                                    : paletteColor(instance.link);
        item.mirrored = A.determinant() < 0;
        items.push_back(item);
      }
      maxLink = std::max(maxLink, instance.link);
    }
  }

  geometry::Bounds posedBounds(std::span<const Eigen::Isometry3d> X_WL) const {
    geometry::Bounds world;
    for (const Instance& instance : instances) {
      if (instance.link >= static_cast<int>(X_WL.size())) continue;
      const geometry::Bounds& b = meshes[static_cast<std::size_t>(instance.mesh)].bounds;
      if (b.empty()) continue;
      const Eigen::Affine3d X_WM = X_WL[static_cast<std::size_t>(instance.link)] * instance.X_LM;
      for (const Eigen::Vector3d& c : corners(b)) world.extend(X_WM * c);
    }
    return world;
  }

  FrameSetup setUpFrame(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera) const {
    FrameSetup f;
    geometry::Bounds s = stage ? *stage : posedBounds(X_WL);
    if (s.empty()) {
      s.extend(Eigen::Vector3d(-0.5, -0.5, 0));
      s.extend(Eigen::Vector3d(0.5, 0.5, 1));
    }
    const double radius = std::max(0.5 * s.size().norm(), 1e-3);
    f.stageRadius = radius;

    // Ground: world z = 0 is the floor unless the figure reaches below it. A hair lower, so that
    // a box standing on z = 0 does not z-fight with it.
    f.ground =
        Eigen::Vector3d(s.center().x(), s.center().y(), std::min(0.0, s.min.z()) - 1e-4 * radius);
    f.groundFade = Eigen::Vector2d(1.6 * radius, 4.0 * radius);
    f.groundHalfSize = f.groundFade.y();
    f.gridFade = Eigen::Vector2d(1.0 * radius, 2.8 * radius);
    f.gridStep = niceStep(radius / 3);

    // Camera, with near and far planes around the stage and the ground.
    const double aspect = static_cast<double>(settings.width) / settings.height;
    const Eigen::Matrix4d view = viewMatrix(camera);
    f.cameraPosition = camera.position;
    f.viewDirection = -view.block<1, 3>(2, 0).transpose();
    f.orthographic = camera.projection == geometry::Camera::Projection::Orthographic;
    double nearest = std::numeric_limits<double>::infinity(), farthest = -nearest;
    auto depthOf = [&](const Eigen::Vector3d& p) { return -(view * p.homogeneous()).z(); };
    for (const Eigen::Vector3d& c : corners(s)) {
      nearest = std::min(nearest, depthOf(c));
      farthest = std::max(farthest, depthOf(c));
    }
    const double stageNearest = nearest;
    if (settings.ground) {
      for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d c =
            f.ground + f.groundHalfSize * Eigen::Vector3d((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, 0);
        nearest = std::min(nearest, depthOf(c));
        farthest = std::max(farthest, depthOf(c));
      }
    }
    double near = 0, far = 0;
    if (f.orthographic) {
      near = nearest - 0.05 * radius;
      far = farthest + 0.05 * radius;
    } else {
      far = std::max(farthest * 1.02, 1e-3);
      near = std::max(0.3 * stageNearest, far * 1e-4);
    }
    f.viewProjection = projectionMatrix(camera, aspect, near, far) * view;

    // Key light: orthographic shadow frustum fitted around the stage box, seen from the light.
    f.keyDirection = keyLightDirection(camera);
    f.fillDirection = fillLightDirection(camera);
    const Eigen::Vector3d zl = f.keyDirection;
    Eigen::Vector3d xl = Eigen::Vector3d::UnitZ().cross(zl);
    xl = xl.norm() > 1e-6 ? xl.normalized() : Eigen::Vector3d::UnitX();
    const Eigen::Vector3d yl = zl.cross(xl);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()),
                    hi = -lo;
    for (const Eigen::Vector3d& c : corners(s)) {
      const Eigen::Vector3d l(xl.dot(c), yl.dot(c),
                              -zl.dot(c));  // x, y across the light, depth along it
      lo = lo.cwiseMin(l);
      hi = hi.cwiseMax(l);
    }
    const double pad = 0.03 * radius;
    lo.head<2>() -= Eigen::Vector2d::Constant(pad);
    hi.head<2>() += Eigen::Vector2d::Constant(pad);
    lo.z() -= pad;
    hi.z() += pad;
    // Receivers beyond the far plane still compare correctly (the reference depth is clamped to
    // 1), but keep the ground under the stage inside for precision.
    for (const Eigen::Vector3d& c : corners(s))
      hi.z() = std::max(hi.z(), -zl.dot(Eigen::Vector3d(c.x(), c.y(), f.ground.z())) + pad);
    const Eigen::Vector3d extent = hi - lo;
    Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
    T.block<1, 3>(0, 0) = xl.transpose() / extent.x();
    T(0, 3) = -lo.x() / extent.x();
    T.block<1, 3>(1, 0) = yl.transpose() / extent.y();
    T(1, 3) = -lo.y() / extent.y();
    T.block<1, 3>(2, 0) = -zl.transpose() / extent.z();
    T(2, 3) = -lo.z() / extent.z();
    f.shadowTexture = T;
    Eigen::Matrix4d toClip = Eigen::Matrix4d::Identity();
    toClip.topLeftCorner<3, 3>() *= 2;
    toClip.block<3, 1>(0, 3) = Eigen::Vector3d::Constant(-1);
    f.shadowClip = toClip * T;
    const double texel = std::max(extent.x(), extent.y()) / shadowSize;
    f.shadowNormalOffset = 1.5 * texel;

    // The shadow's footprint: the stage box pushed along the light onto the ground, bounded by a
    // rectangle aligned with the light's horizontal direction (that box is long along it).
    Eigen::Vector2d along(zl.x(), zl.y());
    along = along.norm() > 1e-6 ? along.normalized() : Eigen::Vector2d::UnitX();
    const Eigen::Vector2d across(-along.y(), along.x());
    Eigen::Vector2d flo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity()),
                    fhi = -flo;
    const double lightZ = std::max(zl.z(), 0.05);  // a grazing light's shadow is long, not infinite
    for (const Eigen::Vector3d& c : corners(s)) {
      for (const double height : {c.z() - f.ground.z(), 0.0}) {
        const Eigen::Vector2d q = c.head<2>() - zl.head<2>() * (height / lightZ);
        const Eigen::Vector2d uv(q.dot(along), q.dot(across));
        flo = flo.cwiseMin(uv);
        fhi = fhi.cwiseMax(uv);
      }
    }
    flo -= Eigen::Vector2d::Constant(2 * pad);
    fhi += Eigen::Vector2d::Constant(2 * pad);
    const Eigen::Vector3d a3(along.x(), along.y(), 0), b3(across.x(), across.y(), 0);
    f.footprintCorner = flo.x() * a3 + flo.y() * b3 + Eigen::Vector3d(0, 0, f.ground.z());
    f.footprintA = (fhi.x() - flo.x()) * a3;
    f.footprintB = (fhi.y() - flo.y()) * b3;

    // The bare ground: flat, matte, facing +z (see ground.frag).
    const auto nl = [](const Eigen::Vector3d& l) {
      return static_cast<float>(std::max(0.0, l.z()));
    };
    const Eigen::Vector3f shadowed = look.skyAmbient + nl(f.fillDirection) * look.fillRadiance;
    const Eigen::Vector3f lit = shadowed + nl(f.keyDirection) * look.keyRadiance;
    const auto display = [](const Eigen::Vector3f& radiance) {
      return Eigen::Vector3f(radiance.unaryExpr([](float c) { return linearToSrgb(toneMap(c)); }));
    };
    f.groundLit = display(lit.cwiseProduct(look.groundAlbedo));
    f.groundShadowed = display(shadowed.cwiseProduct(look.groundAlbedo));
    f.lineLit = display(lit.cwiseProduct(look.gridLineAlbedo));
    f.lineShadowed = display(shadowed.cwiseProduct(look.gridLineAlbedo));
    return f;
  }

  void setFrameLighting(const LightingUniforms& u, const FrameSetup& f) const {
    setVec3(u.keyDirection, f.keyDirection);
    setVec3(u.fillDirection, f.fillDirection);
    setVec3(u.cameraPosition, f.cameraPosition);
    setVec3(u.viewDirection, f.viewDirection);
    glUniform1i(u.orthographic, f.orthographic ? 1 : 0);
    setMat4(u.shadowMatrix, f.shadowTexture);
    glUniform1f(u.shadowNormalOffset, static_cast<float>(f.shadowNormalOffset));
    glUniform2f(u.shadowTexel, 1.0f / static_cast<float>(shadowSize),
                1.0f / static_cast<float>(shadowSize));
  }

  void drawElements(GLuint& boundVao, GLuint vao, GLsizei count, std::size_t offsetBytes) {
    if (vao != boundVao) {
      glBindVertexArray(vao);
      boundVao = vao;
    }
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(offsetBytes));
  }

  void shadowPass(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo.id());
    glViewport(0, 0, shadowSize, shadowSize);
    glEnable(GL_DEPTH_TEST);  // without it GL writes no depth at all
    glDepthFunc(GL_LESS);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.5f, 2.0f);
    // Closed meshes: keep only the faces turned away from the light. Halves the work, and the
    // depth stored is the far side's, so lit faces cannot shadow themselves (no acne).
    if (settings.backFaceCulling) {
      glEnable(GL_CULL_FACE);
      glCullFace(GL_FRONT);
    }
    glUseProgram(shadowProgram.id());
    GLuint boundVao = 0;
    for (const DrawItem& item : items) {
      glFrontFace(item.mirrored ? GL_CW : GL_CCW);
      setMat4(shadowMvpU,
              f.shadowClip * X_WL[static_cast<std::size_t>(item.link)].matrix() * item.X_LM);
      drawElements(boundVao, item.vao, item.count, item.offsetBytes);
    }
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  void drawMeshItem(const MeshUniforms& u, GLuint& boundVao, const Eigen::Matrix4d& X_WM,
                    const Eigen::Matrix3d& normalMatrix, const Eigen::Vector3f& color,
                    bool mirrored, GLuint vao, GLsizei count, std::size_t offset) {
    setMat4(u.model, X_WM);
    setMat3(u.normalMatrix, normalMatrix);
    setVec3(u.baseColor, color);
    glFrontFace(mirrored ? GL_CW : GL_CCW);
    drawElements(boundVao, vao, count, offset);
  }

  // An arrow along +z of the frame X_WA, from the origin (or from -behind) to +length.
  void drawArrow(GLuint& boundVao, const Eigen::Isometry3d& X_WA, double length, double behind,
                 double radius, const Eigen::Vector3f& color) {
    const double headLength = std::min(0.28 * length, 7 * radius),
                 shaftLength = length + behind - headLength;
    Eigen::Affine3d shaftPlacement = Eigen::Affine3d::Identity();
    shaftPlacement.translate(Eigen::Vector3d(0, 0, -behind + 0.5 * shaftLength));
    shaftPlacement.scale(Eigen::Vector3d(radius, radius, shaftLength));
    Eigen::Affine3d headPlacement = Eigen::Affine3d::Identity();
    headPlacement.translate(Eigen::Vector3d(0, 0, length - 0.5 * headLength));
    headPlacement.scale(Eigen::Vector3d(2.6 * radius, 2.6 * radius, headLength));
    const Eigen::Matrix3d R = X_WA.linear();
    for (const auto& [placement, mesh] :
         {std::pair{&shaftPlacement, &shaft}, {&headPlacement, &head}}) {
      const Eigen::Matrix4d X_WM = X_WA.matrix() * placement->matrix();
      const Eigen::Matrix3d normal = R * placement->linear().inverse().transpose();
      drawMeshItem(axesU, boundVao, X_WM, normal, color, false, mesh->vao.id(),
                   mesh->parts[0].count, 0);
    }
  }

  void framesPass(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    glClear(GL_DEPTH_BUFFER_BIT);  // on top of the figure: frames are usually inside it
    glUseProgram(axesProgram.id());
    setMat4(axesU.viewProjection, f.viewProjection);
    setFrameLighting(axesU.lighting, f);
    const double length = 0.2 * f.stageRadius, radius = 0.04 * length;
    GLuint boundVao = 0;
    // z -> x, z -> y, z -> z
    const std::array<Eigen::Matrix3d, 3> toAxis = {
        Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix(),
        Eigen::AngleAxisd(-0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix(),
        Eigen::Matrix3d::Identity()};
    for (const Eigen::Isometry3d& X : X_WL) {
      for (std::size_t a = 0; a < 3; ++a) {
        Eigen::Isometry3d X_WA = X;
        X_WA.rotate(toAxis[a]);
        drawArrow(boundVao, X_WA, length, 0, radius, look.axisColors[a]);
      }
    }
    for (const JointAxis& joint : jointAxes) {
      if (joint.link < 0 || joint.link >= static_cast<int>(X_WL.size()) ||
          joint.axis_L.norm() < 1e-12)
        continue;
      Eigen::Isometry3d X_WA = X_WL[static_cast<std::size_t>(joint.link)];
      X_WA.translate(joint.p_LJ);
      X_WA.rotate(
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), joint.axis_L.normalized()));
      drawArrow(boundVao, X_WA, 1.5 * length, 1.0 * length, 0.8 * radius, look.jointAxisColor);
    }
  }

  void drawGround(const Program& program, const GroundUniforms& u, const FrameSetup& f,
                  const Eigen::Vector3d& corner, const Eigen::Vector3d& edgeA,
                  const Eigen::Vector3d& edgeB) const {
    glUseProgram(program.id());
    setMat4(u.viewProjection, f.viewProjection);
    setFrameLighting(u.lighting, f);
    setVec3(u.lit, f.groundLit);
    setVec3(u.shadowed, f.groundShadowed);
    setVec3(u.lineLit, f.lineLit);
    setVec3(u.lineShadowed, f.lineShadowed);
    setVec3(u.ground, f.ground);
    setVec3(u.corner, corner);
    setVec3(u.edgeA, edgeA);
    setVec3(u.edgeB, edgeB);
    glUniform1f(u.gridStep, static_cast<float>(f.gridStep));
    glUniform2f(u.gridFade, static_cast<float>(f.gridFade.x()), static_cast<float>(f.gridFade.y()));
    glUniform2f(u.groundFade, static_cast<float>(f.groundFade.x()),
                static_cast<float>(f.groundFade.y()));
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }

  void mainPass(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    const GLuint target = settings.aa == AntiAliasing::Msaa   ? msaaFbo.id()
                          : settings.aa == AntiAliasing::Fxaa ? sceneFbo.id()
                                                              : outputFbo.id();
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, settings.width, settings.height);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, shadowMap.id());

    if (settings.backFaceCulling) glEnable(GL_CULL_FACE);  // a third less time with 4x MSAA
    // The figure first, so that early depth tests spare the ground's and background's shading.
    glUseProgram(meshProgram.id());
    setMat4(meshU.viewProjection, f.viewProjection);
    setFrameLighting(meshU.lighting, f);
    GLuint boundVao = 0;
    for (const DrawItem& item : items) {
      const Eigen::Isometry3d& X_WL_i = X_WL[static_cast<std::size_t>(item.link)];
      drawMeshItem(meshU, boundVao, X_WL_i.matrix() * item.X_LM, X_WL_i.linear() * item.normal_LM,
                   item.color, item.mirrored, item.vao, item.count, item.offsetBytes);
    }
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);

    if (settings.ground) {
      glBindVertexArray(emptyVao.id());
      boundVao = emptyVao.id();
      if (settings.transparentBackground) {  // premultiplied alpha over the cleared (0, 0, 0, 0)
        glEnable(GL_BLEND);
        glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
      }
      // Shadow lookups cost most of the ground's time and llvmpipe does not skip branches: the
      // footprint rectangle gets them, then the whole square without them, pushed back by a
      // polygon offset so that it fills only around the footprint.
      if (settings.shadows) {
        drawGround(groundShadowProgram, groundShadowU, f, f.footprintCorner, f.footprintA,
                   f.footprintB);
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 4.0f);
      }
      const double h = f.groundHalfSize;
      drawGround(groundProgram, groundU, f, f.ground - Eigen::Vector3d(h, h, 0),
                 Eigen::Vector3d(2 * h, 0, 0), Eigen::Vector3d(0, 2 * h, 0));
      glDisable(GL_POLYGON_OFFSET_FILL);
      glDisable(GL_BLEND);
    }

    if (!settings.transparentBackground) {  // wherever nothing was drawn (depth still 1)
      glUseProgram(backgroundProgram.id());
      glBindVertexArray(emptyVao.id());
      boundVao = emptyVao.id();
      glDepthFunc(GL_LEQUAL);
      glDepthMask(GL_FALSE);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
    }

    if (settings.showFrames) framesPass(X_WL, f);
    glBindVertexArray(0);
    glDisable(GL_DEPTH_TEST);
  }

  void resolve() {
    if (settings.aa == AntiAliasing::Msaa) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, msaaFbo.id());
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, outputFbo.id());
      glBlitFramebuffer(0, 0, settings.width, settings.height, 0, 0, settings.width,
                        settings.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    } else if (settings.aa == AntiAliasing::Fxaa) {
      glBindFramebuffer(GL_FRAMEBUFFER, outputFbo.id());
      glViewport(0, 0, settings.width, settings.height);
      glUseProgram(fxaaProgram.id());
      glActiveTexture(GL_TEXTURE0);
      glBindTexture(GL_TEXTURE_2D, sceneColor.id());
      glBindVertexArray(emptyVao.id());
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glBindVertexArray(0);
    }
  }

  void readBack(image::Image& out) {
    if (out.width != settings.width || out.height != settings.height)
      out = image::Image(settings.width, settings.height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, outputFbo.id());
    readPixelsTopDown(out);
    if (settings.transparentBackground) {  // premultiplied (blending, resolve) -> straight alpha
      for (std::size_t i = 0; i < out.rgba.size(); i += 4) {
        const unsigned alpha = out.rgba[i + 3];
        if (alpha == 0 || alpha == 255) continue;
        for (std::size_t c = 0; c < 3; ++c)
          out.rgba[i + c] = static_cast<std::uint8_t>(
              std::min(255u, (out.rgba[i + c] * 255u + alpha / 2) / alpha));
      }
    }
  }

  void draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera, image::Image& out) {
    if (maxLink >= static_cast<int>(X_WL.size()))
      throw std::invalid_argument("render: an instance is on link " + std::to_string(maxLink) +
                                  " but only " + std::to_string(X_WL.size()) +
                                  " link poses were given");
    context.makeCurrent();
    const FrameSetup f = setUpFrame(X_WL, camera);
    if (settings.shadows) shadowPass(X_WL, f);
    mainPass(X_WL, f);
    resolve();
    readBack(out);

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glUseProgram(0);
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR)
      throw EnvironmentError("GL: error " + hex(error) + " while drawing a frame");
  }
};

Renderer::Renderer(const Settings& settings) : impl_(std::make_unique<Impl>(settings)) {}
Renderer::~Renderer() = default;
Renderer::Renderer(Renderer&&) noexcept = default;
Renderer& Renderer::operator=(Renderer&&) noexcept = default;

const Settings& Renderer::settings() const {
  return impl_->settings;
}
const std::string& Renderer::glRenderer() const {
  return impl_->context.glRenderer();
}
const std::string& Renderer::glVersion() const {
  return impl_->context.glVersion();
}

int Renderer::addMesh(const geometry::Mesh& mesh) {
  impl_->context.makeCurrent();
  impl_->meshes.push_back(Impl::upload(mesh));
  return static_cast<int>(impl_->meshes.size()) - 1;
}

void Renderer::setInstances(std::vector<Instance> instances) {
  for (const Instance& instance : instances) {
    if (instance.mesh < 0 || instance.mesh >= static_cast<int>(impl_->meshes.size()))
      throw std::invalid_argument("render: instance of mesh " + std::to_string(instance.mesh) +
                                  ", but " + std::to_string(impl_->meshes.size()) +
                                  " meshes were added");
    if (instance.link < 0)
      throw std::invalid_argument("render: instance on negative link " +
                                  std::to_string(instance.link));
  }
  impl_->instances = std::move(instances);
  impl_->rebuildItems();
}

void Renderer::setStageBounds(const geometry::Bounds& world) {
  impl_->stage = world.empty() ? std::nullopt : std::optional(world);
}

void Renderer::setJointAxes(std::vector<JointAxis> axes) {
  impl_->jointAxes = std::move(axes);
}

geometry::Bounds Renderer::posedBounds(std::span<const Eigen::Isometry3d> X_WL) const {
  return impl_->posedBounds(X_WL);
}

image::Image Renderer::draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera) {
  image::Image out;
  impl_->draw(X_WL, camera, out);
  return out;
}

void Renderer::draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera,
                    image::Image& out) {
  impl_->draw(X_WL, camera, out);
}

}  // namespace articula::render
