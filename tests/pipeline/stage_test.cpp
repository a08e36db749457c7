// The stage and what comes of it without a GL context: the poses the frame loop draws, the
// bounds over the clip, and the stamp that tells a resumed render which frames are current.
#include "pipeline/stage.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "common/fingerprint.hpp"
#include "geometry/framing.hpp"
#include "pipeline/cameras.hpp"
#include "pipeline/readings.hpp"
#include "pipeline/render_stamp.hpp"
#include "support/paths.hpp"

namespace articula::pipeline {
namespace {

const std::filesystem::path kScene =
    test::sourcePath("tests/data/scenes/reliability_arm.yaml");

TEST(Stage, BoundsCoverEveryPosedMeshOfTheClip) {
  const scene::Scene scene = scene::loadScene(kScene);
  const Stage stage = buildStage(scene);
  ASSERT_EQ(stage.instances.size(), 3u);
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  for (int f = 0; f < scene.frameCount(); ++f) {
    poseAt(scene, scene.frameTime(f), q, X_WL);
    for (const Eigen::Isometry3d& X : X_WL) {
      const Eigen::Vector3d p_W = X.translation();
      EXPECT_TRUE((p_W.array() >= stage.bounds.min.array()).all() && (p_W.array() <= stage.bounds.max.array()).all())
          << "frame " << f << ": " << p_W.transpose();
    }
  }
}

TEST(Stage, SpreadFramesAreEveryFrameUpToTheCountAndIncludeBothEnds) {
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(spreadFrame(i, 1000, 1000), i);
  EXPECT_EQ(spreadFrame(0, 1, 5), 0);
  EXPECT_EQ(spreadFrame(0, kBoundsFrames, 9999999), 0);
  EXPECT_EQ(spreadFrame(kBoundsFrames - 1, kBoundsFrames, 9999999), 9999998);
  int previous = -1;
  for (int i = 0; i < kBoundsFrames; ++i) {
    const int f = spreadFrame(i, kBoundsFrames, 9999999);
    ASSERT_GT(f, previous);
    ASSERT_LE(f - previous, 9999999 / (kBoundsFrames - 1) + 1);
    previous = f;
  }
}

// A clip of almost 10 million frames (issue 19: bounding every frame for the automatic camera
// took 71 s): its bounds are taken at kBoundsFrames frames, both ends among them. An arm swept
// from +x (frame 0) to +y (the last frame) reaches both.
TEST(Stage, ALongClipIsBoundedAtEvenlySpreadFramesWithBothEnds) {
  const scene::Scene scene = scene::parseScene(R"(articula: 1
units: {length: m, angle: deg}
figure:
  links:
    - name: base
    - name: arm
      joint: {type: revolute, axis: [0, 0, 1]}
      meshes: [{shape: box, size: [1, 0.1, 0.1], origin: [0.5, 0, 0]}]
animation:
  fps: 30
  duration: 333333
  channels:
    - {joint: arm, interpolation: linear, keys: [[0, 0], [333333, 90]]}
)",
                                               "long_clip.yaml");
  ASSERT_EQ(scene.frameCount(), 9999991);
  const Stage stage = buildStage(scene);
  // The far corner, (1, 0.05) from the joint, reaches sqrt(1 + 0.05^2) in x at 2.9 degrees and in
  // y at 87.1: between two sampled frames 0.0009 degrees apart, so within 1e-9.
  const double reach = std::sqrt(1.0 + 0.05 * 0.05);
  EXPECT_NEAR(stage.bounds.max.x(), reach, 1e-9);
  EXPECT_NEAR(stage.bounds.max.y(), reach, 1e-9);
  EXPECT_NEAR(stage.bounds.min.y(), -0.05, 1e-9);  // frame 0
  EXPECT_NEAR(stage.bounds.min.x(), -0.05, 1e-9);  // the last frame, at 90 degrees
}

// The framing points: each instance's support points posed, frame after frame; a clip longer than
// kFramingFrames (the UR5's sweep, 360 frames) sampled evenly with both ends; a mesh that has not
// moved since the last sampled frame is not repeated.
TEST(Stage, FramingPointsAreTheSupportPointsPosedOverTheClip) {
  scene::LoadOptions options;
  options.packagePaths = {test::sourcePath("tests/data/robots")};
  options.geometry = scene::UrdfGeometry::Collision;
  const scene::Scene scene = scene::loadScene(test::sourcePath("tests/data/robots/ur_description/urdf/ur5.urdf"), options);
  ASSERT_GT(scene.frameCount(), kFramingFrames);
  const Stage stage = buildStage(scene);
  ASSERT_EQ(stage.rootRelativeFramingPoints.size(), stage.framingPoints.size());
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  const auto posedSupport = [&](int f) {
    poseAt(scene, scene.frameTime(f), q, X_WL);
    std::vector<Eigen::Vector3d> points;
    for (const render::Instance& instance : stage.instances) {
      const Eigen::Affine3d X_WM = X_WL[static_cast<std::size_t>(instance.attachment.link)] * instance.attachment.X_LM;
      for (const Eigen::Vector3d& p_M : geometry::supportPoints(stage.meshes[static_cast<std::size_t>(instance.mesh)]))
        points.push_back(X_WM * p_M);
    }
    return points;
  };
  // The first frame: every mesh, in order.
  const std::vector<Eigen::Vector3d> first = posedSupport(0);
  ASSERT_GT(first.size(), 0u);
  ASSERT_LT(first.size(), stage.framingPoints.size());
  for (std::size_t i = 0; i < first.size(); ++i) EXPECT_TRUE(stage.framingPoints[i] == first[i]) << i;
  // The last frame's points are all there (the last frames of the sweep move the last joint: its
  // mesh's points are the last ones).
  const std::vector<Eigen::Vector3d> last = posedSupport(scene.frameCount() - 1);
  for (const Eigen::Vector3d& p : last)
    EXPECT_NE(std::find(stage.framingPoints.begin(), stage.framingPoints.end(), p), stage.framingPoints.end()) << p.transpose();
  EXPECT_TRUE(stage.framingPoints.back() == last.back());
  // A sweep moves one joint at a time: far fewer points than every mesh at every sampled frame.
  EXPECT_LT(stage.framingPoints.size(), first.size() * kFramingFrames * 3 / 4);
  for (std::size_t i = 0; i < stage.framingPoints.size(); ++i) {  // the root stands at the origin
    EXPECT_TRUE(stage.rootRelativeFramingPoints[i] == stage.framingPoints[i] - X_WL[0].translation()) << i;
    const Eigen::Vector3d& p = stage.framingPoints[i];  // posed mesh vertices, inside the posed boxes
    EXPECT_TRUE((p.array() >= stage.bounds.min.array() - 1e-9).all() && (p.array() <= stage.bounds.max.array() + 1e-9).all());
  }
}

// A joint sweep's shots (a turn each): each begins with every mesh framed at the turn's first
// frame, whatever moved before; the automatic camera holds still within a shot and reframes at
// the cut, while a fixed or orbiting camera keeps the clip's framing.
TEST(Stage, AJointSweepIsFramedShotByShot) {
  scene::LoadOptions options;
  options.packagePaths = {test::sourcePath("tests/data/robots")};
  options.geometry = scene::UrdfGeometry::Collision;
  const scene::Scene scene = scene::loadScene(test::sourcePath("tests/data/robots/ur_description/urdf/ur5.urdf"), options);
  const Stage stage = buildStage(scene);
  ASSERT_EQ(stage.shots.size(), 6u);  // six joints, 2 s each
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  const CameraRig rig(scene, stage, 160, 90);
  for (std::size_t i = 0; i < stage.shots.size(); ++i) {
    const double start = 2.0 * static_cast<double>(i);
    EXPECT_EQ(stage.shots[i].start, start) << i;
    poseAt(scene, start, q, X_WL);
    const std::span<const Eigen::Vector3d> points = stage.shotPoints(i);
    std::size_t k = 0;
    for (const render::Instance& instance : stage.instances) {
      const Eigen::Affine3d X_WM = X_WL[static_cast<std::size_t>(instance.attachment.link)] * instance.attachment.X_LM;
      for (const Eigen::Vector3d& p_M : geometry::supportPoints(stage.meshes[static_cast<std::size_t>(instance.mesh)])) {
        ASSERT_LT(k, points.size()) << i;
        EXPECT_TRUE(points[k++] == X_WM * p_M) << "shot " << i << ", point " << k - 1;
      }
    }
    const geometry::Camera first = rig.at(0, start, X_WL), last = rig.at(0, start + 59.0 / 30.0, X_WL);
    EXPECT_TRUE(first.position == last.position && first.target == last.target) << "shot " << i;
  }
  const geometry::Camera shoulder = rig.at(0, 0.0, X_WL), wrist = rig.at(0, 10.0, X_WL);
  EXPECT_GT((shoulder.position - wrist.position).norm(), 0.1);  // the wrist's turn is seen closer
}

// A moving root: the root-relative points are the world ones less the root's position at their frame.
TEST(Stage, RootRelativeFramingPointsFollowAWalkingRoot) {
  const scene::Scene scene = scene::loadScene(test::sourcePath("scenes/walker.yaml"), {{test::sourcePath("assets")}});
  ASSERT_LE(scene.frameCount(), kFramingFrames);
  const Stage stage = buildStage(scene);
  const std::size_t perFrame = stage.framingPoints.size() / static_cast<std::size_t>(scene.frameCount());
  ASSERT_EQ(perFrame * static_cast<std::size_t>(scene.frameCount()), stage.framingPoints.size());
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  for (int f = 0; f < scene.frameCount(); ++f) {
    poseAt(scene, scene.frameTime(f), q, X_WL);
    for (std::size_t i = perFrame * static_cast<std::size_t>(f); i < perFrame * static_cast<std::size_t>(f + 1); ++i)
      ASSERT_TRUE((stage.framingPoints[i] - stage.rootRelativeFramingPoints[i]).isApprox(X_WL[0].translation(), 1e-12)) << f;
  }
  // The walker travels 1.2 m along x; relative to its root it stays within its own size.
  Eigen::Array3d lo = Eigen::Array3d::Constant(1e9), hi = -lo, relLo = lo, relHi = hi;
  for (std::size_t i = 0; i < stage.framingPoints.size(); ++i) {
    lo = lo.min(stage.framingPoints[i].array());
    hi = hi.max(stage.framingPoints[i].array());
    relLo = relLo.min(stage.rootRelativeFramingPoints[i].array());
    relHi = relHi.max(stage.rootRelativeFramingPoints[i].array());
  }
  EXPECT_GT(hi.x() - lo.x(), (relHi.x() - relLo.x()) + 1.0);
}

TEST(Stage, AFigureWithoutMeshesIsFramedByItsLinkOrigins) {
  const scene::Scene scene = scene::loadScene(test::sourcePath("tests/data/scenes/no_meshes.yaml"));
  const Stage stage = buildStage(scene);
  ASSERT_TRUE(stage.instances.empty());
  ASSERT_EQ(scene.figure.linkCount(), 3);
  // The base stands still: framed on the first frame only; the arm turns and the tip swings.
  const auto frames = static_cast<std::size_t>(scene.frameCount());
  ASSERT_EQ(stage.framingPoints.size(), 3 + 2 * (frames - 1));
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> X_WL;
  poseAt(scene, scene.frameTime(0), q, X_WL);
  for (std::size_t l = 0; l < 3; ++l) EXPECT_TRUE(stage.framingPoints[l] == X_WL[l].translation()) << l;
  poseAt(scene, scene.frameTime(scene.frameCount() - 1), q, X_WL);
  EXPECT_TRUE(stage.framingPoints.rbegin()[1] == X_WL[1].translation());
  EXPECT_TRUE(stage.framingPoints.back() == X_WL[2].translation());
  EXPECT_TRUE(X_WL[2].translation().isApprox(Eigen::Vector3d(0, 1, 0.5), 1e-12)) << "the tip swung to +y";
}

TEST(Stage, InstancesCarryTheScenesAttachmentsUnchanged) {
  const scene::Scene scene = scene::loadScene(kScene);
  const Stage stage = buildStage(scene);
  ASSERT_EQ(stage.instances.size(), scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const geometry::MeshAttachment& given = scene.meshes[m].attachment;
    const geometry::MeshAttachment& drawn = stage.instances[m].attachment;
    EXPECT_EQ(drawn.link, given.link) << m;
    EXPECT_TRUE(drawn.X_LM.matrix() == given.X_LM.matrix()) << m;
    EXPECT_TRUE(drawn.color == given.color) << m;
  }
}

TEST(Stage, PoseWithJointsKeepsTheAnimatedRootAndTakesTheGivenJoints) {
  const scene::Scene scene = scene::loadScene(kScene);
  std::vector<double> q;
  std::vector<Eigen::Isometry3d> animated, given;
  poseAt(scene, 1.0, q, animated);
  poseWithJoints(scene, 1.0, q, given);  // the animation's own values: the same poses
  ASSERT_EQ(given.size(), animated.size());
  for (std::size_t l = 0; l < given.size(); ++l) EXPECT_TRUE(given[l].isApprox(animated[l])) << l;
  const std::vector<double> zero(q.size(), 0.0);
  poseWithJoints(scene, 1.0, zero, given);
  EXPECT_FALSE(animated[2].linear().isIdentity(1e-9));  // at 1 s the shoulder has turned 90 degrees
  EXPECT_TRUE(given[2].linear().isIdentity(1e-12));
  EXPECT_TRUE(given[2].translation().isApprox(Eigen::Vector3d(0, 0, 0.5))) << given[2].translation().transpose();
}

// (The end effector's pose is checked against the UR5's published flange by tests/commands.)
TEST(Readings, ARootWithoutARotationTrackHasNoAngles) {
  EXPECT_TRUE(rootAnglesAt(scene::loadScene(kScene), 0.5).isZero());
}

TEST(RenderStamp, IsEqualForEqualInputsAndChangesWithTheSettings) {
  const scene::Scene scene = scene::loadScene(kScene);
  const Stage stage = buildStage(scene);
  const render::Settings settings;
  const io::PngOptions png;
  const std::string stamp = renderStamp(scene, stage, settings, png);
  EXPECT_EQ(stamp.rfind("articula ", 0), 0u) << stamp;
  EXPECT_EQ(renderStamp(scene, stage, settings, png), stamp);
  render::Settings wider = settings;
  wider.width += 1;
  EXPECT_NE(renderStamp(scene, stage, wider, png), stamp);
  io::PngOptions level = png;
  level.level = 6;
  EXPECT_NE(renderStamp(scene, stage, settings, level), stamp);
  // Which links' frames are shown counts only when frames are shown.
  render::Settings frames = settings;
  frames.showFrames = true;
  render::Settings someFrames = frames;
  someFrames.frameLinks = {1};
  EXPECT_NE(renderStamp(scene, stage, frames, png), stamp);
  EXPECT_NE(renderStamp(scene, stage, someFrames, png), renderStamp(scene, stage, frames, png));
  render::Settings listOnly = settings;
  listOnly.frameLinks = {1};
  EXPECT_EQ(renderStamp(scene, stage, listOnly, png), stamp);
  // Levels of detail change the pixels, and each number of pixels its own.
  render::Settings lod = settings;
  lod.lodPixels = 0.5;
  render::Settings coarser = settings;
  coarser.lodPixels = 1;
  EXPECT_NE(renderStamp(scene, stage, lod, png), stamp);
  EXPECT_NE(renderStamp(scene, stage, lod, png), renderStamp(scene, stage, coarser, png));
}

// The stamp hashes the scene file's bytes themselves (then the meshes and settings), so it stays
// the value earlier versions wrote and a resumed render keeps their frames: recomputed here from
// the file's bytes, independently of how the scene keeps its fingerprint.
TEST(RenderStamp, HashesTheSceneTextThenTheMeshesThenTheSettings) {
  const scene::Scene scene = scene::loadScene(kScene);
  const Stage stage = buildStage(scene);
  const render::Settings settings;
  const io::PngOptions png;
  std::ifstream in(kScene, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Fingerprint expected;
  expected.add(text);
  for (const geometry::Mesh& mesh : stage.meshes)
    for (const geometry::MeshPart& part : mesh.parts) {
      expected.add(part.positions);
      expected.add(part.normals);
      expected.add(part.indices);
      expected.add(part.color ? std::vector<float>{part.color->x(), part.color->y(), part.color->z()}
                              : std::vector<float>{});
    }
  for (const std::int64_t v :
       {std::int64_t{settings.width}, std::int64_t{settings.height}, std::int64_t(settings.aa),
        std::int64_t{settings.transparentBackground}, std::int64_t{settings.showFrames}, std::int64_t{settings.shadows},
        std::int64_t{settings.ground}, std::int64_t{settings.backFaceCulling}, std::int64_t{png.level},
        std::int64_t(png.filter), std::int64_t{png.alpha}})
    expected.add(v);
  const std::string stamp = renderStamp(scene, stage, settings, png);
  EXPECT_EQ(stamp.substr(stamp.rfind(" render ") + 8), expected.hex()) << stamp;
}

}  // namespace
}  // namespace articula::pipeline
