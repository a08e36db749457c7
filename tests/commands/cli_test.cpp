// The command line, end to end: the real executable run as a user runs it, on commands that make
// no GL context (those that draw are tested in tests/cli).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "support/bad_corpus.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula::cli {
namespace {

// A file in the repository, for a command line.
std::string source(const char* relative) { return test::sourcePath(relative).string(); }

// Runs the articula executable through the shell; `args` is appended verbatim.
test::ShellResult runArticula(const std::string& args, bool mergeStderr = false) {
  return test::capture(test::articulaExe() + " " + args + (mergeStderr ? " 2>&1" : " 2>/dev/null"));
}

TEST(Cli, HelpListsEveryCommand) {
  const test::ShellResult r = runArticula("--help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* command : {"render", "pose", "curves", "import", "compare", "preview"})
    EXPECT_NE(r.output.find(std::string("  ") + command), std::string::npos) << command << " missing from\n" << r.output;
}

TEST(Cli, VersionPrintsTheVersion) {
  const test::ShellResult r = runArticula("--version");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_EQ(r.output.rfind("articula ", 0), 0u) << r.output;
}

TEST(Cli, AnUnknownCommandExitsTwoWithUsage) {
  const test::ShellResult r = runArticula("rendr scene.yaml", true);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("unknown command 'rendr'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("usage: articula"), std::string::npos) << r.output;
}

TEST(Cli, AnUnknownOptionExitsTwoWithUsage) {
  const test::ShellResult r = runArticula("pose --bogus x.yaml", true);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("usage: articula"), std::string::npos) << r.output;
}

TEST(Cli, NoCommandExitsTwo) { EXPECT_EQ(runArticula("").exitCode, 2); }

TEST(Cli, PosePrintsJsonThatReadsBackExactly) {
  const test::ShellResult r = runArticula("pose " + source("scenes/ur5.yaml") + " --joints 0,0,0,0,0,0");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(r.output.rfind("{\"time\": 0,", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("\"end_effector\": {\"link\": \"wrist_3\""), std::string::npos) << r.output;
  // The UR5 flange at q = 0, as published: (-0.81725, -0.19145, -0.005491), rotated by
  // [[1,0,0],[0,0,-1],[0,1,0]], which is psi_x = 90 degrees.
  const std::size_t at = r.output.find("\"state\": [");
  ASSERT_NE(at, std::string::npos) << r.output;
  const char* p = r.output.c_str() + at + 10;
  const double expected[6] = {-0.81725, -0.19145, -0.005491, 1.5707963267948966, 0, 0};
  for (const double e : expected) {
    char* end = nullptr;
    EXPECT_NEAR(std::strtod(p, &end), e, 1e-12) << r.output;
    ASSERT_NE(end, p);
    p = end + 1;
  }
}

TEST(Cli, PoseSaysHowManyJointValuesItExpects) {
  const test::ShellResult r = runArticula("pose " + source("scenes/ur5.yaml") + " --joints 1,2", true);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("--joints: expected 6 values, one per joint in declaration order (shoulder_pan, "
                       "shoulder_lift, elbow, wrist_1, wrist_2, wrist_3), got 2"),
            std::string::npos) << r.output;
}

// The text between `"key": ` and the next line's start: one line of pose's JSON.
std::string jsonLine(const std::string& output, const std::string& key) {
  const std::size_t at = output.find("\"" + key + "\": ");
  if (at == std::string::npos) return "(no " + key + ")";
  return output.substr(at, output.find('\n', at) - at);
}

TEST(Cli, PoseNamesItsUnitsJointsAndMimics) {
  const std::string scene = source("tests/data/scenes/gripper.yaml");
  const test::ShellResult r = runArticula("pose " + scene + " --time 1");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_EQ(jsonLine(r.output, "units"),
            "\"units\": {\"length\": \"m\", \"angle\": \"rad\"}, \"scene_units\": {\"length\": \"m\", \"angle\": \"deg\"},");
  // Halfway through the clip: 30 degrees, half a turn, the fingers 0.02 m apart each.
  EXPECT_EQ(jsonLine(r.output, "joints"),
            "\"joints\": {\"shoulder_pan_joint\": 0.5235987755982988, \"wrist_joint\": 3.141592653589793, "
            "\"finger_joint\": 0.02, \"right_finger_joint\": 0.02},");
  EXPECT_EQ(jsonLine(r.output, "mimics"),
            "\"mimics\": {\"right_finger_joint\": {\"of\": \"finger_joint\", \"multiplier\": 1, \"offset\": 0}},");
}

TEST(Cli, PoseTakesJointsByNameOrInOrderAndMimicsFollow) {
  const std::string scene = source("tests/data/scenes/gripper.yaml");
  const test::ShellResult inOrder = runArticula("pose " + scene + " --joints 30,90,0.01");
  const test::ShellResult byName =
      runArticula("pose " + scene + " --joints finger_joint=0.01,wrist_joint=90,shoulder_pan_joint=30");
  ASSERT_EQ(inOrder.exitCode, 0) << inOrder.output;
  ASSERT_EQ(byName.exitCode, 0) << byName.output;
  EXPECT_EQ(inOrder.output, byName.output);
  EXPECT_NE(inOrder.output.find("\"finger_joint\": 0.01, \"right_finger_joint\": 0.01}"), std::string::npos)
      << inOrder.output;
  // A joint not named keeps the animation's value at --time.
  const test::ShellResult some = runArticula("pose " + scene + " --time 2 --joints finger_joint=0.01");
  ASSERT_EQ(some.exitCode, 0) << some.output;
  EXPECT_NE(some.output.find("\"shoulder_pan_joint\": 1.047197551196597"), std::string::npos) << some.output;
}

TEST(Cli, PosePlaysBackTheRecordedUr5Trajectory) {
  // scenes/ur5_recorded.json at 2 s (a sample): the shoulder pan at its 1.2 rad peak; the keyed
  // wrist_3 channel half way through its turn.
  const test::ShellResult r = runArticula("pose " + source("scenes/ur5_recorded.yaml") + " --time 2");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(r.output.find("\"shoulder_pan_joint\": 1.2, "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\"wrist_3_joint\": 3.141592653589793}"), std::string::npos) << r.output;
}

// The examples' meshes are in articula's asset library, outside scenes/: every example loads
// (its mesh paths resolved and allowed) with no flag and no ARTICULA_ALLOW_PATH.
TEST(Cli, EveryExampleSceneLoadsWithNoFlag) {
  int scenes = 0;
  for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("scenes"))) {
    if (e.path().extension() != ".yaml") continue;
    ++scenes;
    const test::ShellResult r =
        test::capture("env -u ARTICULA_ALLOW_PATH " + test::articulaExe() + " pose " + e.path().string() + " 2>&1");
    EXPECT_EQ(r.exitCode, 0) << e.path() << ":\n" << r.output;
  }
  EXPECT_GE(scenes, 6);
}

TEST(Cli, ABadSceneExitsTwoWithALocatedMessage) {
  const std::filesystem::path dir = test::binaryPath("cli_test");
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "articula: 1\nfigure:\n  links: [{name: base, colour: red}]\n";
  const test::ShellResult r = runArticula("pose " + (dir / "bad.yaml").string(), true);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("bad.yaml:3:24: error: unknown key 'colour' in link 1"), std::string::npos) << r.output;
}

// ---- Usage errors of the commands that draw: refused before a context is made ----------------

TEST(Preview, NoFilesIsAUsageError) {
  const std::string mesh = source("tests/data/meshes/box_ascii.stl");
  std::string out;
  EXPECT_EQ(test::runShell(test::articulaExe() + " preview", &out), 2) << out;
  EXPECT_NE(out.find("usage"), std::string::npos) << out;
  EXPECT_EQ(test::runShell(test::articulaExe() + " preview " + mesh + " --views 0", &out), 2)
      << out;
}

// A folder is searched for the mesh files the loader reads; one without any (hidden ones do not
// count) is named, before a GL context is made, and nothing is written.
TEST(Preview, AFolderWithoutMeshFilesIsAnErrorNamingIt) {
  const std::filesystem::path dir = test::freshDir("cli_test", "preview_no_meshes");
  std::filesystem::create_directories(dir / "assets" / "docs");
  std::filesystem::create_directories(dir / "assets" / ".cache");
  std::ofstream(dir / "assets" / "docs" / "README.md") << "no meshes here\n";
  std::ofstream(dir / "assets" / "arm.mtl") << "newmtl a\n";
  std::filesystem::copy_file(test::sourcePath("tests/data/meshes/box_ascii.stl"), dir / "assets" / ".cache" / "box.stl");
  std::filesystem::copy_file(test::sourcePath("tests/data/meshes/box_ascii.stl"), dir / "assets" / ".box.stl");
  const test::Outcome o =
      test::runExecutable("preview " + (dir / "assets").string() + " -o " + (dir / "out" / "sheet.png").string());
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_EQ(o.err, "articula: error: preview: no mesh files (.obj .stl .ply .gltf .glb .dae .fbx) under '" +
                       (dir / "assets").string() + "'\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "out"));
}

TEST(Render, ATooLargeSizeIsRefusedBeforeAnythingHappens) {
  std::string out;
  EXPECT_EQ(test::runShell(test::articulaExe() +
                               " render " + source("scenes/ur5.yaml") + " --size 100000x100000",
                           &out),
            2)
      << out;
  EXPECT_NE(out.find("--size '100000x100000' is outside 1x1 to 8192x8192 pixels"),
            std::string::npos)
      << out;
}

// ROS_PACKAGE_PATH is read by the command line (never by the scene module): its folders are
// searched after --package-path's.
TEST(Cli, RosPackagePathFindsAUrdfsPackages) {
  const std::string robot = (test::source() / "tests/data/robots/panda_description/urdf/panda.urdf").string();
  const test::Outcome found = test::runExecutable("pose " + robot + " --collision",
                                                  "ROS_PACKAGE_PATH=/nonexistent:" +
                                                      (test::source() / "tests/data").string());
  EXPECT_EQ(found.exitCode, 0) << found.err;
  const test::Outcome missing = test::runExecutable("pose " + robot + " --collision", "ROS_PACKAGE_PATH=");
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_NE(missing.err.find("unknown package 'moveit_resources_panda_description'"), std::string::npos) << missing.err;
  EXPECT_NE(missing.err.find("note: no package folders to search: pass --package-path DIR (or set ROS_PACKAGE_PATH)"),
            std::string::npos)
      << missing.err;
}

}  // namespace
}  // namespace articula::cli
