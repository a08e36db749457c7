// Issue 16's framing check: the automatic camera (each scene's first) fills the image. Every example scene and the two
// vendored robots (their joint sweeps), drawn in-process as `articula render` does (loadScene,
// buildStage, makeRenderer, CameraRig, poseAt) at 160x90 with a transparent background and no
// ground, so that alpha is the figure's silhouette, on every fifth frame of the clip: on no frame
// does it touch the border; and on the frame where it is largest it spans at least 75% of the
// image in its tighter dimension (so does the union of the frames' silhouettes). The walker's first
// camera follows it, so it stays in place in the picture; the robots' joint sweeps cut to a new
// framing for each joint's turn (Scene::shotStarts), so that a turn of the UR5's shoulder through
// +-360 degrees does not leave its wrist's turns small.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "pipeline/cameras.hpp"
#include "pipeline/renderer_setup.hpp"
#include "pipeline/stage.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"
#include "scene/scene.hpp"
#include "support/paths.hpp"

namespace fs = std::filesystem;
using namespace articula;

namespace {

// Every fifth frame and the last: a joint sweep holds each joint's limits at frames 15 + 30 k (2 s a
// joint at 30 fps, the limits a quarter and three quarters in), where the figure reaches farthest.
constexpr int kWidth = 160, kHeight = 90, kFrameStep = 5;

struct Framed {
  const char* name;
  const char* file;  // under the source tree
  bool robot;        // a vendored URDF: packages under tests/data/robots, collision meshes
};

void PrintTo(const Framed& f, std::ostream* out) { *out << f.file; }

scene::Scene load(const Framed& f) {
  if (!f.robot) return scene::loadScene(test::sourcePath(f.file), {{test::sourcePath("assets")}});
  scene::LoadOptions options;
  options.packagePaths = {test::sourcePath("tests/data/robots")};
  options.geometry = scene::UrdfGeometry::Collision;
  return scene::loadScene(test::sourcePath(f.file), options);
}

std::vector<int> checkedFrames(int n) {
  std::vector<int> frames;
  for (int f = 0; f < n; f += kFrameStep) frames.push_back(f);
  if (frames.back() != n - 1) frames.push_back(n - 1);
  return frames;
}

// The fraction of the image that columns left..right or rows top..bottom span, whichever is more.
double spanned(int left, int right, int top, int bottom) {
  return std::max(static_cast<double>(right - left + 1) / kWidth, static_cast<double>(bottom - top + 1) / kHeight);
}

class Framing : public testing::TestWithParam<Framed> {};

TEST_P(Framing, TheSilhouetteFillsTheImageAndNeverLeavesIt) {
  const scene::Scene scene = load(GetParam());
  const pipeline::Stage stage = pipeline::buildStage(scene);
  render::Settings settings;
  settings.width = kWidth;
  settings.height = kHeight;
  settings.gl = render::test::requestedGl();
  settings.transparentBackground = true;
  settings.ground = false;
  render::Renderer renderer = pipeline::makeRenderer(scene, stage, settings);
  const pipeline::CameraRig rig(scene, stage, kWidth, kHeight);  // the scene's first camera

  const int n = scene.frameCount();
  double largest = 0;
  int largestFrame = 0;
  int clipLeft = kWidth, clipRight = -1, clipTop = kHeight, clipBottom = -1;  // over the clip
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  image::Image image;
  for (const int f : checkedFrames(n)) {
    pipeline::poseAt(scene, scene.frameTime(f), q, X_WL);
    renderer.draw(X_WL, rig.at(0, scene.frameTime(f), X_WL), image);
    int left = kWidth, right = -1, top = kHeight, bottom = -1;
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        if (image.rgba[static_cast<std::size_t>(4 * (y * kWidth + x) + 3)] != 0) {
          left = std::min(left, x);
          right = std::max(right, x);
          top = std::min(top, y);
          bottom = std::max(bottom, y);
        }
    ASSERT_GE(right, 0) << "frame " << f << " is empty";
    clipLeft = std::min(clipLeft, left);
    clipRight = std::max(clipRight, right);
    clipTop = std::min(clipTop, top);
    clipBottom = std::max(clipBottom, bottom);
    const bool inside = left > 0 && top > 0 && right < kWidth - 1 && bottom < kHeight - 1;
    EXPECT_TRUE(inside) << "frame " << f << " touches the border: columns " << left << "-" << right
                        << ", rows " << top << "-" << bottom << " ("
                        << render::test::writeImage(image, std::string("framing_") + GetParam().name + "_" + std::to_string(f))
                        << ")";
    const double fill = spanned(left, right, top, bottom);
    if (fill > largest) {
      largest = fill;
      largestFrame = f;
    }
  }
  const double overClip = spanned(clipLeft, clipRight, clipTop, clipBottom);
  EXPECT_GE(overClip, 0.75);
  EXPECT_GE(largest, 0.75) << "largest on frame " << largestFrame;
  RecordProperty("fill", std::to_string(largest));
  RecordProperty("clip_fill", std::to_string(overClip));
  std::printf("%s: over the clip %.3f, largest frame %.3f (frame %d)\n", GetParam().name, overClip, largest,
              largestFrame);
}

INSTANTIATE_TEST_SUITE_P(
    ScenesAndRobots, Framing,
    testing::Values(Framed{"ur5", "scenes/ur5.yaml", false},
                    Framed{"ur5recorded", "scenes/ur5_recorded.yaml", false},
                    Framed{"puma560", "scenes/puma560.yaml", false},
                    Framed{"stanfordarm", "scenes/stanford_arm.yaml", false},
                    Framed{"walker", "scenes/walker.yaml", false},  // its first camera follows it
                    Framed{"interpolation", "scenes/interpolation.yaml", false},
                    Framed{"ur5urdf", "tests/data/robots/ur_description/urdf/ur5.urdf", true},
                    Framed{"panda", "tests/data/robots/panda_description/urdf/panda.urdf", true}),
    [](const testing::TestParamInfo<Framed>& p) { return std::string(p.param.name); });

}  // namespace
