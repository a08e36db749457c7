// `articula import` end to end: the written YAML scene poses as its URDF, text for text; the
// output folder is created; a bad URDF exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/bad_corpus.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula::cli {
namespace {

namespace fs = std::filesystem;

std::string robots() { return (test::source() / "tests/data/robots").string(); }

// stdout alone, and the exit code.
test::ShellResult run(const std::string& args) {
  return test::capture(test::articulaExe() + " " + args + " 2>/dev/null");
}

void expectSamePose(const std::string& urdf, const std::string& options, const std::string& joints) {
  SCOPED_TRACE(urdf);
  const fs::path out = test::freshDir("import", fs::path(urdf).stem().string()) / "missing/folder/robot.yaml";
  const test::ShellResult imported = run("import " + urdf + " " + options + " -o " + out.string());
  ASSERT_EQ(imported.exitCode, 0);
  EXPECT_EQ(imported.output.rfind("wrote " + out.string() + ": ", 0), 0u) << imported.output;
  ASSERT_TRUE(fs::exists(out));
  EXPECT_EQ(test::listing(out.parent_path()), std::vector<std::string>{"robot.yaml"});  // no temporary left
  for (const char* time : {"0", "1.3"}) {
    const std::string args = " " + options + " --time " + std::string(time) + (joints.empty() ? "" : " --joints " + joints);
    const test::ShellResult fromUrdf = run("pose " + urdf + args);
    const test::ShellResult fromYaml = run("pose " + out.string() + args);
    ASSERT_EQ(fromUrdf.exitCode, 0);
    ASSERT_EQ(fromYaml.exitCode, 0);
    EXPECT_EQ(fromYaml.output, fromUrdf.output);
  }
}

TEST(Import, TheSceneGivesTheUrdfsPoseBitForBit) {
  const std::string packages = "--collision --package-path " + robots();
  expectSamePose(robots() + "/ur_description/urdf/ur5.urdf", packages, "0.1,-1.2,2.3,-0.4,0.5,3.1");
  expectSamePose(robots() + "/panda_description/urdf/panda.urdf", packages, "0.1,0.2,0.3,-1,0.5,1,0.7,0.01");
  // At the sweep's times: the clip comes along too. Its meshes are named relative to the YAML,
  // outside its folder: the scene needs them allowed.
  expectSamePose((test::source() / "tests/data/urdf/legged.urdf").string(),
                 "--allow-path " + (test::source() / "tests/data/urdf").string(), "");
}

TEST(Import, WithoutOutputPrintsTheScene) {
  const test::ShellResult r = run("import " + (test::source() / "tests/data/urdf/legged.urdf").string());
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("\narticula: 1\nunits: {length: m, angle: rad}\n"), std::string::npos) << r.output;
}

TEST(Import, ABadUrdfExitsTwoAndWritesNothing) {
  const fs::path dir = test::freshDir("import", "bad");
  const fs::path out = dir / "sub/robot.yaml";
  const test::Outcome r =
      test::runExecutable("import " + (test::urdfCorpus() / "cycle.urdf").string() + " -o " + out.string());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("cycle.urdf:"), std::string::npos) << r.err;
  EXPECT_TRUE(test::listing(dir).empty());
}

}  // namespace
}  // namespace articula::cli
