// A robot's URDF rendered end to end: `articula render robot.urdf` writes a frame that shows the
// robot, visual or collision geometry (--collision), its package:// meshes found through
// --package-path.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "io/png.hpp"
#include "support/bad_corpus.hpp"
#include "support/run_support.hpp"

namespace {

namespace fs = std::filesystem;
using articula::test::runExecutable;
using articula::test::source;

// How many pixels differ from the top-left one (the background): the robot's.
int pixelsUnlikeTheCorner(const articula::image::Image& image) {
  int count = 0;
  const std::uint8_t* corner = image.pixel(0, 0);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      if (!std::equal(corner, corner + 3, image.pixel(x, y))) ++count;
  return count;
}

TEST(RenderUrdf, TheLeggedRobotRendersItsJointSweep) {
  const fs::path out = articula::test::freshDir("urdf_test", "legged");
  const auto o = runExecutable("render " + (source() / "tests/data/urdf/legged.urdf").string() +
                               " --size 160x120 -q --frames 0,15 -o " + (out / "f_####.png").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(articula::test::listing(out), (std::vector<std::string>{"f_0000.png", "f_0015.png"}));
  const articula::image::Image rest = articula::io::readPng(out / "f_0000.png");
  const articula::image::Image swept = articula::io::readPng(out / "f_0015.png");
  EXPECT_EQ(rest.width, 160);
  EXPECT_GT(pixelsUnlikeTheCorner(rest), 1000);
  EXPECT_NE(rest.rgba, swept.rgba) << "frame 15 is a quarter of the way through the first joint's sweep, at its limit";
}

TEST(RenderUrdf, TheUr5RendersItsCollisionMeshesFromPackages) {
  const fs::path out = articula::test::freshDir("urdf_test", "ur5");
  const std::string robot = (source() / "tests/data/robots/ur_description/urdf/ur5.urdf").string();
  const auto o = runExecutable("render " + robot + " --collision --package-path " +
                               (source() / "tests/data/robots").string() + " --size 160x120 -q --frames 0 -o " +
                               (out / "f_####.png").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_GT(pixelsUnlikeTheCorner(articula::io::readPng(out / "f_0000.png")), 1000);
  // Without the collision flag the visual meshes are named, and they are not in the repository.
  const auto visual = runExecutable("render " + robot + " --package-path " + (source() / "tests/data/robots").string() +
                                    " -q -o " + (out / "visual_####.png").string());
  EXPECT_EQ(visual.exitCode, 2);
  EXPECT_NE(visual.err.find("ur5.urdf:7:15: error: visual 1 of link 'base_link_inertia': mesh file"), std::string::npos)
      << visual.err;
  EXPECT_FALSE(fs::exists(out / "visual_0000.png"));
}

TEST(RenderUrdf, AMaterialColoursWhatHasNoneOfItsOwnAsInRviz) {
  // Both boxes name the red material; the glTF keeps its own blue-grey, the STL takes the red.
  const fs::path out = articula::test::freshDir("urdf_test", "materials");
  const auto o = runExecutable("render " + (source() / "tests/data/urdf/materials.urdf").string() + " --allow-path " +
                               (source() / "tests/data/meshes").string() + " --size 160x120 -q --frames 0 -o " +
                               (out / "f_####.png").string());
  ASSERT_EQ(o.exitCode, 0) << o.err;
  const articula::image::Image image = articula::io::readPng(out / "f_0000.png");
  int red = 0, blue = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      if (p[0] > p[2] + 80) ++red;
      if (p[2] > p[0] + 40) ++blue;
    }
  EXPECT_GT(red, 300) << "the STL in the material's red";
  EXPECT_GT(blue, 300) << "the glTF in its own colour";
}

}  // namespace
