// Issue 17's picture-quality bar on real CAD meshes: on the UR5 wrist close-up (the ur5_wrist
// golden's frames, its own Collada materials), no pixel of the figure is brighter than the
// brightest its materials could be under the renderer's lights. The bound is computed from the
// materials (render::drawnColor) and the look (render::Look, kShininess, kDielectricF0, the
// lights' directions and the tone curve), not from the goldens: per channel, the hemisphere term
// at its larger side, plus for each light its radiance times the diffuse albedo and the largest
// specular peak that Schlick's Fresnel allows at the widest angle between that light and a view
// ray inside the image. A white streak or speckle (the shading artefacts the issue reported)
// breaks it, and so does a pinhole through the figure (the speckles were holes: triangles
// dropped by assimp's degenerate-face check). The ids pass picks the figure's pixels whose neighbours are the figure too, so that
// edges blended with the background do not count.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "geometry/camera.hpp"
#include "image/color.hpp"
#include "pipeline/cameras.hpp"
#include "pipeline/renderer_setup.hpp"
#include "pipeline/stage.hpp"
#include "render/look.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

using namespace articula;

namespace {

constexpr int kWidth = 320, kHeight = 240;  // the goldens' size

double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// The brightest 8-bit sRGB value each channel of a part of albedo `albedo` can take, seen by
// `camera` (aspect width / height).
std::array<int, 3> brightestFor(const Eigen::Vector3f& albedo, const geometry::Camera& camera, double aspect) {
  const render::Look look;
  const Eigen::Vector3d back = (camera.position - camera.target).normalized();  // towards the camera
  // The widest a view ray strays from the view axis: the image's corner.
  const double halfHeight = std::tan(camera.fovYDegrees * std::numbers::pi / 360.0);
  const double corner = std::atan(halfHeight * std::sqrt(1.0 + aspect * aspect));
  const double f0 = static_cast<double>(render::kDielectricF0), peak = (static_cast<double>(render::kShininess) + 8.0) / 8.0;
  // The specular peak is where n is the half vector h of l and v: Fresnel at dot(v, h) =
  // cos(angle(v, l) / 2), largest at the widest angle.
  const auto specularPeak = [&](const Eigen::Vector3d& l) {
    const double widest = std::min(std::numbers::pi, angleBetween(back, l) + corner);
    return (f0 + (1.0 - f0) * std::pow(1.0 - std::cos(widest / 2.0), 5.0)) * peak;
  };
  const double key = specularPeak(geometry::keyLightDirection(camera));
  const double fill = specularPeak(geometry::fillLightDirection(camera));
  std::array<int, 3> brightest{};
  for (int c = 0; c < 3; ++c) {
    const double a = albedo[c], sky = look.skyAmbient[c], ground = look.groundAmbient[c];
    const double keyRadiance = look.keyRadiance[c], fillRadiance = look.fillRadiance[c];
    const double radiance = a * std::max(sky, ground) + keyRadiance * (a * (1.0 - f0) + key) +
                            fillRadiance * (a * (1.0 - f0) + fill);
    const float display = image::linearToSrgb(image::toneMap(static_cast<float>(radiance)));
    brightest[static_cast<std::size_t>(c)] = static_cast<int>(std::ceil(255.0f * display));
  }
  return brightest;
}

TEST(Brightness, NoPixelOfTheUr5WristIsBrighterThanItsMaterialsAllow) {
  const std::filesystem::path data = test::sourcePath("tests/data");
  scene::LoadOptions options;
  options.packagePaths = {data / "robots"};
  options.geometry = scene::UrdfGeometry::Visual;
  const scene::Scene scene = scene::loadScene(data / "robots/ur_description/urdf/ur5_wrist.urdf", options);
  const pipeline::Stage stage = pipeline::buildStage(scene);

  // The brightest material, channel by channel; every part is plain (no glTF factors, no texture).
  std::array<int, 3> bound{};
  render::Settings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.passes = {render::Pass::Color, render::Pass::Ids};
  settings.gl = render::test::requestedGl();
  render::Renderer renderer = pipeline::makeRenderer(scene, stage, settings);
  const pipeline::CameraRig rig(scene, stage, kWidth, kHeight);
  const int n = scene.frameCount();
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  for (const int f : {15, n / 3, (2 * n) / 3}) {  // the golden's frames
    const double t = scene.frameTime(f);
    pipeline::poseAt(scene, t, q, X_WL);
    const geometry::Camera camera = rig.at(0, t, X_WL);
    bound = {};
    for (const render::Instance& instance : stage.instances)
      for (const geometry::MeshPart& part : stage.meshes[static_cast<std::size_t>(instance.mesh)].parts) {
        ASSERT_TRUE(part.plain());
        const std::array<int, 3> b = brightestFor(render::drawnColor(instance.attachment, part.color), camera,
                                                  static_cast<double>(kWidth) / kHeight);
        for (std::size_t c = 0; c < 3; ++c) bound[c] = std::max(bound[c], b[c]);
      }
    render::FrameImages images;
    renderer.draw(X_WL, camera, images);
    std::array<int, 3> brightest{};
    int inside = 0;
    for (int y = 1; y + 1 < kHeight; ++y)
      for (int x = 1; x + 1 < kWidth; ++x) {
        int neighbours = 0;  // of the figure, of 8
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) neighbours += (dx != 0 || dy != 0) && images.ids.at(x + dx, y + dy) != 0;
        // A pinhole: the background seen through the figure (dropped triangles, the speckles
        // the issue first saw).
        EXPECT_FALSE(images.ids.at(x, y) == 0 && neighbours == 8) << "frame " << f << ": a hole at (" << x << ", " << y << ")";
        if (images.ids.at(x, y) == 0 || neighbours < 8) continue;
        ++inside;
        const std::uint8_t* p = images.color.pixel(x, y);
        for (std::size_t c = 0; c < 3; ++c) {
          brightest[c] = std::max<int>(brightest[c], p[c]);
          EXPECT_LE(p[c], bound[c]) << "frame " << f << ", pixel (" << x << ", " << y << "), channel " << c << " ("
                                    << render::test::writeImage(images.color, "brightness_" + std::to_string(f)) << ")";
        }
      }
    EXPECT_GT(inside, kWidth * kHeight / 10) << "frame " << f << ": the wrist should fill the close-up";
    std::printf("frame %d: brightest figure pixel (%d, %d, %d), bound (%d, %d, %d), %d pixels\n", f, brightest[0],
                brightest[1], brightest[2], bound[0], bound[1], bound[2], inside);
  }
}

}  // namespace
