// The stage and what comes of it without a GL context: the poses the frame loop draws, the
// bounds over the clip, and the stamp that tells a resumed render which frames are current.
#include "pipeline/stage.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "common/fingerprint.hpp"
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
