#include "render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>

#include <Eigen/SVD>
#include <stdexcept>

#include "geometry/frame_setup.hpp"
#include "image/color.hpp"
#include "render/gl.hpp"
#include "render/gl_context.hpp"
#include "render/gl_objects.hpp"
#include "render/gpu_mesh.hpp"
#include "render/lod.hpp"
#include "render/look.hpp"
#include "render/pixel_cover.hpp"
#include "render/programs.hpp"
#include "render/readback.hpp"
#include "render/targets.hpp"

namespace articula::render {

using geometry::FrameSetup;

namespace {

LightRadiances radiancesOf(const Look& look) {
  return {look.keyRadiance, look.fillRadiance, look.skyAmbient, look.groundAmbient};
}

geometry::GroundLighting groundLightingOf(const Look& look) {
  return {look.keyRadiance, look.fillRadiance, look.skyAmbient, look.groundAlbedo, look.gridLineAlbedo};
}

// The texture unit from which the lit programs sample the shadow map (not kSceneTextureUnit).
constexpr int kShadowMapUnit = 1;
// The texture unit of the material program's base-colour texture.
constexpr int kBaseColorUnit = 2;
// The cells of the figure layer's cover (figureCover), pixels: small enough to follow a
// diagonal link, large enough that a frame clears and composites a few dozen rectangles.
constexpr int kFigureCoverCell = 16;

// One glDrawElements: a mesh part on a link, everything but the link pose resolved in advance.
struct DrawItem {
  GLuint vao = 0;
  int link = 0;
  Eigen::Matrix4d X_LM = Eigen::Matrix4d::Identity();
  Eigen::Matrix3d normal_LM =
      Eigen::Matrix3d::Identity();  // inverse transpose of X_LM's linear part
  Eigen::Vector3f color = Eigen::Vector3f::Ones();
  bool mirrored = false;  // X_LM flips handedness: front faces wind clockwise
  // Drawn with the material program, with this texture (0: the white texel) and surface.
  bool material = false;
  GLuint texture = 0;
  float shininess = kShininess, metallic = 0.0f;
  // Levels of detail (lods[0] is the part itself), the part's sphere in the mesh frame and
  // the largest stretch of X_LM: a level's error in metres is at most error * scale.
  std::vector<LodLevel> lods;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0, scale = 1;
  // This frame's levels: for the camera (colour and the other passes alike, so that ids and depth
  // outline what the colour shows) and for the shadow map.
  std::size_t viewLod = 0, shadowLod = 0;

  GLsizei countOf(std::size_t lod) const { return static_cast<GLsizei>(lods[lod].indexCount); }
  std::size_t offsetOf(std::size_t lod) const { return lods[lod].firstIndex * sizeof(std::uint32_t); }
};

}  // namespace

struct Renderer::Impl {
  std::vector<std::string> skippedGlBackends;  // filled while the context is created
  // Declared before the GL objects: the context outlives every one of them.
  std::unique_ptr<GlContext> context;
  Settings settings;
  Look look;

  MeshProgram meshProgram, axesProgram;
  MeshProgram materialProgram;  // built when an instance first needs it
  Texture whiteTexel;           // the material program's texture for parts without one
  ShadowProgram shadowProgram;
  GroundProgram groundProgram, groundShadowProgram;
  BackgroundProgram backgroundProgram;
  FxaaProgram fxaaProgram;
  CompositeProgram compositeProgram;
  PassesProgram passesProgram;

  std::vector<GpuMesh> meshes;
  GpuMesh shaft, head;   // unit cylinder and cone along +z, centred, for axis triads
  VertexArray emptyVao;  // the ground and full-screen passes make their vertices from gl_VertexID

  ShadowMap shadowMap;
  RenderTargets targets;
  // With MSAA, the ground and background as drawn without the shadow's footprint, kept while the
  // frames draw the same ones (layeredGround).
  GroundCache groundCache;
  std::optional<FrameSetup> groundCachedFor, lastGroundFor;
  bool groundFromCache = false;  // the last frame's
  PassTargets passTargets;

  std::vector<Instance> instances;
  std::vector<DrawItem> items;
  std::size_t drawnTriangles = 0;  // the last frame's, through the camera (chooseLods)
  int maxLink = -1;
  std::optional<geometry::Bounds> stage;
  std::vector<JointAxis> jointAxes;
  std::vector<double> frameLengths;  // by link; 0 or missing: the default
  bool lateDepthTest = false;  // Settings::lateDepthTest, decided (chooseLateDepthTest)
  // What the shadow map was last drawn from (shadowMapHolds); cleared by setInstances.
  bool shadowValid = false;
  std::vector<Eigen::Isometry3d> shadowPoses;
  Eigen::Matrix4d shadowClip = Eigen::Matrix4d::Zero();

  explicit Impl(const Settings& s) : context(createGlContext(s.gl, &skippedGlBackends)), settings(s) {
    if (s.width <= 0 || s.height <= 0)
      throw std::invalid_argument("render: image size must be positive, got " +
                                  std::to_string(s.width) + "x" + std::to_string(s.height));
    lateDepthTest = chooseLateDepthTest();
    // The targets before the programs: the composite program takes their sample count.
    targets = RenderTargets(settings.width, settings.height, settings.aa);
    buildPrograms();
    shaft = uploadMesh(geometry::makeCylinder(1, 1, 16));
    head = uploadMesh(geometry::makeCone(1, 1, 16));
    emptyVao = VertexArray::create();
    shadowMap = ShadowMap(ShadowMap::sizeFor(settings));
    if (settings.passes.anyBesidesColor())
      passTargets = PassTargets(settings.width, settings.height, settings.passes);
    checkGlError("creating the renderer's resources");
  }

  ~Impl() {
    try {
      // GL objects are deleted in this context, not in whichever is current.
      context->makeCurrent();
    } catch (...) {
    }
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  // Settings::lateDepthTest, decided once: by default on llvmpipe with MSAA only. Elsewhere the
  // early test is the fast one: single-sample llvmpipe already skips uncovered pixels with it,
  // and a GPU rejects hidden pixels with it before shading them.
  bool chooseLateDepthTest() const {
    const bool wanted = settings.lateDepthTest.value_or(
        settings.aa == AntiAliasing::Msaa &&
        context->glRenderer().find("llvmpipe") != std::string::npos);
    return wanted && MeshProgram::supportsLateDepthTest();
  }

  // Only the programs that these settings use are built; the others stay empty (false).
  void buildPrograms() {
    const MeshProgram::Shading lit =
        settings.shadows ? MeshProgram::Shading::LitWithShadows : MeshProgram::Shading::Lit;
    meshProgram = MeshProgram("mesh", lit, {.lateDepthTest = lateDepthTest});
    if (settings.showFrames)
      axesProgram =
          MeshProgram("axes", MeshProgram::Shading::Unlit, {.lateDepthTest = lateDepthTest});
    if (settings.shadows) shadowProgram = ShadowProgram("shadow");
    if (settings.ground) {
      groundProgram = GroundProgram("ground", /*shadows=*/false, settings.transparentBackground);
      if (settings.shadows)
        groundShadowProgram =
            GroundProgram("ground shadow", /*shadows=*/true, settings.transparentBackground);
    }
    if (!settings.transparentBackground) backgroundProgram = BackgroundProgram("background");
    if (settings.aa == AntiAliasing::Fxaa) fxaaProgram = FxaaProgram("fxaa");
    if (settings.aa == AntiAliasing::Msaa) compositeProgram = CompositeProgram("composite");
    if (settings.passes.anyBesidesColor()) passesProgram = PassesProgram("passes");

    // Constant uniforms: texture units and the look (glUniform on program 0 is a harmless error,
    // so programs that this variant does not build are skipped).
    meshProgram.use();
    meshProgram.lighting().setShadowMapUnit(kShadowMapUnit);
    meshProgram.lighting().setRadiances(radiancesOf(look));
    if (axesProgram) {
      axesProgram.use();
      axesProgram.lighting().setRadiances(radiancesOf(look));
    }
    for (const GroundProgram* program : {&groundProgram, &groundShadowProgram}) {
      if (!*program) continue;
      program->use();
      program->lighting().setShadowMapUnit(kShadowMapUnit);
      program->setBackground(look.backgroundBottom, look.backgroundTop, settings.width,
                             settings.height);
    }
    if (backgroundProgram) {
      backgroundProgram.use();
      backgroundProgram.setColors(look.backgroundBottom, look.backgroundTop);
    }
    if (fxaaProgram) {
      fxaaProgram.use();
      fxaaProgram.setScene(kSceneTextureUnit, settings.width, settings.height);
    }
    if (compositeProgram) {
      compositeProgram.use();
      compositeProgram.setFigure(kSceneTextureUnit, targets.figureSamples());
    }
    glUseProgram(0);
  }

  void buildMaterialProgram() {
    if (materialProgram) return;
    context->makeCurrent();
    materialProgram = MeshProgram("mesh material",
                                  settings.shadows ? MeshProgram::Shading::LitWithShadows : MeshProgram::Shading::Lit,
                                  {.material = true, .lateDepthTest = lateDepthTest});
    materialProgram.use();
    materialProgram.lighting().setShadowMapUnit(kShadowMapUnit);
    materialProgram.lighting().setRadiances(radiancesOf(look));
    materialProgram.setBaseColorTextureUnit(kBaseColorUnit);
    image::Image white(1, 1);
    std::fill(white.rgba.begin(), white.rgba.end(), std::uint8_t{255});
    whiteTexel = uploadTexture(white);
    glUseProgram(0);
    checkGlError("creating the material program");
  }

  void rebuildItems() {
    items.clear();
    maxLink = -1;
    for (const Instance& instance : instances) {
      const GpuMesh& mesh = meshes[static_cast<std::size_t>(instance.mesh)];
      const geometry::MeshAttachment& attachment = instance.attachment;
      const Eigen::Matrix3d A = attachment.X_LM.linear();
      for (const GpuMesh::Part& part : mesh.parts) {
        if (part.count == 0) continue;
        DrawItem item;
        item.vao = mesh.vao.id();
        item.lods = part.lods;
        item.center = (attachment.X_LM * part.center.cast<double>());
        item.scale = Eigen::JacobiSVD<Eigen::Matrix3d>(A).singularValues()(0);
        item.radius = static_cast<double>(part.radius) * item.scale;
        item.link = attachment.link;
        item.X_LM = attachment.X_LM.matrix();
        item.normal_LM = A.inverse().transpose();
        item.color = drawnColor(attachment, part.color);
        item.mirrored = A.determinant() < 0;
        // A scene's colour wins over everything the file says: such a part is drawn plain.
        item.material = part.material && !attachment.color;
        if (item.material) {
          item.texture = part.texture >= 0 ? mesh.textures[static_cast<std::size_t>(part.texture)].id() : 0;
          item.shininess = shininessOf(part.roughness);
          item.metallic = part.metallic;
        }
        items.push_back(item);
      }
      maxLink = std::max(maxLink, attachment.link);
    }
    // Plain parts first, in their order, then the material ones: one program switch per frame.
    const auto firstMaterial =
        std::stable_partition(items.begin(), items.end(), [](const DrawItem& item) { return !item.material; });
    if (firstMaterial != items.end()) buildMaterialProgram();
  }

  // f(b_M, X_WM) for each instance on a posed link: its mesh's box (model frame) and placement.
  template <typename F>
  void forEachPosedMesh(std::span<const Eigen::Isometry3d> X_WL, F f) const {
    for (const Instance& instance : instances) {
      const geometry::MeshAttachment& attachment = instance.attachment;
      if (attachment.link >= static_cast<int>(X_WL.size())) continue;
      f(meshes[static_cast<std::size_t>(instance.mesh)].bounds,
        Eigen::Affine3d(X_WL[static_cast<std::size_t>(attachment.link)] * attachment.X_LM));
    }
  }

  geometry::Bounds posedBounds(std::span<const Eigen::Isometry3d> X_WL) const {
    geometry::Bounds world;
    forEachPosedMesh(X_WL, [&](const geometry::Bounds& b_M, const Eigen::Affine3d& X_WM) {
      world.extend(geometry::transformedBounds(b_M, X_WM));
    });
    return world;
  }

  FrameSetup setUpFrame(std::span<const Eigen::Isometry3d> X_WL,
                        const geometry::Camera& camera) const {
    geometry::FrameOptions options;
    options.aspect = static_cast<double>(settings.width) / settings.height;
    options.ground = settings.ground;
    options.shadowMapSize = shadowMap.size();
    options.lighting = groundLightingOf(look);
    if (!stage) return geometry::setUpFrame(posedBounds(X_WL), camera, options);
    if (settings.shadows && settings.ground) options.casters = posedBounds(X_WL);
    return geometry::setUpFrame(*stage, camera, options);
  }

  void drawElements(GLuint& boundVao, GLuint vao, GLsizei count, std::size_t offsetBytes) {
    if (vao != boundVao) {
      glBindVertexArray(vao);
      boundVao = vao;
    }
    glDrawElements(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(offsetBytes));
  }

  // Whether the shadow map already holds this frame's: the same link poses and light frustum as
  // the frame that drew it (a held pose under a still camera; the key light follows the camera),
  // and the same instances. Remembers them otherwise, for the next frame.
  bool shadowMapHolds(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    const auto samePoses = [&] {
      if (shadowPoses.size() != X_WL.size()) return false;
      for (std::size_t i = 0; i < X_WL.size(); ++i)
        if (!(shadowPoses[i].matrix().array() == X_WL[i].matrix().array()).all()) return false;
      return true;
    };
    if (shadowValid && shadowClip == f.shadowClip && samePoses()) return true;
    shadowPoses.assign(X_WL.begin(), X_WL.end());
    shadowClip = f.shadowClip;
    shadowValid = true;
    return false;
  }

  void shadowPass(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    glBindFramebuffer(GL_FRAMEBUFFER, shadowMap.framebuffer());
    glViewport(0, 0, shadowMap.size(), shadowMap.size());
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
    shadowProgram.use();
    GLuint boundVao = 0;
    for (const DrawItem& item : items) {
      glFrontFace(item.mirrored ? GL_CW : GL_CCW);
      shadowProgram.setLightModelViewProjection(
          f.shadowClip * X_WL[static_cast<std::size_t>(item.link)].matrix() * item.X_LM);
      drawElements(boundVao, item.vao, item.countOf(item.shadowLod), item.offsetOf(item.shadowLod));
    }
    glFrontFace(GL_CCW);
    glCullFace(GL_BACK);
    glDisable(GL_CULL_FACE);
    glDisable(GL_POLYGON_OFFSET_FILL);
  }

  void drawMeshItem(const MeshProgram& program, GLuint& boundVao, const Eigen::Matrix4d& X_WM,
                    const Eigen::Matrix3d& normalMatrix, const Eigen::Vector3f& color,
                    bool mirrored, GLuint vao, GLsizei count, std::size_t offset) {
    program.setModel(X_WM);
    program.setNormalMatrix(normalMatrix);
    program.setBaseColor(color);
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
      drawMeshItem(axesProgram, boundVao, X_WM, normal, color, false, mesh->vao.id(),
                   mesh->parts[0].count, 0);
    }
  }

  bool showsFrameOf(int link) const {
    const std::vector<int>& only = settings.frameLinks;
    return only.empty() || std::find(only.begin(), only.end(), link) != only.end();
  }

  // A triad's length and shaft radius at p_W: the link's length, or the default, but at least
  // kMinFramePixels on the image there (and shafts about a pixel wide at least).
  std::pair<double, double> triadSize(int link, const Eigen::Vector3d& p_W, const FrameSetup& f) const {
    const std::size_t i = static_cast<std::size_t>(link);
    double length = i < frameLengths.size() && frameLengths[i] > 0 ? frameLengths[i] : 0.2 * f.stageRadius;
    // Metres per pixel at p_W: clip w over the projection's y scale (the norm of the
    // view-projection's y row, the view being a rotation) times half the image height. w is the
    // depth in perspective and 1 in an orthographic view.
    const double w = f.viewProjection.row(3).dot(p_W.homogeneous());
    const double yScale = f.viewProjection.row(1).head<3>().norm();
    const double metresPerPixel = std::abs(w) / (yScale * 0.5 * settings.height);
    length = std::max(length, kMinFramePixels * metresPerPixel);
    return {length, std::max(0.04 * length, 0.6 * metresPerPixel)};
  }

  void framesPass(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    glClear(GL_DEPTH_BUFFER_BIT);  // on top of the figure: frames are usually inside it
    axesProgram.use();
    axesProgram.setViewProjection(f.viewProjection);
    axesProgram.lighting().setFrame(f, shadowMap.size());
    GLuint boundVao = 0;
    // z -> x, z -> y, z -> z
    const std::array<Eigen::Matrix3d, 3> toAxis = {
        Eigen::AngleAxisd(0.5 * std::numbers::pi, Eigen::Vector3d::UnitY()).toRotationMatrix(),
        Eigen::AngleAxisd(-0.5 * std::numbers::pi, Eigen::Vector3d::UnitX()).toRotationMatrix(),
        Eigen::Matrix3d::Identity()};
    for (std::size_t l = 0; l < X_WL.size(); ++l) {
      if (!showsFrameOf(static_cast<int>(l))) continue;
      const auto [length, radius] = triadSize(static_cast<int>(l), X_WL[l].translation(), f);
      for (std::size_t a = 0; a < 3; ++a) {
        Eigen::Isometry3d X_WA = X_WL[l];
        X_WA.rotate(toAxis[a]);
        drawArrow(boundVao, X_WA, length, 0, radius, look.axisColors[a]);
      }
    }
    for (const JointAxis& joint : jointAxes) {
      if (joint.link < 0 || joint.link >= static_cast<int>(X_WL.size()) ||
          joint.axis_L.norm() < 1e-12 || !showsFrameOf(joint.link))
        continue;
      Eigen::Isometry3d X_WA = X_WL[static_cast<std::size_t>(joint.link)];
      X_WA.translate(joint.p_LJ);
      X_WA.rotate(
          Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), joint.axis_L.normalized()));
      const auto [length, radius] = triadSize(joint.link, X_WA.translation(), f);
      drawArrow(boundVao, X_WA, 1.5 * length, 1.0 * length, 0.8 * radius, look.jointAxisColor);
    }
  }

  void drawGround(const GroundProgram& program, const FrameSetup& f, const Eigen::Vector3d& corner,
                  const Eigen::Vector3d& edgeA, const Eigen::Vector3d& edgeB) const {
    program.use();
    program.setFrame(f, shadowMap.size());
    program.setRectangle(corner, edgeA, edgeB);
    glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  }

  // Where the figure can be on the image, in GL's pixels (from the bottom left): the cells that
  // each mesh's posed box covers, padded by two pixels (pixel_cover.hpp). The whole image when a
  // corner is behind the camera, or with frame triads (they reach past the figure); empty when it
  // has no meshes. A diagonal arm covers a third of its bounding rectangle or less, and the layer's
  // clear and composite cost as many pixels as they touch.
  std::vector<PixelRect> figureCover(std::span<const Eigen::Isometry3d> X_WL,
                                     const FrameSetup& f) const {
    const std::vector<PixelRect> whole{{0, 0, settings.width, settings.height}};
    if (settings.showFrames) return whole;
    std::vector<ProjectedBox> boxes;
    bool behindCamera = false;
    forEachPosedMesh(X_WL, [&](const geometry::Bounds& b_M, const Eigen::Affine3d& X_WM) {
      if (b_M.empty() || behindCamera) return;
      const Eigen::Matrix4d clip_M = f.viewProjection * X_WM.matrix();
      const std::array<Eigen::Vector3d, 8> c_M = geometry::corners(b_M);
      ProjectedBox& box = boxes.emplace_back();
      for (std::size_t i = 0; i < c_M.size(); ++i) {
        const Eigen::Vector4d p = clip_M * c_M[i].homogeneous();
        behindCamera = behindCamera || !(p.w() > 1e-9);
        box[i] = {(0.5 * p.x() / p.w() + 0.5) * settings.width,
                  (0.5 * p.y() / p.w() + 0.5) * settings.height};
      }
    });
    if (behindCamera) return whole;
    return coverOfBoxes(boxes, settings.width, settings.height, kFigureCoverCell, 2.0);
  }

  void figurePass(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    if (settings.backFaceCulling) glEnable(GL_CULL_FACE);  // a third less time with 4x MSAA
    meshProgram.use();
    meshProgram.setViewProjection(f.viewProjection);
    meshProgram.lighting().setFrame(f, shadowMap.size());
    GLuint boundVao = 0;
    bool materialInUse = false;
    GLuint boundTexture = 0;
    for (const DrawItem& item : items) {
      if (item.material && !materialInUse) {  // items are sorted: the plain ones came first
        materialInUse = true;
        materialProgram.use();
        materialProgram.setViewProjection(f.viewProjection);
        materialProgram.lighting().setFrame(f, shadowMap.size());
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kBaseColorUnit));
      }
      const Eigen::Isometry3d& X_WL_i = X_WL[static_cast<std::size_t>(item.link)];
      if (item.material) {
        const GLuint texture = item.texture != 0 ? item.texture : whiteTexel.id();
        if (texture != boundTexture) {
          glBindTexture(GL_TEXTURE_2D, texture);
          boundTexture = texture;
        }
        materialProgram.setSurface(item.shininess, item.metallic);
      }
      drawMeshItem(item.material ? materialProgram : meshProgram, boundVao, X_WL_i.matrix() * item.X_LM,
                   X_WL_i.linear() * item.normal_LM, item.color, item.mirrored, item.vao,
                   item.countOf(item.viewLod), item.offsetOf(item.viewLod));
    }
    if (materialInUse) {
      glBindTexture(GL_TEXTURE_2D, 0);
      glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kShadowMapUnit));
    }
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
  }

  // The ground and the background. Shadow lookups cost most of the ground's time and llvmpipe
  // does not skip branches: the footprint rectangle, where the figure's shadow can fall, gets
  // them, then the whole square without them, pushed back by a polygon offset so that it fills
  // only around the footprint, then the background wherever nothing was drawn.
  void groundAndBackgroundPass(const FrameSetup& f) {
    if (settings.transparentBackground) blendPremultiplied();  // over the cleared (0, 0, 0, 0)
    footprintPass(f);
    glDisable(GL_BLEND);
    groundSquareAndBackground(f);
  }

  // The footprint rectangle with the shadow's lookups, when there is a ground and a shadow.
  void footprintPass(const FrameSetup& f) {
    if (!settings.ground || !settings.shadows) return;
    glBindVertexArray(emptyVao.id());
    drawGround(groundShadowProgram, f, f.footprintCorner, f.footprintA, f.footprintB);
  }

  void groundSquareAndBackground(const FrameSetup& f) {
    if (settings.ground) {
      glBindVertexArray(emptyVao.id());
      if (settings.transparentBackground) blendPremultiplied();
      if (settings.shadows) {  // behind the footprint, if there is one (the same depth either way)
        glEnable(GL_POLYGON_OFFSET_FILL);
        glPolygonOffset(1.0f, 4.0f);
      }
      const double h = f.groundHalfSize;
      drawGround(groundProgram, f, f.ground - Eigen::Vector3d(h, h, 0),
                 Eigen::Vector3d(2 * h, 0, 0), Eigen::Vector3d(0, 2 * h, 0));
      glDisable(GL_POLYGON_OFFSET_FILL);
      glDisable(GL_BLEND);
    }

    if (!settings.transparentBackground) {  // wherever nothing was drawn (depth still 1)
      backgroundProgram.use();
      glBindVertexArray(emptyVao.id());
      glDepthFunc(GL_LEQUAL);
      glDepthMask(GL_FALSE);
      glDrawArrays(GL_TRIANGLES, 0, 3);
      glDepthMask(GL_TRUE);
      glDepthFunc(GL_LESS);
    }
  }

  static void blendPremultiplied() {
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  }

  // Whether two frames draw the same ground and background: the camera, and everything of the
  // ground that its program takes (the background's colours and the image size are the
  // renderer's own).
  static bool sameGround(const FrameSetup& a, const FrameSetup& b) {
    return a.viewProjection == b.viewProjection && a.ground == b.ground &&
           a.groundHalfSize == b.groundHalfSize && a.gridStep == b.gridStep &&
           a.gridFade == b.gridFade && a.groundFade == b.groundFade &&
           a.groundLit == b.groundLit && a.groundShadowed == b.groundShadowed &&
           a.lineLit == b.lineLit && a.lineShadowed == b.lineShadowed;
  }

  // With MSAA, the ground and background into the output (bound, viewport set). The automatic
  // camera stays put over a clip, and so do they but for the shadow's footprint: when the frame
  // before drew the same ones, they are drawn once into the cache, and from then on copied from
  // it, with only the footprint shaded again over the copy. The same bytes as drawing them:
  // outside the footprint the cache holds what the square and background leave there; inside, the
  // footprint is written over it as it was over the cleared target (blended over (0, 0, 0, 0), a
  // transparent one's premultiplied colour is itself). Two frames alike before the cache is made:
  // a moving camera, or a still, pays nothing for it.
  void layeredGround(const FrameSetup& f, GLbitfield clear) {
    const bool likeTheLast = lastGroundFor && sameGround(*lastGroundFor, f);
    lastGroundFor = f;
    groundFromCache = likeTheLast;
    if (!likeTheLast) {
      glClear(clear);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      groundAndBackgroundPass(f);
      return;
    }
    if (!groundCachedFor || !sameGround(*groundCachedFor, f)) {
      if (!groundCache) {
        groundCache = GroundCache(settings.width, settings.height);
        bindShadowMap();  // making a texture binds it, and unbinds what that unit held
      }
      glBindFramebuffer(GL_FRAMEBUFFER, groundCache.framebuffer());
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
      glEnable(GL_DEPTH_TEST);
      glDepthFunc(GL_LESS);
      groundSquareAndBackground(f);
      groundCachedFor = f;
      glBindFramebuffer(GL_FRAMEBUFFER, targets.ground());
    }
    glClear(GL_DEPTH_BUFFER_BIT);  // for the footprint; the colour is all the copy's
    // A blit of the same size and format is a copy, the same bytes; llvmpipe makes it a memcpy on
    // this thread, which costs its rasteriser threads nothing.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, groundCache.framebuffer());
    glBlitFramebuffer(0, 0, settings.width, settings.height, 0, 0, settings.width, settings.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.ground());
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    footprintPass(f);  // unblended: over the cleared target, blending it gave the same bytes
  }

  // The figure layer over the ground and background, within `cover` (rectangles that do not
  // overlap: each pixel is blended once).
  void compositePass(std::span<const PixelRect> cover) {
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_SCISSOR_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    compositeProgram.use();
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kSceneTextureUnit));
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, targets.figureSamplesTexture());
    glBindVertexArray(emptyVao.id());
    for (const PixelRect& rect : cover) {
      glScissor(rect.x, rect.y, rect.width, rect.height);
      glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
    glDisable(GL_BLEND);
    glDisable(GL_SCISSOR_TEST);
  }

  void bindShadowMap() const {
    glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + kShadowMapUnit));
    glBindTexture(GL_TEXTURE_2D, shadowMap.texture());
  }

  void mainPass(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    bindShadowMap();
    glViewport(0, 0, settings.width, settings.height);
    glClearColor(0, 0, 0, 0);
    // An opaque background is drawn wherever nothing else is, so every sample's colour is written
    // this frame: only depth needs clearing (a full-size memset fewer).
    const GLbitfield clear =
        settings.transparentBackground ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_DEPTH_BUFFER_BIT;
    if (targets.layered())
      layeredPasses(X_WL, f, clear);
    else
      singleSamplePasses(X_WL, f, clear);
    glBindVertexArray(0);
    glDisable(GL_DEPTH_TEST);
  }

  // No AA or FXAA: everything into one target, the figure first, so that early depth tests spare
  // the ground's and background's shading.
  void singleSamplePasses(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f, GLbitfield clear) {
    glBindFramebuffer(GL_FRAMEBUFFER, targets.scene());
    glClear(clear);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    figurePass(X_WL, f);
    groundAndBackgroundPass(f);
    if (settings.showFrames) framesPass(X_WL, f);
  }

  // MSAA: the ground and background single-sample into the output, the figure alone multisampled
  // into its layer within its cover, and the layer composited over the output. The ground comes
  // first: llvmpipe finishes everything drawn so far before it samples a texture that was drawn
  // into (lp_state_sampler.c), so the first draw that samples the shadow map waits for the shadow
  // pass. When that draw is the ground's, llvmpipe's threads rasterise the ground while this
  // thread sets up the figure's triangles; after the figure, they had nothing to do meanwhile.
  void layeredPasses(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f, GLbitfield clear) {
    glBindFramebuffer(GL_FRAMEBUFFER, targets.ground());
    layeredGround(f, clear);
    const std::vector<PixelRect> cover = figureCover(X_WL, f);
    if (cover.empty()) return;
    glBindFramebuffer(GL_FRAMEBUFFER, targets.scene());
    glEnable(GL_SCISSOR_TEST);
    for (const PixelRect& rect : cover) {  // the layer is transparent around the figure
      glScissor(rect.x, rect.y, rect.width, rect.height);
      glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }
    glDisable(GL_SCISSOR_TEST);  // the figure's samples are all within its cover
    figurePass(X_WL, f);
    if (settings.showFrames) framesPass(X_WL, f);
    glBindFramebuffer(GL_FRAMEBUFFER, targets.ground());
    compositePass(cover);
  }

  void readBack(image::Image& out) {
    if (out.width != settings.width || out.height != settings.height)
      out = image::Image(settings.width, settings.height);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, targets.output());
    readPixelsTopDown(out);
    if (settings.transparentBackground) unpremultiplyAlpha(out);
  }

  // Depth, ids and normals: the figure's items again, single-sample, into their own targets.
  void passesPass(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f,
                  const geometry::Camera& camera) {
    passTargets.bindAndClear();
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    if (settings.backFaceCulling) glEnable(GL_CULL_FACE);
    passesProgram.use();
    passesProgram.setView(geometry::viewMatrix(camera), f.viewProjection);
    GLuint boundVao = 0;
    for (const DrawItem& item : items) {
      const Eigen::Isometry3d& X_WL_i = X_WL[static_cast<std::size_t>(item.link)];
      passesProgram.setModel(X_WL_i.matrix() * item.X_LM);
      passesProgram.setNormalMatrix(X_WL_i.linear() * item.normal_LM);
      passesProgram.setId(static_cast<unsigned>(item.link) + 1);
      glFrontFace(item.mirrored ? GL_CW : GL_CCW);
      drawElements(boundVao, item.vao, item.countOf(item.viewLod), item.offsetOf(item.viewLod));
    }
    glFrontFace(GL_CCW);
    glDisable(GL_CULL_FACE);
    glBindVertexArray(0);
    glDisable(GL_DEPTH_TEST);
  }

  void readBackPasses(FrameImages& out) {
    const int w = settings.width, h = settings.height;
    glBindFramebuffer(GL_READ_FRAMEBUFFER, passTargets.framebuffer());
    if (settings.passes.has(Pass::Depth)) {
      out.depth.resize(w, h, 1);
      readPixelsTopDown(PassTargets::kDepthAttachment, GL_RED, GL_FLOAT, out.depth);
    }
    if (settings.passes.has(Pass::Ids)) {
      out.ids.resize(w, h, 1);
      readPixelsTopDown(PassTargets::kIdsAttachment, GL_RED_INTEGER, GL_UNSIGNED_SHORT, out.ids);
    }
    if (settings.passes.has(Pass::Normals)) {
      out.normals.resize(w, h, 3);
      readPixelsTopDown(PassTargets::kNormalsAttachment, GL_RGB, GL_UNSIGNED_SHORT, out.normals);
    }
  }

  void checkPoses(std::span<const Eigen::Isometry3d> X_WL) const {
    if (maxLink >= static_cast<int>(X_WL.size()))
      throw std::invalid_argument("render: an instance is on link " + std::to_string(maxLink) +
                                  " but only " + std::to_string(X_WL.size()) +
                                  " link poses were given");
  }

  // Each item's coarsest level whose error stays within settings.lodPixels on the image and
  // within as many texels on the shadow map, measured where the part comes nearest.
  void chooseLods(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    drawnTriangles = 0;
    for (DrawItem& item : items) {
      item.viewLod = item.shadowLod = 0;
      if (settings.lodPixels > 0 && item.lods.size() > 1) {
        const Eigen::Vector3d c = X_WL[static_cast<std::size_t>(item.link)] * item.center;
        const double maxPixels = settings.lodPixels / item.scale;  // the levels' errors are in model units
        item.viewLod = chooseLod(item.lods, pixelsPerUnit(f.viewProjection, settings.width, settings.height, c, item.radius),
                                 maxPixels);
        item.shadowLod = chooseLod(item.lods, pixelsPerUnit(f.shadowClip, shadowMap.size(), shadowMap.size(), c, item.radius),
                                   maxPixels);
      }
      drawnTriangles += item.lods[item.viewLod].indexCount / 3;
    }
  }

  void drawColorPasses(std::span<const Eigen::Isometry3d> X_WL, const FrameSetup& f) {
    if (settings.shadows && !shadowMapHolds(X_WL, f)) shadowPass(X_WL, f);
    mainPass(X_WL, f);
    targets.resolve(fxaaProgram, emptyVao.id());
  }

  void finishFrame() {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glUseProgram(0);
    checkGlError("drawing a frame");
  }

  void draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera, image::Image& out) {
    groundFromCache = false;  // until layeredGround says otherwise
    if (!settings.passes.has(Pass::Color))
      throw std::invalid_argument("render: draw(image) draws colour, which these settings leave out");
    checkPoses(X_WL);
    context->makeCurrent();
    const FrameSetup f = setUpFrame(X_WL, camera);
    chooseLods(X_WL, f);
    drawColorPasses(X_WL, f);
    readBack(out);
    finishFrame();
  }

  void draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera, FrameImages& out) {
    groundFromCache = false;
    checkPoses(X_WL);
    context->makeCurrent();
    const FrameSetup f = setUpFrame(X_WL, camera);
    chooseLods(X_WL, f);
    const bool color = settings.passes.has(Pass::Color), others = settings.passes.anyBesidesColor();
    // Everything is drawn before anything is read back: a read-back waits for the rasteriser, and
    // llvmpipe rasterises the colour on its threads while this one sets up the other passes.
    if (color) drawColorPasses(X_WL, f);
    if (others) passesPass(X_WL, f, camera);
    if (color) readBack(out.color);
    if (others) readBackPasses(out);
    finishFrame();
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
  return impl_->context->glRenderer();
}
bool Renderer::groundFromCache() const { return impl_->groundFromCache; }
bool Renderer::lateDepthTest() const {
  return impl_->lateDepthTest;
}
const std::string& Renderer::glVersion() const {
  return impl_->context->glVersion();
}
const GlContext& Renderer::context() const {
  return *impl_->context;
}
std::size_t Renderer::drawnTriangles() const {
  return impl_->drawnTriangles;
}
const std::vector<std::string>& Renderer::skippedGlBackends() const {
  return impl_->skippedGlBackends;
}

int Renderer::addMesh(const geometry::Mesh& mesh) {
  impl_->context->makeCurrent();
  impl_->meshes.push_back(uploadMesh(mesh, impl_->settings.lodPixels > 0));
  return static_cast<int>(impl_->meshes.size()) - 1;
}

void Renderer::setInstances(std::vector<Instance> instances) {
  for (const Instance& instance : instances) {
    if (instance.mesh < 0 || instance.mesh >= static_cast<int>(impl_->meshes.size()))
      throw std::invalid_argument("render: instance of mesh " + std::to_string(instance.mesh) +
                                  ", but " + std::to_string(impl_->meshes.size()) +
                                  " meshes were added");
    if (instance.attachment.link < 0)
      throw std::invalid_argument("render: instance on negative link " +
                                  std::to_string(instance.attachment.link));
    if (impl_->settings.passes.has(Pass::Ids) && instance.attachment.link >= 65535)
      throw std::invalid_argument("render: the ids pass has 16 bits: link " +
                                  std::to_string(instance.attachment.link) + " has no id");
  }
  impl_->instances = std::move(instances);
  impl_->rebuildItems();
  impl_->shadowValid = false;
}

void Renderer::setStageBounds(const geometry::Bounds& world) {
  impl_->stage = world.empty() ? std::nullopt : std::optional(world);
}

void Renderer::setJointAxes(std::vector<JointAxis> axes) {
  impl_->jointAxes = std::move(axes);
}

void Renderer::setFrameLengths(std::vector<double> lengths) {
  impl_->frameLengths = std::move(lengths);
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

void Renderer::draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera,
                    FrameImages& out) {
  impl_->draw(X_WL, camera, out);
}

}  // namespace articula::render
