// Which frames a render makes and where they go: frame lists, output patterns, image sizes and
// shards, parsed from what a user types.
#include "pipeline/frames.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace articula::pipeline {
namespace {

TEST(FrameList, ParsesRangesStepsAndLists) {
  EXPECT_EQ(parseFrameList("0-3", 10), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(parseFrameList("0-9x4", 10), (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(parseFrameList("5,1-2,5", 10), (std::vector<int>{1, 2, 5}));
  EXPECT_EQ(parseFrameList("7", 10), (std::vector<int>{7}));
}

// A step near the largest number neither overflows nor wraps to a negative frame (#19 item 6).
TEST(FrameList, AHugeStepTakesTheFirstFrameOnly) {
  EXPECT_EQ(parseFrameList("1-5x9223372036854775807", 10), (std::vector<int>{1}));
  EXPECT_EQ(parseFrameList("0-9x9223372036854775806", 10), (std::vector<int>{0}));
  EXPECT_THROW(parseFrameList("1-5x9223372036854775808", 10), InputError);  // past the largest number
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

TEST(OutputPatternTest, BesideReplacesTheFileNamesExtension) {
  EXPECT_EQ(OutputPattern("out/f_####.png").beside(".depth.png").path(42), "out/f_0042.depth.png");
  EXPECT_EQ(OutputPattern("out/f_%04d.png").beside(".json").path(42), "out/f_0042.json");
  EXPECT_EQ(OutputPattern("out/f_####").beside(".ids.png").path(7), "out/f_0007.ids.png");
  EXPECT_EQ(OutputPattern("out.v2/f_####_left.png").beside(".json").path(7), "out.v2/f_0007_left.json");
  EXPECT_EQ(OutputPattern("out/f.####.x.png").beside(".json").path(7), "out/f.0007.x.json");
  // A dot before the number is not the extension: the frame number stays.
  EXPECT_EQ(OutputPattern("out/f.%d").beside(".json").path(7), "out/f.7.json");
}

TEST(PassList, EveryPassHasItsOwnNameThatReadsBack) {
  std::set<std::string_view> names;
  for (const render::Pass pass : render::kAllPasses) {
    EXPECT_EQ(render::passNamed(render::name(pass)), pass);
    names.insert(render::name(pass));
  }
  EXPECT_EQ(names.size(), render::kAllPasses.size());
  EXPECT_EQ(render::kAllPasses.size(), static_cast<std::size_t>(render::Pass::Normals) + 1) << "every member listed";
}

TEST(PassList, TakesNamesInAnyOrderOnceEach) {
  using render::Pass;
  EXPECT_EQ(parsePassList("color"), (render::PassSet{Pass::Color}));
  EXPECT_EQ(parsePassList("ids,depth"), (render::PassSet{Pass::Depth, Pass::Ids}));
  EXPECT_EQ(parsePassList("normals,color,depth,ids,depth"),
            (render::PassSet{Pass::Color, Pass::Depth, Pass::Ids, Pass::Normals}));
}

TEST(PassList, AnUnknownNameSuggestsTheClosestPass) {
  const auto message = [](const char* spec) {
    try {
      parsePassList(spec);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("color,dpeth"), "--pass 'color,dpeth': unknown pass 'dpeth' (did you mean 'depth'?)");
  EXPECT_EQ(message("colour"), "--pass 'colour': unknown pass 'colour' (did you mean 'color'?)");
  EXPECT_EQ(message("segmentation"),
            "--pass 'segmentation': unknown pass 'segmentation' (use color, depth, ids or normals)");
  EXPECT_EQ(message("color,"), "--pass 'color,': an empty pass name (use color, depth, ids or normals, separated by commas)");
  EXPECT_EQ(message(""), "--pass '': an empty pass name (use color, depth, ids or normals, separated by commas)");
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

// Numbers from the environment are range-checked before they become an int (#19 item 6):
// 2^32 shards once divided by zero, 2^32 + 1 read past the frame list.
TEST(Shards, EnvironmentNumbersOutOfRangeAreInputErrors) {
  struct Env {
    std::map<std::string, std::string> values;
  };
  static Env env;
  const auto fromEnv = [](const char* name) -> const char* {
    const auto it = env.values.find(name);
    return it == env.values.end() ? nullptr : it->second.c_str();
  };
  auto message = [&](std::map<std::string, std::string> values) {
    env.values = std::move(values);
    try {
      shardFromEnvironment(fromEnv, 0);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "4294967296"}}),
            "--shard-from-env: 4294967296 shards is out of range (1 to 1000000)");
  EXPECT_EQ(message({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4294967297"}}),
            "--shard-from-env: 4294967297 shards is out of range (1 to 1000000)");
  EXPECT_EQ(message({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_MIN", "-9223372036854775807"},
                     {"SLURM_ARRAY_TASK_MAX", "9223372036854775807"}}),
            "--shard-from-env: SLURM_ARRAY_TASK_MIN=-9223372036854775807 and SLURM_ARRAY_TASK_MAX=9223372036854775807 "
            "are not an array of 1 to 1000000 tasks");
  EXPECT_EQ(message({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "1000000"}}), "no error");
  EXPECT_THROW(parseShard("0/1000001"), InputError);
}

}  // namespace
}  // namespace articula::pipeline
