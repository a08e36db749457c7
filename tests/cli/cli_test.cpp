// The command line, end to end: the real executable run as a user runs it.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "cli/frames.hpp"
#include "common/error.hpp"
#include "run_support.hpp"

namespace articula::cli {
namespace {

// Runs the articula executable through the shell; `args` is appended verbatim.
test::ShellResult runArticula(const std::string& args, bool mergeStderr = false) {
  return test::capture(std::string(ARTICULA_EXE) + " " + args + (mergeStderr ? " 2>&1" : " 2>/dev/null"));
}

TEST(Cli, HelpListsEveryCommand) {
  const test::ShellResult r = runArticula("--help");
  EXPECT_EQ(r.exitCode, 0);
  for (const char* command : {"render", "pose", "curves", "compare", "preview"})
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
  const test::ShellResult r = runArticula("pose " ARTICULA_SOURCE_DIR "/scenes/ur5.yaml --allow-path " ARTICULA_SOURCE_DIR
                               "/assets --joints 0,0,0,0,0,0");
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
  const test::ShellResult r = runArticula("pose " ARTICULA_SOURCE_DIR "/scenes/ur5.yaml --allow-path " ARTICULA_SOURCE_DIR
                               "/assets --joints 1,2", true);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("--joints: expected 6 values, one per joint in declaration order (shoulder_pan, "
                       "shoulder_lift, elbow, wrist_1, wrist_2, wrist_3), got 2"),
            std::string::npos) << r.output;
}

TEST(Cli, ABadSceneExitsTwoWithALocatedMessage) {
  const std::filesystem::path dir = std::filesystem::path(ARTICULA_BINARY_DIR) / "cli_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "bad.yaml") << "articula: 1\nfigure:\n  links: [{name: base, colour: red}]\n";
  const test::ShellResult r = runArticula("pose " + (dir / "bad.yaml").string(), true);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.output.find("bad.yaml:3:24: error: unknown key 'colour' in link 1"), std::string::npos) << r.output;
}

TEST(FrameList, ParsesRangesStepsAndLists) {
  EXPECT_EQ(parseFrameList("0-3", 10), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(parseFrameList("0-9x4", 10), (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(parseFrameList("5,1-2,5", 10), (std::vector<int>{1, 2, 5}));
  EXPECT_EQ(parseFrameList("7", 10), (std::vector<int>{7}));
}

TEST(FrameList, RejectsBadRanges) {
  for (const char* bad : {"", "3-1", "0-10", "-1", "a-b", "0-4x0", "1,,2", "0-"})
    EXPECT_THROW(parseFrameList(bad, 10), InputError) << bad;
}

TEST(OutputPatternTest, FillsTheFrameNumber) {
  EXPECT_EQ(OutputPattern("out/f_####.png").path(42), "out/f_0042.png");
  EXPECT_EQ(OutputPattern("out/f_%04d.png").path(42), "out/f_0042.png");
  EXPECT_EQ(OutputPattern("f%d.png").path(12345), "f12345.png");
  EXPECT_EQ(OutputPattern("f_##.png").path(123), "f_123.png");
}

TEST(OutputPatternTest, RejectsPatternsWithoutOneField) {
  for (const char* bad : {"out/frame.png", "a_##_##.png", "a_%s.png", "a_#%d.png", "dir_##/f.png"})
    EXPECT_THROW(OutputPattern{bad}, InputError) << bad;
}

TEST(ImageSize, IsRefusedBeforeAllocating) {
  int w = 0, h = 0;
  parseSize("320x240", w, h);
  EXPECT_EQ(w, 320);
  EXPECT_EQ(h, 240);
  EXPECT_THROW(parseSize("100000x100000", w, h), InputError);
  EXPECT_THROW(parseSize("0x10", w, h), InputError);
  EXPECT_THROW(parseSize("10by10", w, h), InputError);
}

}  // namespace
}  // namespace articula::cli

namespace articula::cli {
namespace {

const char* fakeEnv(const char* name) {
  static const std::map<std::string, std::string> env{{"SLURM_ARRAY_TASK_ID", "7"}, {"SLURM_ARRAY_TASK_MIN", "5"},
                                                      {"SLURM_ARRAY_TASK_MAX", "8"}};
  const auto it = env.find(name);
  return it == env.end() ? nullptr : it->second.c_str();
}

const char* k8sEnv(const char* name) { return std::string(name) == "JOB_COMPLETION_INDEX" ? "2" : nullptr; }
const char* noEnv(const char*) { return nullptr; }

TEST(Shards, CoverEveryFrameOnceInContiguousChunks) {
  std::vector<int> frames;
  for (int f = 0; f < 23; f += 2) frames.push_back(f);
  std::vector<int> all;
  for (int k = 0; k < 5; ++k) {
    const std::vector<int> part = shardFrames(frames, {k, 5});
    EXPECT_GE(part.size(), 2u);
    EXPECT_LE(part.size(), 3u);
    all.insert(all.end(), part.begin(), part.end());
  }
  EXPECT_EQ(all, frames);
  EXPECT_TRUE(shardFrames({1, 2}, {3, 4}).size() <= 1);
}

TEST(Shards, ParseAndComeFromTheEnvironment) {
  EXPECT_EQ(parseShard("2/4").index, 2);
  EXPECT_EQ(parseShard("2/4").count, 4);
  for (const char* bad : {"4/4", "-1/4", "1", "a/b", "1/0"}) EXPECT_THROW(parseShard(bad), InputError) << bad;
  const Shard slurm = shardFromEnvironment(fakeEnv, 0);
  EXPECT_EQ(slurm.index, 2);
  EXPECT_EQ(slurm.count, 4);
  EXPECT_EQ(shardFromEnvironment(k8sEnv, 3).index, 2);
  EXPECT_THROW(shardFromEnvironment(k8sEnv, 0), InputError);
  EXPECT_THROW(shardFromEnvironment(noEnv, 4), InputError);
}

}  // namespace
}  // namespace articula::cli
