// The camera kinds drawn for real (tests/data/scenes/cameras.yaml): a keyed camera at each key
// draws what the same camera given statically draws, an orbit at azimuth a what a fixed camera
// placed there draws, and a camera riding on a link keeps a marker on its axis at the image's
// centre while the arm moves. Pixels identical, not alike.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "pipeline/cameras.hpp"
#include "pipeline/renderer_setup.hpp"
#include "pipeline/stage.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

using namespace articula;

namespace {

constexpr int kWidth = 160, kHeight = 90;

struct Views {
  explicit Views(scene::Scene loaded)
      : scene(std::move(loaded)),
        stage(pipeline::buildStage(scene)),
        renderer(pipeline::makeRenderer(scene, stage, settings())),
        rig(scene, stage, kWidth, kHeight) {}

  static render::Settings settings() {
    render::Settings s;
    s.width = kWidth;
    s.height = kHeight;
    s.passes = {render::Pass::Color, render::Pass::Ids};
    s.gl = render::test::requestedGl();
    return s;
  }

  std::size_t camera(const std::string& name) const {
    const int c = scene.findCamera(name);
    EXPECT_GE(c, 0) << name;
    return static_cast<std::size_t>(std::max(c, 0));
  }

  // Camera `name` at time t, and what it draws of the pose at t.
  render::FrameImages draw(const std::string& name, double t, geometry::Camera* used = nullptr) {
    std::vector<double> q;
    std::vector<Eigen::Isometry3d> X_WL;
    pipeline::poseAt(scene, t, q, X_WL);
    const geometry::Camera c = rig.at(camera(name), t, X_WL);
    if (used) *used = c;
    render::FrameImages images;
    renderer.draw(X_WL, c, images);
    return images;
  }

  scene::Scene scene;
  pipeline::Stage stage;
  render::Renderer renderer;
  pipeline::CameraRig rig;
};

scene::Scene camerasScene() { return scene::loadScene(test::sourcePath("tests/data/scenes/cameras.yaml")); }

// The scene's figure and animation seen by one fixed camera given in text.
scene::Scene withFixedCamera(const std::string& camera) {
  std::ifstream in(test::sourcePath("tests/data/scenes/cameras.yaml"));
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  text = text.substr(0, text.find("cameras:")) + "camera: " + camera + "\n";
  return scene::parseScene(text, test::sourcePath("tests/data/scenes/fixed.yaml"));
}

std::string vector(const Eigen::Vector3d& v) {
  char text[160];
  std::snprintf(text, sizeof text, "[%.17g, %.17g, %.17g]", v.x(), v.y(), v.z());
  return text;
}

TEST(Cameras, AKeyedCameraAtEachKeyDrawsWhatTheStaticCameraDraws) {
  Views keyed(camerasScene());
  struct Key {
    double t;
    const char* camera;
  };
  for (const Key& key : {Key{0, "{position: [1.6, -1.2, 1.0], fov: 40, target: [0.1, 0, 0.4]}"},
                         Key{1, "{position: [1.0, -0.8, 0.7], fov: 30, target: [0.2, 0, 0.4]}"},
                         Key{2, "{position: [1.6, -1.2, 1.0], fov: 45, target: [0.1, 0, 0.4]}"}}) {
    SCOPED_TRACE("key at t = " + std::to_string(key.t));
    Views fixed(withFixedCamera(key.camera));
    geometry::Camera a, b;
    const render::FrameImages moving = keyed.draw("dolly", key.t, &a);
    const render::FrameImages still = fixed.draw("default", key.t, &b);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.target, b.target);
    EXPECT_EQ(a.fovYDegrees, b.fovYDegrees);
    EXPECT_TRUE(moving.color == still.color) << "pixels differ";
  }
  // Between keys the camera moves: not a copy of either key.
  EXPECT_FALSE(keyed.draw("dolly", 0.5).color == keyed.draw("dolly", 0).color);
}

TEST(Cameras, AnOrbitAtAzimuthADrawsWhatAFixedCameraPlacedThereDraws) {
  Views orbit(camerasScene());
  // azimuth: [0, 360] over the 2 s clip, elevation 25 degrees, distance 2 around (0, 0, 0.4).
  for (const double t : {0.0, 0.3, 1.1, 1.7}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    const double azimuth = 2 * std::numbers::pi * t / 2.0, elevation = 25 * std::numbers::pi / 180;
    const Eigen::Vector3d target(0, 0, 0.4);
    const Eigen::Vector3d position =
        target + 2.0 * Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                                       std::sin(elevation));
    geometry::Camera a;
    const render::FrameImages circling = orbit.draw("turntable", t, &a);
    EXPECT_LT((a.position - position).norm(), 1e-12);
    // The orbit's own position, written out in full: the static camera is placed exactly there.
    Views fixed(withFixedCamera("{position: " + vector(a.position) + ", target: [0, 0, 0.4]}"));
    EXPECT_TRUE(circling.color == fixed.draw("default", t).color) << "pixels differ";
  }
}

TEST(Cameras, ALinkCameraKeepsTheMarkerOnItsAxisAtTheImageCentreWhileTheArmMoves) {
  Views views(camerasScene());
  const int marker = views.scene.figure.findLink("marker");
  ASSERT_GE(marker, 0);
  const render::FrameImages first = views.draw("wrist", 0);
  for (int f = 0; f < views.scene.frameCount(); f += 3) {
    SCOPED_TRACE("frame " + std::to_string(f));
    const render::FrameImages images = views.draw("wrist", views.scene.frameTime(f));
    // The ids pass holds link index + 1; the marker's pixels are centred on the image's centre.
    double sumX = 0, sumY = 0, count = 0;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        if (images.ids.at(x, y) == marker + 1) {
          sumX += x;
          sumY += y;
          ++count;
        }
    ASSERT_GT(count, 20) << "the marker is not in view";
    EXPECT_NEAR(sumX / count, (kWidth - 1) / 2.0, 0.5);
    EXPECT_NEAR(sumY / count, (kHeight - 1) / 2.0, 0.5);
    // The camera rides with the arm: the same picture of the marker whatever the pose.
    EXPECT_TRUE(images.ids == first.ids) << "the marker moved in the link camera's view";
  }
  // While the world around it turns: the fixed camera sees the arm move.
  EXPECT_FALSE(views.draw("still", 0).color == views.draw("still", 1).color);
}

TEST(Cameras, AFollowCameraIsCarriedWithTheRootsHorizontalPosition) {
  // scenes/walker.yaml: its first camera follows the walker, which travels along x and bobs.
  const scene::Scene scene = scene::loadScene(test::sourcePath("scenes/walker.yaml"), {{test::sourcePath("assets")}});
  ASSERT_TRUE(scene.cameras.front().follow);
  const pipeline::Stage stage = pipeline::buildStage(scene);
  const pipeline::CameraRig rig(scene, stage, kWidth, kHeight);
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  pipeline::poseAt(scene, 0, q, X_WL);
  const geometry::Camera first = rig.at(0, 0, X_WL);
  const Eigen::Vector3d start = X_WL[0].translation();
  double travelled = 0;
  for (int f = 0; f < scene.frameCount(); f += 7) {
    pipeline::poseAt(scene, scene.frameTime(f), q, X_WL);
    const geometry::Camera c = rig.at(0, scene.frameTime(f), X_WL);
    Eigen::Vector3d moved = X_WL[0].translation() - start;
    moved.z() = 0;  // carried horizontally: the walker's bob stays in the picture
    travelled = std::max(travelled, moved.norm());
    EXPECT_LT((c.position - first.position - moved).norm(), 1e-12) << "frame " << f;
    EXPECT_LT((c.target - first.target - moved).norm(), 1e-12) << "frame " << f;
  }
  EXPECT_GT(travelled, 1.0) << "the walker should travel";
  EXPECT_THROW(rig.at(0, 0, {}), std::invalid_argument) << "a follow camera needs the link poses";
}

}  // namespace
