// The renderer on the real llvmpipe context: background, figure, shadow, transparency,
// anti-aliasing, frame triads, orientation, colour rules, determinism. Renders are small (320x240)
// and written to build/.../test_output/render/*.pam for inspection.
#include "render/renderer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "common/error.hpp"
#include "render/render_test_support.hpp"
#include "support/paths.hpp"

namespace articula::render {
namespace {

using test::meanValue;
using test::pixel;
using test::writeImage;

constexpr int kWidth = 320, kHeight = 240;

Settings smallSettings() {
  Settings s;
  s.width = kWidth;
  s.height = kHeight;
  s.gl = test::requestedGl();  // ARTICULA_GL: the back end CI runs these tests on
  return s;
}

// A 0.4 x 0.4 x 0.8 box standing on the ground at the origin (link 0), on a stage that reaches
// one metre around it, seen by the automatic camera.
struct BoxScene {
  std::vector<Eigen::Isometry3d> X_WL{Eigen::Isometry3d::Identity()};
  geometry::Bounds stage;
  geometry::Camera camera;
  BoxScene() {
    stage.extend(Eigen::Vector3d(-1, -1, 0));
    stage.extend(Eigen::Vector3d(1, 1, 0.8));
    camera = test::framedCamera(stage, kWidth, kHeight);
  }
  void addTo(Renderer& r, std::optional<Eigen::Vector3f> color = std::nullopt) const {
    const int box = r.addMesh(geometry::makeBox({0.4, 0.4, 0.8}));
    Instance instance;
    instance.mesh = box;
    instance.attachment.X_LM = Eigen::Translation3d(0, 0, 0.4);
    instance.attachment.color = color;
    r.setInstances({instance});
    r.setStageBounds(stage);
  }
};

image::Image renderBox(const Settings& settings,
                       std::optional<Eigen::Vector3f> color = std::nullopt) {
  Renderer r(settings);
  BoxScene scene;
  scene.addTo(r, color);
  return r.draw(scene.X_WL, scene.camera);
}

TEST(Renderer, ReportsLlvmpipe) {
  Renderer r(smallSettings());
  EXPECT_NE(r.glRenderer().find("llvmpipe"), std::string::npos) << r.glRenderer();
  EXPECT_EQ(r.settings().width, kWidth);
}

TEST(Renderer, BackgroundCornersAreNeutralLightGreyAndTheFigureIsNot) {
  Renderer r(smallSettings());
  BoxScene scene;
  const image::Image empty = r.draw(scene.X_WL, scene.camera);  // no instances yet
  scene.addTo(r);
  const image::Image image = r.draw(scene.X_WL, scene.camera);
  writeImage(image, "box");
  ASSERT_EQ(image.width, kWidth);
  ASSERT_EQ(image.height, kHeight);
  for (const int x : {0, kWidth - 1}) {
    const auto p = pixel(image, x, 0);
    EXPECT_NEAR(p[0], 241, 3) << "top corner " << x;  // the gradient's top colour, sRGB 0.945
    EXPECT_NEAR(p[1], p[0], 2);
    EXPECT_NEAR(p[2], p[0], 3);
    EXPECT_EQ(p[3], 255);
  }
  // The box's middle lands near the image centre (the camera frames the stage's centre) and is
  // clearly not background.
  const Eigen::Vector2d c =
      projectToImage(scene.camera, kWidth, kHeight, Eigen::Vector3d(0, 0, 0.4));
  const int cx = static_cast<int>(c.x()), cy = static_cast<int>(c.y());
  EXPECT_GT(test::maxChannelDifference(image, empty, cx, cy), 40);
  EXPECT_EQ(pixel(image, cx, cy)[3], 255);
  // Far corners of the frame do not change when the figure appears, apart from its shadow.
  EXPECT_EQ(pixel(image, 0, 0), pixel(empty, 0, 0));
}

// The key light comes from keyLightDirection(camera): the shadow of the box's upper part falls
// along -direction onto z = 0. A ground point there is darker than the mirrored point on the lit
// side; without shadows both are alike.
TEST(Renderer, ShadowDarkensTheGroundWhereTheLightPredictsIt) {
  BoxScene scene;
  const Eigen::Vector3d l = keyLightDirection(scene.camera);
  ASSERT_GT(l.z(), 0.3);
  const Eigen::Vector3d caster(0, 0, 0.7);
  const Eigen::Vector3d shadowed = caster - l * (caster.z() / l.z());
  const Eigen::Vector3d lit(-shadowed.x(), -shadowed.y(), 0);  // across the box, towards the light
  const Eigen::Vector2d ps = projectToImage(scene.camera, kWidth, kHeight, shadowed);
  const Eigen::Vector2d pl = projectToImage(scene.camera, kWidth, kHeight, lit);
  ASSERT_TRUE(ps.x() > 3 && ps.y() > 3 && ps.x() < kWidth - 3 && ps.y() < kHeight - 3)
      << ps.transpose();
  ASSERT_TRUE(pl.x() > 3 && pl.y() > 3 && pl.x() < kWidth - 3 && pl.y() < kHeight - 3)
      << pl.transpose();

  const image::Image withShadow = renderBox(smallSettings());
  Settings noShadow = smallSettings();
  noShadow.shadows = false;
  const image::Image without = renderBox(noShadow);
  writeImage(withShadow, "shadow_on");
  writeImage(without, "shadow_off");
  const auto at = [](const image::Image& im, const Eigen::Vector2d& p) {
    return meanValue(im, static_cast<int>(p.x()), static_cast<int>(p.y()));
  };
  EXPECT_LT(at(withShadow, ps), 0.8 * at(withShadow, pl)) << "shadow at " << ps.transpose();
  EXPECT_NEAR(at(without, ps), at(without, pl), 0.06 * at(without, pl));
  EXPECT_NEAR(at(withShadow, pl), at(without, pl), 2.0) << "the lit side is not shadowed";
}

TEST(Renderer, TransparentBackgroundHasAlphaZeroAroundAnOpaqueFigure) {
  Settings s = smallSettings();
  s.transparentBackground = true;
  s.ground = false;
  const image::Image image = renderBox(s);
  writeImage(image, "transparent");
  for (const auto& [x, y] :
       {std::pair{0, 0}, {kWidth - 1, 0}, {0, kHeight - 1}, {kWidth - 1, kHeight - 1}})
    EXPECT_EQ(pixel(image, x, y)[3], 0) << x << ", " << y;
  BoxScene scene;
  const Eigen::Vector2d c =
      projectToImage(scene.camera, kWidth, kHeight, Eigen::Vector3d(0, 0, 0.4));
  EXPECT_EQ(pixel(image, static_cast<int>(c.x()), static_cast<int>(c.y()))[3], 255);
  // Straight alpha: a half-covered edge pixel keeps the figure's colour, not a darkened one.
  int partial = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    const int a = image.rgba[i + 3];
    if (a > 40 && a < 215) {
      ++partial;
      EXPECT_GT(std::max({image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]}), 60)
          << "premultiplied?";
    }
  }
  EXPECT_GT(partial, 10) << "MSAA gives partial coverage on the silhouette";
}

TEST(Renderer, TransparentBackgroundKeepsTheGroundAndFadesIt) {
  Settings s = smallSettings();
  s.transparentBackground = true;
  const image::Image image = renderBox(s);
  writeImage(image, "transparent_ground");
  EXPECT_EQ(pixel(image, 0, 0)[3], 0);                       // sky
  EXPECT_EQ(pixel(image, kWidth / 2, kHeight - 1)[3], 255);  // ground in front of the figure
}

// Orthographic view straight at one face of a box turned 10 degrees about the view axis, with no
// shadow or ground: without anti-aliasing every pixel is either the background or the face;
// with MSAA (and FXAA) the slanted edges get values in between.
struct EdgeCounts {
  int intermediate = 0;
  int between = 0;  // intermediate and, per channel, between background and face
};
EdgeCounts countEdges(AntiAliasing aa, const std::string& name) {
  Settings s = smallSettings();
  s.aa = aa;
  s.shadows = false;
  s.ground = false;
  Renderer r(s);
  geometry::Camera camera;
  camera.projection = geometry::Camera::Projection::Orthographic;
  camera.position = {5, 0, 0.4};
  camera.target = {0, 0, 0.4};
  camera.orthoHeight = 1.5;
  const std::vector<Eigen::Isometry3d> X_WL{Eigen::Isometry3d::Identity()};
  const image::Image background = r.draw(X_WL, camera);
  Instance box;
  box.mesh = r.addMesh(geometry::makeBox({0.8, 0.8, 0.8}));
  box.attachment.X_LM = Eigen::Translation3d(0, 0, 0.4) *
                        Eigen::AngleAxisd(10 * std::numbers::pi / 180, Eigen::Vector3d::UnitX());
  box.attachment.color = Eigen::Vector3f(0.05f, 0.1f, 0.5f);
  r.setInstances({box});
  const image::Image image = r.draw(X_WL, camera);
  writeImage(image, name);
  const auto face = pixel(image, kWidth / 2, kHeight / 2);
  EdgeCounts counts;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const auto p = pixel(image, x, y), b = pixel(background, x, y);
      bool isBackground = true, isFace = true, inBetween = true;
      for (std::size_t c = 0; c < 3; ++c) {
        isBackground = isBackground && std::abs(p[c] - b[c]) <= 2;
        isFace = isFace && std::abs(p[c] - face[c]) <= 2;
        inBetween =
            inBetween && p[c] >= std::min(b[c], face[c]) - 2 && p[c] <= std::max(b[c], face[c]) + 2;
      }
      if (!isBackground && !isFace) {
        ++counts.intermediate;
        counts.between += inBetween ? 1 : 0;
      }
    }
  return counts;
}

TEST(Renderer, MsaaGivesIntermediateEdgeValuesAndNoneDoesNot) {
  const EdgeCounts none = countEdges(AntiAliasing::None, "edges_none");
  const EdgeCounts msaa = countEdges(AntiAliasing::Msaa, "edges_msaa");
  EXPECT_EQ(none.intermediate, 0);
  // The face is 160 pixels wide: four slanted edges of ~160 pixels, most partly covered.
  EXPECT_GT(msaa.intermediate, 300);
  EXPECT_GE(msaa.between, msaa.intermediate * 95 / 100);
}

// A dense sphere (small triangles: many 4x4 blocks only partly covered) sunk into a tilted box
// (an intersection curve, where the depth test must be per sample), beside a vertex-coloured
// box (the material program), with or without frame triads (the axes program; with them the
// MSAA layer covers the whole image). `extra` are more instances (of meshes added here).
image::Image renderIntersecting(Settings s, const char* name, bool triads,
                                const std::vector<geometry::Mesh>& extra = {}) {
  s.showFrames = triads;
  Renderer r(s);
  if (s.lateDepthTest) {
    EXPECT_EQ(r.lateDepthTest(), *s.lateDepthTest) << name;
  }
  BoxScene scene;
  geometry::Mesh coloured = geometry::makeBox({0.3, 0.3, 0.3});
  coloured.parts[0].colors.assign(coloured.parts[0].positions.size(),
                                  Eigen::Vector3f(0.2f, 0.7f, 0.3f));
  std::vector<Instance> instances(3);
  instances[0].mesh = r.addMesh(geometry::makeSphere(0.3, 96, 48));
  instances[0].attachment.X_LM = Eigen::Translation3d(0, 0, 0.55);
  instances[1].mesh = r.addMesh(geometry::makeBox({0.5, 0.5, 0.5}));
  instances[1].attachment.X_LM =
      Eigen::Translation3d(0, 0, 0.3) * Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized());
  instances[2].mesh = r.addMesh(coloured);
  instances[2].attachment.X_LM =
      Eigen::Translation3d(0.55, -0.3, 0.15) * Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ());
  for (const geometry::Mesh& mesh : extra) instances.push_back(Instance{r.addMesh(mesh), {}});
  r.setInstances(instances);
  r.setStageBounds(scene.stage);
  const image::Image image = r.draw(scene.X_WL, scene.camera);
  writeImage(image, name);
  return image;
}

TEST(Renderer, LateDepthTestIsChosenOnLlvmpipeWithMsaaOnly) {
  Settings s = smallSettings();
  EXPECT_TRUE(Renderer(s).lateDepthTest()) << "llvmpipe with MSAA (and SSBOs, which it has)";
  s.aa = AntiAliasing::None;
  EXPECT_FALSE(Renderer(s).lateDepthTest());
  s.aa = AntiAliasing::Fxaa;
  EXPECT_FALSE(Renderer(s).lateDepthTest());
  s.aa = AntiAliasing::Msaa;
  s.lateDepthTest = false;
  EXPECT_FALSE(Renderer(s).lateDepthTest());
  s.aa = AntiAliasing::None;
  s.lateDepthTest = true;
  EXPECT_TRUE(Renderer(s).lateDepthTest()) << "asked for, it is used wherever it can be";
}

TEST(Renderer, LateDepthTestDrawsTheSameBytesAsTheEarlyOne) {
  for (const AntiAliasing aa : {AntiAliasing::Msaa, AntiAliasing::None})
    for (const bool triads : {false, true}) {
      const std::string name = std::string(aa == AntiAliasing::Msaa ? "msaa" : "none") +
                               (triads ? "_triads" : "");
      Settings s = smallSettings();
      s.aa = aa;
      s.lateDepthTest = false;
      const image::Image early = renderIntersecting(s, ("depth_early_" + name).c_str(), triads);
      s.lateDepthTest = true;
      const image::Image late = renderIntersecting(s, ("depth_late_" + name).c_str(), triads);
      EXPECT_TRUE(early == late) << name << ": " << test::differenceBlob(early, late, 0).count
                                 << " pixels differ";
    }
}

TEST(Renderer, TheFigureLayersCoverDrawsTheSameBytesAsTheWholeImage) {
  // A mesh with one corner behind the camera makes the layer cover the whole image; its one
  // triangle has no area, so it draws nothing. Without shadows, so that its bounds do not move
  // the ground's shadow footprint either.
  Settings s = smallSettings();
  s.shadows = false;
  const geometry::Camera camera = BoxScene().camera;
  const Eigen::Vector3f behind =
      (camera.position - 0.5 * (camera.target - camera.position).normalized()).cast<float>();
  geometry::Mesh sliver;
  sliver.parts.resize(1);
  sliver.parts[0].positions = {behind, Eigen::Vector3f(0, 0, 0.1f), Eigen::Vector3f(0, 0, 0.1f)};
  sliver.parts[0].normals.assign(3, Eigen::Vector3f::UnitZ());
  sliver.parts[0].indices = {0, 1, 2};
  const image::Image cover = renderIntersecting(s, "cover_cells", false);
  const image::Image whole = renderIntersecting(s, "cover_whole", false, {sliver});
  EXPECT_TRUE(cover == whole) << test::differenceBlob(cover, whole, 0).count << " pixels differ";
}

// With MSAA, a frame whose ground and background are the last frame's copies them from a cache
// and shades only the shadow's footprint again. Each frame of a sequence must be the bytes that a
// renderer drawing it alone gives: the box moving (its shadow with it) under a camera that stays
// put, then another camera, then the first again. The frame that makes the cache counts too: a
// texture made mid-frame once unbound the shadow map, and that frame's footprint came out all in
// shadow. A pose held (the shadow map kept, no shadow pass before the ground) counts too.
TEST(Renderer, TheGroundFromItsCacheIsTheSameBytesAsDrawnAnew) {
  struct Variant {
    const char* name;
    bool transparent, shadows, ground, frames;
  };
  for (const Variant& v : {Variant{"opaque", false, true, true, false},
                           Variant{"transparent", true, true, true, false},
                           Variant{"no shadows", false, false, true, false},
                           Variant{"no ground", false, true, false, false},
                           Variant{"no ground, transparent", true, true, false, false},
                           Variant{"frame triads", false, true, true, true}}) {
    Settings s = smallSettings();
    s.transparentBackground = v.transparent;
    s.shadows = v.shadows;
    s.ground = v.ground;
    s.showFrames = v.frames;
    const BoxScene scene;
    geometry::Camera other = scene.camera;
    other.position += Eigen::Vector3d(0.3, -0.2, 0.1);
    struct Step {
      double x;
      const geometry::Camera* camera;
      bool fromCache;
    };
    const std::vector<Step> steps = {{0.0, &scene.camera, false}, {0.1, &scene.camera, true},
                                     {0.2, &scene.camera, true},  {0.3, &other, false},
                                     {0.4, &other, true},         {0.5, &scene.camera, false},
                                     {0.6, &scene.camera, true},  {0.6, &scene.camera, true}};
    Renderer sequence(s);
    scene.addTo(sequence);
    for (const Step& step : steps) {
      const std::vector<Eigen::Isometry3d> X_WL{
          Eigen::Isometry3d(Eigen::Translation3d(step.x, 0.5 * step.x, 0))};
      const image::Image drawn = sequence.draw(X_WL, *step.camera);
      EXPECT_EQ(sequence.groundFromCache(), step.fromCache) << v.name << ", x = " << step.x;
      Renderer alone(s);
      scene.addTo(alone);
      const image::Image fresh = alone.draw(X_WL, *step.camera);
      EXPECT_FALSE(alone.groundFromCache());
      EXPECT_TRUE(drawn == fresh) << v.name << ", x = " << step.x
                                  << ": " << test::differenceBlob(drawn, fresh, 0).count
                                  << " pixels differ";
    }
  }
}

TEST(Renderer, FxaaSmoothsEdges) {
  const EdgeCounts fxaa = countEdges(AntiAliasing::Fxaa, "edges_fxaa");
  EXPECT_GT(fxaa.intermediate, 200);
  EXPECT_GE(fxaa.between, fxaa.intermediate * 95 / 100);
}

int countColor(const image::Image& image, bool (*match)(int r, int g, int b)) {
  int n = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4)
    n += match(image.rgba[i], image.rgba[i + 1], image.rgba[i + 2]);
  return n;
}
bool strongRed(int r, int g, int b) {
  return r > 170 && g < 90 && b < 90;
}
bool strongGreen(int r, int g, int b) {
  return g > 130 && r < 90 && b < 90;
}
bool strongBlue(int r, int g, int b) {
  return b > 170 && r < 90 && g < 130;
}

TEST(Renderer, ShowFramesAddsRedGreenAndBlueAxes) {
  Settings s = smallSettings();
  const Eigen::Vector3f grey(0.4f, 0.4f, 0.4f);
  const image::Image plain = renderBox(s, grey);
  s.showFrames = true;
  Renderer r(s);
  BoxScene scene;
  scene.addTo(r, grey);
  r.setJointAxes({JointAxis{0, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ()}});
  const image::Image frames = r.draw(scene.X_WL, scene.camera);
  writeImage(frames, "frames");
  EXPECT_EQ(countColor(plain, strongRed), 0);
  EXPECT_EQ(countColor(plain, strongGreen), 0);
  EXPECT_EQ(countColor(plain, strongBlue), 0);
  EXPECT_GT(countColor(frames, strongRed), 30);
  EXPECT_GT(countColor(frames, strongGreen), 30);
  EXPECT_GT(countColor(frames, strongBlue), 30);
}

// A triad is as long as setFrameLengths says, but never shorter on the image than kMinFramePixels:
// a micrometre-long one still shows its three colours; frameLinks leaves out the others.
TEST(Renderer, FrameTriadsTakeTheirLinksLengthWithAFloorInPixels) {
  Settings s = smallSettings();
  s.showFrames = true;
  const auto redPixels = [&](const Settings& settings, double length) {
    Renderer r(settings);
    BoxScene scene;
    scene.addTo(r, Eigen::Vector3f(0.4f, 0.4f, 0.4f));
    r.setFrameLengths({length});
    return countColor(r.draw(scene.X_WL, scene.camera), strongRed);
  };
  const int tiny = redPixels(s, 1e-6), large = redPixels(s, 0.6);
  EXPECT_GT(tiny, 5);      // the floor: about kMinFramePixels long, a pixel or two wide
  EXPECT_GT(large, 4 * tiny);
  Settings none = s;
  none.frameLinks = {1};  // no such link drawn here: link 0's frame is left out
  EXPECT_EQ(redPixels(none, 0.6), 0);
}

// Where a small sphere lands in the default three-quarter view: the camera stands at +x, -y, so
// world +x is to the right of the image and -x to the left; higher z is higher in the image.
// Guards against a mirrored or upside-down image.
TEST(Renderer, OrientationPlusXIsRightAndUpIsUp) {
  Settings s = smallSettings();
  s.ground = false;
  s.shadows = false;
  Renderer r(s);
  geometry::Bounds stage;
  stage.extend(Eigen::Vector3d(-1, -1, 0));
  stage.extend(Eigen::Vector3d(1, 1, 2));
  r.setStageBounds(stage);
  const geometry::Camera camera = test::framedCamera(stage, kWidth, kHeight);
  const int sphere = r.addMesh(geometry::makeSphere(0.15));
  const std::vector<Eigen::Isometry3d> X_WL{Eigen::Isometry3d::Identity()};
  const image::Image empty = r.draw(X_WL, camera);
  const auto blobAt = [&](const Eigen::Vector3d& p, const char* name) {
    Instance i;
    i.mesh = sphere;
    i.attachment.X_LM = Eigen::Translation3d(p);
    r.setInstances({i});
    const image::Image image = r.draw(X_WL, camera);
    writeImage(image, name);
    const test::Blob blob = test::differenceBlob(image, empty);
    EXPECT_GT(blob.count, 50) << name;
    return blob;
  };
  const test::Blob plusX = blobAt({0.9, 0, 1}, "orientation_plus_x");
  const test::Blob minusX = blobAt({-0.9, 0, 1}, "orientation_minus_x");
  const test::Blob high = blobAt({0, 0, 1.8}, "orientation_high");
  const test::Blob low = blobAt({0, 0, 0.2}, "orientation_low");
  EXPECT_GT(plusX.x, kWidth / 2 + 30);
  EXPECT_LT(minusX.x, kWidth / 2 - 30);
  EXPECT_LT(high.y, kHeight / 2 - 20);  // rows are top-down
  EXPECT_GT(low.y, kHeight / 2 + 20);
}

TEST(Renderer, ColourComesFromTheInstanceThenThePartThenTheDefaultThenThePalette) {
  const Settings s = smallSettings();
  const Eigen::Vector3f red(0.8f, 0.05f, 0.05f);
  const image::Image byInstance = renderBox(s, red);
  Renderer r(s);
  BoxScene scene;
  geometry::Mesh box = geometry::makeBox({0.4, 0.4, 0.8});
  box.parts[0].color = red;
  Instance instance;
  instance.mesh = r.addMesh(box);
  instance.attachment.X_LM = Eigen::Translation3d(0, 0, 0.4);
  r.setInstances({instance});
  r.setStageBounds(scene.stage);
  EXPECT_TRUE(r.draw(scene.X_WL, scene.camera) == byInstance) << "part colour";
  instance.attachment.defaultColor = Eigen::Vector3f(0.1f, 0.1f, 0.8f);
  r.setInstances({instance});
  EXPECT_TRUE(r.draw(scene.X_WL, scene.camera) == byInstance) << "the part's own colour wins over the default";
  box.parts[0].color.reset();
  instance.mesh = r.addMesh(box);
  r.setInstances({instance});
  EXPECT_TRUE(r.draw(scene.X_WL, scene.camera) == renderBox(s, Eigen::Vector3f(0.1f, 0.1f, 0.8f)))
      << "a part without a colour takes the default";
  instance.attachment.color = Eigen::Vector3f(0.1f, 0.8f, 0.1f);
  r.setInstances({instance});
  EXPECT_FALSE(r.draw(scene.X_WL, scene.camera) == byInstance) << "instance colour wins";
  EXPECT_TRUE(renderBox(s) == renderBox(s, paletteColor(0))) << "palette colour of link 0";
}

TEST(ShininessOf, RoughnessHalfIsTheExponentOfPartsWithoutFactors) {
  EXPECT_EQ(shininessOf(0.5f), 48.0f);
  EXPECT_EQ(shininessOf(1.0f), 3.0f);
  EXPECT_EQ(shininessOf(0.0f), 2048.0f);
  EXPECT_GT(shininessOf(0.3f), shininessOf(0.4f));
}

// The material program (vertex colours, glTF factors) lights a part as the plain one does when its
// factors are the defaults and it is white; metallic 1 darkens the diffuse and tints the highlight;
// an instance's colour draws the part plain.
TEST(Renderer, MaterialPartsAreLitLikePlainOnesAtTheDefaultsAndMetalDiffers) {
  const Settings s = smallSettings();
  const Eigen::Vector3f orange(0.8f, 0.3f, 0.05f);
  const image::Image plain = renderBox(s, orange);
  const auto draw = [&](float metallic, std::optional<Eigen::Vector3f> instanceColor) {
    Renderer r(s);
    BoxScene scene;
    geometry::Mesh box = geometry::makeBox({0.4, 0.4, 0.8});
    box.parts[0].color = orange;
    box.parts[0].colors.assign(box.parts[0].positions.size(), Eigen::Vector3f::Ones());
    box.parts[0].metallic = metallic;
    Instance instance;
    instance.mesh = r.addMesh(box);
    instance.attachment.X_LM = Eigen::Translation3d(0, 0, 0.4);
    instance.attachment.color = instanceColor;
    r.setInstances({instance});
    r.setStageBounds(scene.stage);
    return r.draw(scene.X_WL, scene.camera);
  };
  const image::Image dielectric = draw(0.0f, std::nullopt);
  const image::Image metal = draw(1.0f, std::nullopt);
  const int x = kWidth / 2, y = kHeight / 2;  // on the box
  EXPECT_NE(test::pixel(plain, x, y), test::pixel(renderBox(s), x, y)) << "the box is at the centre";
  EXPECT_LE(test::maxChannelDifference(dielectric, plain, x, y), 1);
  EXPECT_GT(test::maxChannelDifference(metal, plain, x, y), 10);
  EXPECT_TRUE(draw(1.0f, orange) == plain) << "an instance's colour draws the part plain";
}

TEST(Renderer, MirroredPlacementStillShowsItsOutside) {
  // A box is symmetric, so mirroring it must not change the picture (with back-face culling, a
  // mirrored mesh winds the other way and needs its front faces flipped).
  const Settings s = smallSettings();
  const image::Image plain = renderBox(s);
  Renderer r(s);
  BoxScene scene;
  Instance instance;
  instance.mesh = r.addMesh(geometry::makeBox({0.4, 0.4, 0.8}));
  instance.attachment.X_LM = Eigen::Translation3d(0, 0, 0.4) * Eigen::Scaling(-1.0, 1.0, 1.0);
  r.setInstances({instance});
  r.setStageBounds(scene.stage);
  EXPECT_TRUE(r.draw(scene.X_WL, scene.camera) == plain);
}

TEST(Renderer, SameFrameGivesSameBytesInAFreshRenderer) {
  const Settings s = smallSettings();
  Renderer a(s);
  Renderer b(s);  // alive at the same time: each draw must use its own context
  BoxScene scene;
  scene.addTo(a);
  scene.addTo(b);
  const image::Image first = a.draw(scene.X_WL, scene.camera);
  const image::Image second = b.draw(scene.X_WL, scene.camera);
  const image::Image again = a.draw(scene.X_WL, scene.camera);
  EXPECT_TRUE(first == second);
  EXPECT_TRUE(first == again);
  Renderer c(s);  // and one created after the others
  scene.addTo(c);
  EXPECT_TRUE(c.draw(scene.X_WL, scene.camera) == first);
}

TEST(Renderer, DrawIntoAnImageReusesItsStorage) {
  Renderer r(smallSettings());
  BoxScene scene;
  scene.addTo(r);
  const image::Image expected = r.draw(scene.X_WL, scene.camera);
  image::Image out;  // wrong size: replaced
  r.draw(scene.X_WL, scene.camera, out);
  EXPECT_TRUE(out == expected);
  const std::uint8_t* storage = out.rgba.data();
  std::fill(out.rgba.begin(), out.rgba.end(), std::uint8_t{7});
  r.draw(scene.X_WL, scene.camera, out);
  EXPECT_EQ(out.rgba.data(), storage);
  EXPECT_TRUE(out == expected);
}

// llvmpipe reads LP_NUM_THREADS once per process, so the other thread count runs in a child: this
// same test binary, asked through the environment to write its frame's bytes to a file.
TEST(Renderer, SameFrameGivesSameBytesWithAnotherRasterizerThreadCount) {
  Settings s = smallSettings();
  s.showFrames = true;
  const auto render = [&] {
    Renderer r(s);
    BoxScene scene;
    scene.addTo(r);
    return r.draw(scene.X_WL, scene.camera);
  };
  if (const char* out = std::getenv("ARTICULA_RENDER_CHILD_OUTPUT")) {
    const image::Image image = render();
    std::ofstream(out, std::ios::binary)
        .write(reinterpret_cast<const char*>(image.rgba.data()),
               static_cast<std::streamsize>(image.rgba.size()));
    return;
  }
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe");
  const std::filesystem::path out =
      articula::test::binaryPath("test_output/render/child.rgba");
  std::filesystem::create_directories(out.parent_path());
  std::filesystem::remove(out);
  const char* parentThreads = std::getenv("LP_NUM_THREADS");
  const std::string childThreads =
      parentThreads != nullptr && std::string(parentThreads) == "0" ? "3" : "0";
  const std::string command =
      "LP_NUM_THREADS=" + childThreads + " ARTICULA_RENDER_CHILD_OUTPUT='" + out.string() + "' '" +
      self.string() +
      "' --gtest_filter=Renderer.SameFrameGivesSameBytesWithAnotherRasterizerThreadCount"
      " >/dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(out, std::ios::binary);
  const std::vector<std::uint8_t> child((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  const image::Image mine = render();
  ASSERT_EQ(child.size(), mine.rgba.size());
  EXPECT_TRUE(child == mine.rgba) << "LP_NUM_THREADS=" << childThreads << " renders other bytes";
}

TEST(Renderer, RejectsInstancesOfUnknownMeshesAndMissingPoses) {
  Renderer r(smallSettings());
  Instance bad;
  bad.mesh = 3;
  EXPECT_THROW(r.setInstances({bad}), std::invalid_argument);
  Instance onLink2;
  onLink2.mesh = r.addMesh(geometry::makeSphere(0.1));
  onLink2.attachment.link = 2;
  r.setInstances({onLink2});
  const std::vector<Eigen::Isometry3d> two(2, Eigen::Isometry3d::Identity());
  EXPECT_THROW(r.draw(two, geometry::Camera{}), std::invalid_argument);
  const std::vector<Eigen::Isometry3d> three(3, Eigen::Isometry3d::Identity());
  EXPECT_NO_THROW(r.draw(three, geometry::Camera{}));
  EXPECT_THROW(Renderer(Settings{.width = 0}), std::invalid_argument);
}

TEST(Renderer, PosedBoundsFollowTheLinks) {
  Renderer r(smallSettings());
  Instance i;
  i.mesh = r.addMesh(geometry::makeBox({1, 1, 1}));
  i.attachment.link = 1;
  r.setInstances({i});
  std::vector<Eigen::Isometry3d> X_WL(2, Eigen::Isometry3d::Identity());
  X_WL[1].translate(Eigen::Vector3d(2, 0, 0.5));
  const geometry::Bounds b = r.posedBounds(X_WL);
  EXPECT_TRUE(b.min.isApprox(Eigen::Vector3d(1.5, -0.5, 0)));
  EXPECT_TRUE(b.max.isApprox(Eigen::Vector3d(2.5, 0.5, 1)));
}

}  // namespace
}  // namespace articula::render
