#pragma once
// Draws a posed articulated figure into an Image, off-screen, with OpenGL (a GlContext: EGL or
// OSMesa, render/gl_context.hpp).
#include <Eigen/Geometry>
#include <algorithm>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "geometry/mesh.hpp"
#include "image/color.hpp"
#include "image/image.hpp"
#include "image/raster.hpp"
#include "geometry/camera.hpp"
#include "render/gl_context.hpp"
#include "render/passes.hpp"

namespace articula::render {

enum class AntiAliasing {
  None,
  Msaa,  // 4x multisampling (the only count llvmpipe offers) of the figure, within its cover on the
         // image, its samples averaged as it is composited over the single-sample ground
  Fxaa,  // single-sample render, then a fast approximate anti-aliasing pass
};

struct Settings {
  int width = 1280, height = 720;  // pixels
  AntiAliasing aa = AntiAliasing::Msaa;
  // Alpha 0 where nothing is drawn (no background gradient); the ground fades to alpha 0.
  bool transparentBackground = false;
  bool showFrames = false;  // RGB (= xyz) axis triads at each link's body frame, plus joint axes
  // With showFrames: the links whose triads (and joint axes) are drawn, by index; empty: every link.
  std::vector<int> frameLinks{};
  bool shadows = true;      // the figure's shadow from the key light (on the ground and itself)
  bool ground = true;       // a ground plane with a grid (see Renderer::setStageBounds)
  // Meshes wind counter-clockwise seen from outside (geometry/mesh.hpp), so back faces are not
  // drawn (a third less time with MSAA). Turn off for open or inconsistently wound meshes.
  bool backFaceCulling = true;
  GlRequest gl{};  // which GL back end (and device) to draw with; empty = auto
  // What draw() makes of a frame (render/passes.hpp). Depth, ids and normals see the figure's
  // meshes only: the ground, the background and the frame triads are 0 in them.
  PassSet passes{Pass::Color};
  // Levels of detail: each mesh part is drawn at the coarsest of its simplified levels
  // (render/lod.hpp) whose geometric error is at most this many pixels where the part comes
  // nearest the camera (and as many texels on the shadow map). 0 (the default): the meshes as
  // loaded, every triangle, so that frames stay what goldens and earlier versions hold.
  double lodPixels = 0;
  // The figure's depth tested after its shader instead of before (MeshProgram::Options): the same
  // pixels, faster on llvmpipe with MSAA. Empty (the default): exactly there, where the context
  // supports it. For tests and benchmarks that compare the two.
  std::optional<bool> lateDepthTest{};
};

// One frame's passes, each settings().width x height, rows top-down (as image::Image).
struct FrameImages {
  image::Image color;         // Pass::Color: as Renderer::draw's image
  image::DepthImage depth;    // Pass::Depth: planar depth in metres (the distance from the camera's
                              // plane along its view axis, not from its centre), 0 = nothing drawn
  image::Image16 ids;         // Pass::Ids: 1 channel, link i's meshes are i + 1, 0 = nothing drawn
  image::Image16 normals;     // Pass::Normals: 3 channels, the unit normal n of the surface seen
                              // (turned towards the camera on a back face), in the camera frame of
                              // geometry::cameraPose (OpenCV axes: x right, y down, z forward),
                              // each channel round((n * 0.5 + 0.5) * 65535); 0, 0, 0 = nothing drawn
};

// The shortest a frame triad is drawn on the image (see Renderer::setFrameLengths), pixels.
inline constexpr double kMinFramePixels = 16;

// One mesh drawn on one link.
struct Instance {
  int mesh = 0;  // from Renderer::addMesh
  // attachment.link indexes the link poses given to Renderer::draw.
  geometry::MeshAttachment attachment;
};

// A joint's axis, drawn with showFrames as a thin yellow arrow through the joint.
struct JointAxis {
  int link = 0;                                       // the link that the joint moves
  Eigen::Vector3d p_LJ = Eigen::Vector3d::Zero();     // a point on the axis, link frame, metres
  Eigen::Vector3d axis_L = Eigen::Vector3d::UnitZ();  // direction in the link frame, any length > 0
};

// The renderer: one GL context (render/gl_context.hpp), meshes uploaded once, then one draw() per
// frame in which only transforms change. Single-threaded: use it from one thread (the one that
// created it).
//
// The look: linear-space lighting (a warm key light with the shadow, a cool fill, a sky/ground
// hemisphere term, Blinn-Phong specular with Fresnel), sRGB output, a light-grey vertical gradient
// background, a ground plane with a grid that fades out with distance.
class Renderer {
 public:
  // Creates the GL context (createGlContext(settings.gl)) and every GL resource for the settings'
  // size and anti-aliasing. Throws EnvironmentError (prefixed with the back end, e.g. "EGL
  // surfaceless: ...", or "GL: ...") if that fails.
  explicit Renderer(const Settings& settings);
  ~Renderer();
  Renderer(Renderer&&) noexcept;
  Renderer& operator=(Renderer&&) noexcept;

  const Settings& settings() const;
  const std::string& glRenderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  const std::string& glVersion() const;   // GL_VERSION
  // The context drawn with: its back end, device, GL_RENDERER and GL_VERSION.
  const GlContext& context() const;
  // The back ends that auto passed over before it found this one, one line each (e.g.
  // "egl-device: no hardware EGL device (1 software device)"); empty for a named back end.
  const std::vector<std::string>& skippedGlBackends() const;
  // How many of the figure's triangles the last draw() sent through the camera, after the levels
  // of detail were chosen (frame triads not counted).
  std::size_t drawnTriangles() const;
  // Whether the figure's depth is tested after its shader (Settings::lateDepthTest, decided).
  bool lateDepthTest() const;
  // Whether the last draw() copied the ground and background from what an earlier frame drew
  // (with MSAA, when the frame before drew the same ones: a camera that stays put), shading only
  // the shadow's footprint again. The same bytes either way.
  bool groundFromCache() const;

  // Uploads a mesh once; returns its index for Instance::mesh. A mesh with no triangles is allowed
  // (it draws nothing); an index past its part's vertices throws std::invalid_argument.
  int addMesh(const geometry::Mesh& mesh);

  // What to draw: replaces the previous instances. Throws std::invalid_argument for a mesh index
  // that addMesh did not return, a negative link, or, with the ids pass, a link whose id would not
  // fit in 16 bits (link 65535 or more).
  void setInstances(std::vector<Instance> instances);

  // The world bounds of the figure over the whole clip (metres). They place the ground at
  // z = min(0, world.min.z) (world z = 0 is the floor unless the figure reaches below it), size it
  // (it fades out at about four times the bounds' radius) and fit the key light's shadow frustum,
  // so they should not change within a clip. Without it, each frame uses its own posed bounds.
  void setStageBounds(const geometry::Bounds& world);

  // The joint axes to draw with showFrames (none by default).
  void setJointAxes(std::vector<JointAxis> axes);

  // With showFrames, the length of each link's triad, metres, by link index (a joint axis takes its
  // link's); a link without one, or with 0, gets a fifth of the stage's radius (the default for
  // every link). Whatever the length, a triad is drawn at least kMinFramePixels long and its
  // shafts at least about a pixel wide, so a small link's frame stays visible.
  void setFrameLengths(std::vector<double> lengths);

  // World bounds of every instance in the given pose (each mesh's box, transformed: conservative).
  geometry::Bounds posedBounds(std::span<const Eigen::Isometry3d> X_WL) const;

  // Renders one frame's colour: X_WL[i] is link i's pose in the world. Returns settings().width x
  // height RGBA8, rows top-down, straight (not premultiplied) alpha, sRGB-encoded colour. The same
  // input always gives the same bytes. Throws std::invalid_argument if an instance's link has no
  // pose, or if settings().passes has no colour.
  image::Image draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera);

  // The same into `out`, reusing its storage when it already has the settings' size: a frame
  // loop that recycles its images allocates nothing per frame (fresh pages of a new 1280x720
  // image cost more than the read-back itself).
  void draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera, image::Image& out);

  // Renders every pass of settings().passes of one frame into `out`, reusing its images' storage;
  // the images of other passes are left as they are. Colour is drawn as above; depth, ids and
  // normals in one more single-sample pass from the same poses and camera, so a pixel of theirs
  // is never a blend of two surfaces, whatever the colour's anti-aliasing. Throws as above.
  void draw(std::span<const Eigen::Isometry3d> X_WL, const geometry::Camera& camera, FrameImages& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The Blinn-Phong exponent that a glTF roughness in [0, 1] is drawn with: 3 / roughness^4, within
// [2, 2048], so that roughness 0.5 gives 48, the exponent of every part without glTF factors.
inline float shininessOf(float roughness) {
  const float r2 = roughness * roughness;
  return r2 * r2 * 2048.0f <= 3.0f ? 2048.0f : std::max(3.0f / (r2 * r2), 2.0f);
}

// The link colours (image/color.hpp), where the renderer's callers and an instance's colour find
// them.
using image::paletteColor;

// The base colour (linear RGB) a mesh part whose own colour is partColor (MeshPart::color) is
// drawn with, in the order MeshAttachment states.
inline Eigen::Vector3f drawnColor(const geometry::MeshAttachment& attachment,
                                  const std::optional<Eigen::Vector3f>& partColor) {
  return attachment.color          ? *attachment.color
         : partColor               ? *partColor
         : attachment.defaultColor ? *attachment.defaultColor
                                   : paletteColor(attachment.link);
}

}  // namespace articula::render
