// The files a frame produces: their names beside the colour frame, the order they are written
// in (the last always an image), names that would clash refused, and the docs naming them all;
// what -o names: frames, a video by its extension, or stdout.
#include "pipeline/outputs.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "support/paths.hpp"

namespace articula::pipeline {
namespace {

using render::Pass;

std::vector<std::string> names(const FrameOutputs& outputs, int frame) {
  std::vector<std::string> list;
  for (const FrameFile& file : outputs.files(frame)) list.push_back(std::string(name(file.kind)) + " " + file.path.string());
  return list;
}

TEST(FrameOutputs, ColourAloneIsThePatternsFile) {
  const FrameOutputs outputs(OutputPattern("out/ur5/frame_####.png"), {});
  EXPECT_EQ(names(outputs, 42), std::vector<std::string>{"color out/ur5/frame_0042.png"});
  EXPECT_EQ(outputs.last(42), "out/ur5/frame_0042.png");
}

TEST(FrameOutputs, EveryPassSitsBesideTheColourFrameWrittenBeforeIt) {
  OutputSettings settings;
  settings.passes = {Pass::Color, Pass::Depth, Pass::Ids, Pass::Normals};
  settings.sidecar = true;
  const FrameOutputs outputs(OutputPattern("out/ur5/frame_####.png"), settings);
  EXPECT_EQ(names(outputs, 42), (std::vector<std::string>{
                                    "sidecar out/ur5/frame_0042.json", "depth out/ur5/frame_0042.depth.png",
                                    "ids out/ur5/frame_0042.ids.png", "normals out/ur5/frame_0042.normals.png",
                                    "color out/ur5/frame_0042.png"}));
  EXPECT_EQ(outputs.path(42, FileKind::Ids), "out/ur5/frame_0042.ids.png");
  settings.depthFormat = DepthFormat::Exr;
  EXPECT_EQ(FrameOutputs(OutputPattern("out/f_%03d.png"), settings).path(7, FileKind::Depth), "out/f_007.depth.exr");
}

TEST(FrameOutputs, WithoutColourTheNamesStillComeFromThePatternAndTheLastIsAnImage) {
  OutputSettings settings;
  settings.passes = {Pass::Depth, Pass::Ids};
  settings.sidecar = true;
  const FrameOutputs outputs(OutputPattern("data/f_####.png"), settings);
  EXPECT_EQ(names(outputs, 3), (std::vector<std::string>{"sidecar data/f_0003.json", "depth data/f_0003.depth.png",
                                                         "ids data/f_0003.ids.png"}));
  EXPECT_EQ(outputs.last(3), "data/f_0003.ids.png");
  EXPECT_THROW(outputs.path(3, FileKind::Color), std::invalid_argument);
}

TEST(FrameOutputs, NamesThatWouldClashAreAnInputError) {
  OutputSettings settings;
  settings.sidecar = true;
  try {
    FrameOutputs(OutputPattern("out/f_####.json"), settings);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "output pattern 'out/f_####.json': the sidecars and the colour frames would both be named "
              "'out/f_0000.json' (use a pattern ending in .png)");
  }
  // A pattern that looks like a pass's file is no clash: its passes get their own names.
  settings.sidecar = false;
  settings.passes = {Pass::Color, Pass::Depth};
  EXPECT_EQ(FrameOutputs(OutputPattern("out/f_####.depth.png"), settings).path(0, FileKind::Depth),
            "out/f_0000.depth.depth.png");
}

TEST(FrameOutputs, APassOutputPatternNamesThatKindsFilesAnywhere) {
  OutputSettings settings;
  settings.passes = {Pass::Color, Pass::Depth, Pass::Ids};
  settings.sidecar = true;
  addPassOutput("depth=data/depth/%06d.png", settings.patterns);
  addPassOutput("sidecar=data/meta/f_####.json", settings.patterns);
  const FrameOutputs outputs(OutputPattern("data/rgb/f_####.png"), settings);
  EXPECT_EQ(names(outputs, 42), (std::vector<std::string>{"sidecar data/meta/f_0042.json", "depth data/depth/000042.png",
                                                          "ids data/rgb/f_0042.ids.png", "color data/rgb/f_0042.png"}));
  // The extension says the format: a depth pattern must end in .exr when the depth is EXR.
  settings.depthFormat = DepthFormat::Exr;
  try {
    FrameOutputs(OutputPattern("data/rgb/f_####.png"), settings);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--pass-output depth=data/depth/%06d.png: the depth pass is written as .exr files, "
                                     "so the pattern ends in .exr");
  }
  // Two kinds given the same pattern clash as any two names do.
  settings.depthFormat = DepthFormat::Png16;
  addPassOutput("ids=data/depth/%06d.png", settings.patterns);
  EXPECT_THROW(FrameOutputs(OutputPattern("data/rgb/f_####.png"), settings), InputError);
}

TEST(AddPassOutput, Errors) {
  auto error = [](const std::string& spec) {
    std::map<FileKind, std::string> patterns{{FileKind::Ids, "a/####.png"}};
    try {
      addPassOutput(spec, patterns);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string usage =
      " (KIND=PATTERN, KIND one of depth, ids, normals, sidecar; e.g. depth=out/depth/frame_####.png)";
  EXPECT_EQ(error("depth"), "--pass-output 'depth': no '='" + usage);
  EXPECT_EQ(error("color=a/####.png"), "--pass-output 'color=a/####.png': the colour frames are named by -o" + usage);
  EXPECT_EQ(error("dept=a/####.png"), "--pass-output 'dept=a/####.png': 'dept' is no kind of file" + usage);
  EXPECT_EQ(error("ids=b/####.png"), "--pass-output 'ids=b/####.png': 'ids' is named twice" + usage);
  EXPECT_EQ(error("depth=a/d.png"), "--pass-output depth=a/d.png: output pattern 'a/d.png' has no frame-number field "
                                    "(use a run of '#' or %04d for the frame number, e.g. out/frame_####.png)");
  EXPECT_EQ(error("normals=a/n_####.png"), "no error");
}

// Each pass is one table (render::kAllPasses): the CLI's documentation must name every pass and
// the file it is written to.
TEST(FrameOutputs, TheCliDocsNameEveryPassAndItsFile) {
  std::ifstream file(test::sourcePath("docs/cli.md"));
  ASSERT_TRUE(file) << "cannot read docs/cli.md";
  std::stringstream text;
  text << file.rdbuf();
  OutputSettings settings;
  for (const Pass pass : render::kAllPasses) {
    settings.passes.add(pass);
    EXPECT_NE(text.str().find("`" + std::string(render::name(pass)) + "`"), std::string::npos)
        << "docs/cli.md does not name the pass " << render::name(pass);
  }
  settings.sidecar = true;
  for (const FrameFile& f : FrameOutputs(OutputPattern("frame_####.png"), settings).files(42))
    EXPECT_NE(text.str().find("`" + f.path.string() + "`"), std::string::npos)
        << "docs/cli.md does not name the file " << f.path;
  settings.depthFormat = DepthFormat::Exr;
  EXPECT_NE(text.str().find("`" + FrameOutputs(OutputPattern("frame_####.png"), settings).path(42, FileKind::Depth).string() + "`"),
            std::string::npos);
}

// ---- What -o names

std::string message(const std::string& text) {
  try {
    parseOutput(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParseOutput, APatternWithAFieldIsFrames) {
  const Output o = parseOutput("out/frame_####.png");
  ASSERT_EQ(o.kind, OutputKind::Frames);
  EXPECT_EQ(o.pattern->path(7), "out/frame_0007.png");
  EXPECT_EQ(parseOutput("out/f_%03d.tga").pattern->path(7), "out/f_007.tga");
}

TEST(ParseOutput, AVideoExtensionIsThatVideo) {
  for (const auto& [name, format] : {std::pair{"clip.mp4", io::VideoFormat::Mp4}, {"a/b.WebM", io::VideoFormat::Webm},
                                     {"x.gif", io::VideoFormat::Gif}, {"x.apng", io::VideoFormat::Apng}}) {
    const Output o = parseOutput(name);
    EXPECT_EQ(o.kind, OutputKind::Video) << name;
    EXPECT_EQ(o.format, format) << name;
    EXPECT_EQ(o.file, name);
    EXPECT_FALSE(o.pngName);
  }
}

TEST(ParseOutput, APngWithoutAFieldIsAnAnimatedPng) {
  const Output o = parseOutput("out/arm.png");
  EXPECT_EQ(o.kind, OutputKind::Video);
  EXPECT_EQ(o.format, io::VideoFormat::Apng);
  EXPECT_TRUE(o.pngName);
}

TEST(ParseOutput, ADashIsTheStream) { EXPECT_EQ(parseOutput("-").kind, OutputKind::Stream); }

TEST(ParseOutput, Errors) {
  EXPECT_EQ(message("clip_####.mp4"),
            "output 'clip_####.mp4': a .mp4 video is one file, so its name has no frame-number field ('#' or '%'); "
            "for one PNG per frame use e.g. out/frame_####.png");
  EXPECT_EQ(message("out/frame.jpg"),
            "output 'out/frame.jpg' has no frame-number field and is no video: for one PNG per frame use a run of "
            "'#' or %04d, e.g. out/frame_####.png; for one file .mp4, .webm, .gif, .apng or .png; - for stdout");
  EXPECT_NE(message("f_##_##.png").find("has more than one run of '#'"), std::string::npos);
}

}  // namespace
}  // namespace articula::pipeline
