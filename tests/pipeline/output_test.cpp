// What `render -o` names: frames, a video by its extension, or stdout.
#include "pipeline/output.hpp"

#include <gtest/gtest.h>

#include "common/error.hpp"

namespace articula::pipeline {
namespace {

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
