// Choosing the OpenGL back end on the command line, end to end, in the runs that get a context:
// what auto says it skipped and which back end it took, --quiet, every back end giving the same
// bytes, a device by index, and gl-info. The failures are in tests/commands/gl_choice_test.cpp.
// This machine's EGL has one device, Mesa's software one, so auto takes egl-surfaceless here.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/gl_context.hpp"
#include "support/bad_corpus.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula::test {
namespace {

namespace fs = std::filesystem;

// ARTICULA_GL and ARTICULA_GL_DEVICE from the test's own environment are dropped, so that each
// test says what it asks for.
const std::string kClean = "env -u ARTICULA_GL -u ARTICULA_GL_DEVICE";

// GL_RENDERER and GL_VERSION of this machine's llvmpipe, from a context of this process.
struct Llvmpipe {
  std::string renderer, version;
};
const Llvmpipe& llvmpipe() {
  static const Llvmpipe answer = [] {
    const std::unique_ptr<render::GlContext> context =
        render::createGlContext({.backend = render::GlBackend::EglSurfaceless, .device = std::nullopt});
    return Llvmpipe{context->glRenderer(), context->glVersion()};
  }();
  return answer;
}

const std::string kSkippedDevice =
    "articula: note: skipped egl-device: no hardware EGL device (1 software device)\n";

// `articula render` of frame 0 of arm() at 160x120 into `out`/f_####.png, not quiet.
Outcome render(const fs::path& out, const std::string& options, const std::string& env = "") {
  return runExecutable("render " + arm().string() + " --size 160x120 --frames 0 -o " + (out / "f_####.png").string() +
                           " " + options,
                       kClean + " " + env);
}

// The first line of a render's stderr after the notes: "articula: SCENE: 1 of 61 frames at
// 160x120 on ...".
std::string header(const std::string& backend) {
  return "articula: " + arm().string() + ": 1 of 61 frames at 160x120 on " + backend + "\n";
}

TEST(GlOnTheCommandLine, AutoSaysWhatItSkippedAndWhichBackEndItTook) {
  const fs::path out = freshDir("gl_test", "auto");
  const Outcome o = render(out, "");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err.substr(0, o.err.find('\n', kSkippedDevice.size()) + 1),
            kSkippedDevice + header("egl-surfaceless, " + llvmpipe().renderer));
}

TEST(GlOnTheCommandLine, QuietSaysNothingWhenABackEndWorks) {
  const fs::path out = freshDir("gl_test", "quiet");
  const Outcome o = render(out, "-q");
  EXPECT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err, "");
}

TEST(GlOnTheCommandLine, ANamedBackEndSkipsNothingAndADeviceIsNamedInTheHeader) {
  const fs::path out = freshDir("gl_test", "device");
  Outcome o = render(out, "--gl egl-device --gl-device 0");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err.substr(0, o.err.find('\n') + 1),
            header("egl-device, EGL device 0 (software), " + llvmpipe().renderer));
  // The variables do the same as the options.
  o = render(out, "", "ARTICULA_GL=egl-device ARTICULA_GL_DEVICE=0");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err.substr(0, o.err.find('\n') + 1),
            header("egl-device, EGL device 0 (software), " + llvmpipe().renderer));
}

TEST(GlOnTheCommandLine, TheOptionTakesThePlaceOfTheVariable) {
  const fs::path out = freshDir("gl_test", "option_wins");
  const Outcome o = render(out, "--gl egl-surfaceless", "ARTICULA_GL=egl-device");
  ASSERT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err.substr(0, o.err.find('\n') + 1), header("egl-surfaceless, " + llvmpipe().renderer));
}

// On llvmpipe every back end rasterises alike: the same frames, byte for byte (the PNG stamp
// names no back end), with MSAA and shadows on.
TEST(GlOnTheCommandLine, EveryBackEndOfThisBuildWritesTheSameBytes) {
  std::vector<std::string> frames;
  for (const render::GlBackend backend : render::builtGlBackends()) {
    const std::string name(render::name(backend));
    const fs::path out = freshDir("gl_test", "same_bytes_" + name);
    const Outcome o = runExecutable("render " + arm().string() + " --size 160x120 --frames 30 -q -o " +
                                        (out / "f_####.png").string() + " --gl " + name,
                                    kClean);
    ASSERT_EQ(o.exitCode, 0) << name << ": " << o.err;
    frames.push_back(readText(out / "f_0030.png"));
    ASSERT_GT(frames.back().size(), 1000u) << name;
    EXPECT_EQ(frames.back(), frames.front()) << name << " differs from " << render::name(render::builtGlBackends()[0]);
  }
}

TEST(GlOnTheCommandLine, PreviewTakesTheBackEndToo) {
  const fs::path out = freshDir("gl_test", "preview");
  const std::string mesh = source().string() + "/assets/arm_base.stl";
  Outcome o = runExecutable("preview " + mesh + " -o " + (out / "sheet.png").string() + " --gl egl-surfaceless", kClean);
  EXPECT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err, "");
  o = runExecutable("preview " + mesh + " -o " + (out / "sheet.png").string(), kClean);
  EXPECT_EQ(o.exitCode, 0) << o.err;
  EXPECT_EQ(o.err, kSkippedDevice);
  o = runExecutable("preview " + mesh + " -o " + (out / "sheet.png").string() + " --gl vulkan", kClean);
  EXPECT_EQ(o.exitCode, 2) << o.err;
}

std::string glInfo(const std::string& options, int* exitCode) {
  const ShellResult r = capture(kClean + " " + articulaExe() + " gl-info " + options + " 2>&1");
  *exitCode = r.exitCode;
  return r.output;
}

TEST(GlInfo, ListsEveryBackEndWithWhatItRunsOnAndWhatAutoTakes) {
  int code = -1;
  const std::string works = llvmpipe().renderer + "; " + llvmpipe().version + "\n";
  const bool osmesa = std::ranges::count(render::builtGlBackends(), render::GlBackend::Osmesa) == 1;
  const std::string expected = "egl-device       works: EGL device 0 (software); " + works +
                               "egl-surfaceless  works: " + works +
                               (osmesa ? "osmesa           works: " + works : "osmesa           not in this build\n");
  EXPECT_EQ(glInfo("", &code),
            expected + "auto takes egl-surfaceless (skipped egl-device: no hardware EGL device (1 software device))\n");
  EXPECT_EQ(code, 0);
  // A device index makes auto take that device, software or not.
  EXPECT_EQ(glInfo("--gl-device 0", &code), expected + "auto takes egl-device\n");
  EXPECT_EQ(code, 0);
}

TEST(GlInfo, JsonHasTheSameAnswers) {
  int code = -1;
  const std::string json = glInfo("--json", &code);
  EXPECT_EQ(code, 0);
  const std::string works =
      "\"renderer\": \"" + llvmpipe().renderer + "\", \"version\": \"" + llvmpipe().version + "\"}";
  const bool osmesa = std::ranges::count(render::builtGlBackends(), render::GlBackend::Osmesa) == 1;
  EXPECT_EQ(json,
            "{\n  \"backends\": [\n"
            "    {\"name\": \"egl-device\", \"built\": true, \"works\": true, \"device\": \"EGL device 0 (software)\", " +
                works + ",\n    {\"name\": \"egl-surfaceless\", \"built\": true, \"works\": true, \"device\": \"\", " +
                works + ",\n    " +
                (osmesa ? "{\"name\": \"osmesa\", \"built\": true, \"works\": true, \"device\": \"\", " + works
                        : std::string("{\"name\": \"osmesa\", \"built\": false, \"works\": false, \"error\": ") +
                              "\"OSMesa: this build of articula has no OSMesa back end (libOSMesa was not found "
                              "when it was built, or ARTICULA_WITH_OSMESA was OFF); use egl-surfaceless or egl-device\"}") +
                "\n  ],\n  \"auto\": \"egl-surfaceless\"\n}\n");
}

}  // namespace
}  // namespace articula::test
