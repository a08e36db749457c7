// The passes besides colour, on the real GL context: depth is planar metres (checked against the
// analytic depth at every pixel, off the axis too), ids are exact link numbers whatever the
// colour's anti-aliasing, normals are unit vectors in the OpenCV camera frame, and none of it
// changes the colour pass.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <vector>

#include "geometry/camera.hpp"
#include "geometry/frame_setup.hpp"
#include "image/passes.hpp"
#include "render/render_test_support.hpp"
#include "render/renderer.hpp"

namespace articula::render {
namespace {

constexpr int kWidth = 320, kHeight = 240;
constexpr double kDegree = std::numbers::pi / 180;

Settings passSettings(PassSet passes, AntiAliasing aa = AntiAliasing::Msaa) {
  Settings s;
  s.width = kWidth;
  s.height = kHeight;
  s.aa = aa;
  s.passes = passes;
  s.gl = test::requestedGl();  // ARTICULA_GL: the back end CI runs these tests on
  return s;
}

// A camera at (0, 0, 1) looking along +x, level: the camera frame's z is world x.
geometry::Camera lookingAlongX() {
  geometry::Camera c;
  c.position = {0, 0, 1};
  c.target = {5, 0, 1};
  c.up = Eigen::Vector3d::UnitZ();
  c.fovYDegrees = 40;
  return c;
}

// Boxes placed on links; every link at the identity. Returns the renderer's passes of one frame.
struct Box {
  int link = 0;
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Eigen::Affine3d X_LM = Eigen::Affine3d::Identity();
};
FrameImages drawBoxes(const Settings& settings, const std::vector<Box>& boxes, const geometry::Camera& camera,
                      int links = 1) {
  Renderer r(settings);
  std::vector<Instance> instances;
  geometry::Bounds stage;
  for (const Box& box : boxes) {
    Instance instance;
    instance.mesh = r.addMesh(geometry::makeBox(box.size));
    instance.attachment.link = box.link;
    instance.attachment.X_LM = box.X_LM;
    instances.push_back(instance);
    stage.extend(geometry::transformedBounds(geometry::Bounds{-0.5 * box.size, 0.5 * box.size}, box.X_LM));
  }
  r.setInstances(instances);
  r.setStageBounds(stage);
  const std::vector<Eigen::Isometry3d> X_WL(static_cast<std::size_t>(links), Eigen::Isometry3d::Identity());
  FrameImages out;
  r.draw(X_WL, camera, out);
  return out;
}

// The ray through pixel (i, j)'s centre in the camera frame, scaled to z = 1.
Eigen::Vector3d pixelRay(const geometry::Intrinsics& k, int i, int j) {
  return {(i - k.cx) / k.fx, (j - k.cy) / k.fy, 1};
}

TEST(Passes, DepthOfAFaceSquareToTheViewIsItsDistanceAtEveryPixelNotTheRaysLength) {
  // The near face at x = 2.9, 8 m by 8 m: it fills the whole view.
  const geometry::Camera camera = lookingAlongX();
  const FrameImages passes =
      drawBoxes(passSettings({Pass::Depth}), {{0, {0.2, 8, 8}, Eigen::Affine3d(Eigen::Translation3d(3, 0, 1))}}, camera);
  ASSERT_EQ(passes.depth.width, kWidth);
  ASSERT_EQ(passes.depth.height, kHeight);
  EXPECT_TRUE(passes.color.rgba.empty()) << "colour was not asked for";
  image::Image16 units;
  image::quantizeDepth(passes.depth, 1e-4, units);
  int off = 0;
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) off += std::abs(units.at(i, j) - 29000) > 1 ? 1 : 0;
  EXPECT_EQ(off, 0) << "pixels more than one unit (0.1 mm) from 2.9 m; corner: " << passes.depth.at(0, 0);
  // At the corner the ray is much longer than 2.9 m: a Euclidean depth would be far off.
  const geometry::Intrinsics k = geometry::intrinsics(camera, kWidth, kHeight);
  EXPECT_GT(2.9 * pixelRay(k, 0, 0).norm() - 2.9, 0.3);
}

TEST(Passes, DepthOfATurnedFaceIsThePlanarDepthAtEveryPixelCentre) {
  // A 10 m face turned 30 degrees about z and 20 about y: it fills the view at depths from about
  // 2 m to 5 m, every pixel off the axis by another angle.
  const geometry::Camera camera = lookingAlongX();
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(30 * kDegree, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(20 * kDegree, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  Eigen::Affine3d X_LM = Eigen::Affine3d::Identity();
  X_LM.translate(Eigen::Vector3d(3, 0, 1)).rotate(R);
  const FrameImages passes = drawBoxes(passSettings({Pass::Depth}), {{0, {0.2, 10, 10}, X_LM}}, camera);
  // The face's plane in the camera frame: n . p = n . p0.
  const Eigen::Isometry3d X_CW = geometry::cameraPose(camera).inverse();
  const Eigen::Vector3d n_C = X_CW.linear() * (R * -Eigen::Vector3d::UnitX());
  const Eigen::Vector3d p0_C = X_CW * (X_LM * Eigen::Vector3d(-0.1, 0, 0));
  const geometry::Intrinsics k = geometry::intrinsics(camera, kWidth, kHeight);
  double worst = 0, nearest = 1e9, farthest = 0;
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) {
      const Eigen::Vector3d ray = pixelRay(k, i, j);
      const double planar = n_C.dot(p0_C) / n_C.dot(ray);  // the ray's z is 1
      worst = std::max(worst, std::abs(static_cast<double>(passes.depth.at(i, j)) - planar));
      nearest = std::min(nearest, planar);
      farthest = std::max(farthest, planar);
    }
  EXPECT_LT(worst, 1e-4) << "worst difference from the analytic planar depth, metres";
  EXPECT_LT(nearest, 2.2);
  EXPECT_GT(farthest, 4.0);
}

TEST(Passes, OrthographicDepthIsTheDistanceFromTheCamerasPlane) {
  geometry::Camera camera = lookingAlongX();
  camera.projection = geometry::Camera::Projection::Orthographic;
  camera.orthoHeight = 1;
  const FrameImages passes =
      drawBoxes(passSettings({Pass::Depth}), {{0, {0.2, 8, 8}, Eigen::Affine3d(Eigen::Translation3d(3, 0, 1))}}, camera);
  for (const auto& [i, j] : {std::pair{0, 0}, {kWidth - 1, kHeight - 1}, {kWidth / 2, kHeight / 2}})
    EXPECT_NEAR(passes.depth.at(i, j), 2.9, 1e-4) << i << ", " << j;
}

// Links 0 and 2 side by side, the second partly in front of the first; link 1's box behind the
// camera. A blend of ids 1 and 3 would be 2, which no visible link has.
TEST(Passes, IdsAreExactLinkNumbersWithMsaaFxaaOrNone) {
  const geometry::Camera camera = lookingAlongX();
  const std::vector<Box> boxes = {{0, {0.5, 0.6, 0.6}, Eigen::Affine3d(Eigen::Translation3d(3, 0.3, 1))},
                                  {1, {0.5, 0.6, 0.6}, Eigen::Affine3d(Eigen::Translation3d(-2, 0, 1))},
                                  {2, {0.5, 0.6, 0.6}, Eigen::Affine3d(Eigen::Translation3d(2.4, -0.1, 1.1))}};
  for (const AntiAliasing aa : {AntiAliasing::Msaa, AntiAliasing::Fxaa, AntiAliasing::None}) {
    SCOPED_TRACE("aa " + std::to_string(static_cast<int>(aa)));
    const FrameImages passes = drawBoxes(passSettings({Pass::Color, Pass::Ids}, aa), boxes, camera, 3);
    test::writeImage(image::visualizeIds(passes.ids), "ids_" + std::to_string(static_cast<int>(aa)));
    std::set<int> seen;
    std::vector<int> count(4, 0);
    for (const std::uint16_t id : passes.ids.samples) {
      seen.insert(id);
      if (id < 4) ++count[id];
    }
    EXPECT_EQ(seen, (std::set<int>{0, 1, 3}));
    EXPECT_GT(count[1], 500);
    EXPECT_GT(count[3], 500);
  }
}

// The ids mask and the colour's alpha (transparent background, MSAA) cover the same pixels, but
// for pixels on the mask's edge, which the colour covers partly.
TEST(Passes, IdAreaIsTheColourSilhouetteWithinTheBoundaryPixels) {
  Settings settings = passSettings({Pass::Color, Pass::Ids});
  settings.transparentBackground = true;
  settings.ground = false;
  const geometry::Camera camera = lookingAlongX();
  Eigen::Affine3d turned = Eigen::Affine3d::Identity();
  turned.translate(Eigen::Vector3d(3, 0.2, 1)).rotate(Eigen::AngleAxisd(0.5, Eigen::Vector3d(1, 1, 0).normalized()));
  const FrameImages passes =
      drawBoxes(settings, {{0, {0.8, 0.7, 0.6}, turned}, {0, {0.3, 0.3, 1.2}, Eigen::Affine3d(Eigen::Translation3d(2.5, -0.5, 1))}},
                camera);
  const auto inMask = [&](int i, int j) { return passes.ids.at(i, j) != 0; };
  int idArea = 0, alphaArea = 0, boundary = 0, offBoundary = 0;
  for (int j = 0; j < kHeight; ++j)
    for (int i = 0; i < kWidth; ++i) {
      const bool id = inMask(i, j), alpha = passes.color.pixel(i, j)[3] >= 128;
      idArea += id;
      alphaArea += alpha;
      bool edge = false;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int x = std::clamp(i + di, 0, kWidth - 1), y = std::clamp(j + dj, 0, kHeight - 1);
          edge = edge || inMask(x, y) != id;
        }
      boundary += edge && id;
      if (id != alpha && !edge) ++offBoundary;
    }
  EXPECT_GT(idArea, 3000);
  EXPECT_EQ(offBoundary, 0) << "pixels where ids and alpha disagree away from the silhouette's edge";
  EXPECT_LE(std::abs(idArea - alphaArea), boundary);
}

TEST(Passes, NormalsAreUnitVectorsInTheOpenCvCameraFrame) {
  const geometry::Camera camera = lookingAlongX();
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(30 * kDegree, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(20 * kDegree, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const auto decoded = [](const image::Image16& normals, int i, int j) {
    const std::uint16_t* p = normals.pixel(i, j);
    return Eigen::Vector3d(2.0 * p[0] / 65535 - 1, 2.0 * p[1] / 65535 - 1, 2.0 * p[2] / 65535 - 1);
  };
  // Square to the view: the face looks back at the camera, -z in OpenCV's camera frame.
  const FrameImages square =
      drawBoxes(passSettings({Pass::Normals}), {{0, {0.2, 8, 8}, Eigen::Affine3d(Eigen::Translation3d(3, 0, 1))}}, camera);
  const std::uint16_t* centre = square.normals.pixel(kWidth / 2, kHeight / 2);
  EXPECT_NEAR(centre[0], 32768, 1);
  EXPECT_NEAR(centre[1], 32768, 1);
  EXPECT_EQ(centre[2], 0);
  // Turned: n_C = R_CW n_W at every pixel, with y down (a face tilted towards the sky has y < 0).
  Eigen::Affine3d X_LM = Eigen::Affine3d::Identity();
  X_LM.translate(Eigen::Vector3d(3, 0, 1)).rotate(R);
  const FrameImages turned = drawBoxes(passSettings({Pass::Normals}), {{0, {0.2, 10, 10}, X_LM}}, camera);
  const Eigen::Vector3d n_C = geometry::cameraPose(camera).inverse().linear() * (R * -Eigen::Vector3d::UnitX());
  ASSERT_LT(n_C.y(), -0.2) << "the test's face is tilted towards the sky";
  ASSERT_GT(n_C.x(), 0.2) << "and turned towards the camera's right (world -y)";
  double worst = 0;
  for (int j = 0; j < kHeight; j += 7)
    for (int i = 0; i < kWidth; i += 7) worst = std::max(worst, (decoded(turned.normals, i, j) - n_C).norm());
  EXPECT_LT(worst, 1e-3);
}

TEST(Passes, GroundBackgroundAndFramesAreNothingInEveryPass) {
  Settings settings = passSettings({Pass::Color, Pass::Depth, Pass::Ids, Pass::Normals});
  settings.showFrames = true;
  geometry::Bounds stage;
  stage.extend(Eigen::Vector3d(-1, -1, 0));
  stage.extend(Eigen::Vector3d(1, 1, 0.8));
  const geometry::Camera camera = test::framedCamera(stage, kWidth, kHeight);
  const FrameImages passes =
      drawBoxes(settings, {{0, {0.4, 0.4, 0.8}, Eigen::Affine3d(Eigen::Translation3d(0, 0, 0.4))}}, camera);
  // The bottom row is ground in the colour pass, the top row background.
  for (const int j : {0, kHeight - 1}) {
    EXPECT_EQ(passes.depth.at(kWidth / 2, j), 0.0f) << j;
    EXPECT_EQ(passes.ids.at(kWidth / 2, j), 0) << j;
    EXPECT_EQ(passes.normals.at(kWidth / 2, j, 0) + passes.normals.at(kWidth / 2, j, 2), 0) << j;
  }
  const Eigen::Vector2d c = projectToImage(camera, kWidth, kHeight, Eigen::Vector3d(0, 0, 0.4));
  EXPECT_EQ(passes.ids.at(static_cast<int>(c.x()), static_cast<int>(c.y())), 1);
  EXPECT_GT(passes.depth.at(static_cast<int>(c.x()), static_cast<int>(c.y())), 1.0f);
}

TEST(Passes, TheColourPassIsTheSameWithThemOrWithout) {
  geometry::Bounds stage;
  stage.extend(Eigen::Vector3d(-1, -1, 0));
  stage.extend(Eigen::Vector3d(1, 1, 0.8));
  const geometry::Camera camera = test::framedCamera(stage, kWidth, kHeight);
  const std::vector<Box> box = {{0, {0.4, 0.4, 0.8}, Eigen::Affine3d(Eigen::Translation3d(0, 0, 0.4))}};
  for (const AntiAliasing aa : {AntiAliasing::Msaa, AntiAliasing::Fxaa}) {
    const FrameImages alone = drawBoxes(passSettings({Pass::Color}, aa), box, camera);
    const FrameImages all = drawBoxes(passSettings({Pass::Color, Pass::Depth, Pass::Ids, Pass::Normals}, aa), box, camera);
    EXPECT_TRUE(alone.color == all.color) << "aa " << static_cast<int>(aa);
  }
}

TEST(Passes, DrawingColourIntoAnImageNeedsTheColourPassAndIdsNeedSixteenBits) {
  Renderer r(passSettings({Pass::Depth}));
  const std::vector<Eigen::Isometry3d> X_WL{Eigen::Isometry3d::Identity()};
  image::Image colour;
  EXPECT_THROW(r.draw(X_WL, lookingAlongX(), colour), std::invalid_argument);
  Renderer ids(passSettings({Pass::Ids}));
  Instance far;
  far.mesh = ids.addMesh(geometry::makeBox({1, 1, 1}));
  far.attachment.link = 65534;  // id 65535: the last that fits
  EXPECT_NO_THROW(ids.setInstances({far}));
  far.attachment.link = 65535;
  EXPECT_THROW(ids.setInstances({far}), std::invalid_argument);
}

}  // namespace
}  // namespace articula::render
