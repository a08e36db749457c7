// Choosing the OpenGL back end on the command line, end to end, in the cases that get no context:
// a bad --gl or ARTICULA_GL value (exit 2), and every way a back end can fail (exit 3), each with
// the whole of stderr. That stderr holds our message alone also shows that Mesa's libEGL, which
// warns on its own on some of these failures, was kept quiet. tests/cli/gl_test.cpp has the runs
// that get a context. render's messages are checked in tests/render/gl_context_test.cpp; these
// check what reaches the user.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "render/gl_context.hpp"
#include "support/paths.hpp"
#include "support/run_support.hpp"

namespace articula::test {
namespace {

namespace fs = std::filesystem;

bool built(render::GlBackend backend) {
  const std::span<const render::GlBackend> backends = render::builtGlBackends();
  return std::find(backends.begin(), backends.end(), backend) != backends.end();
}

// A render of the reliability arm into an empty folder, which must stay empty. ARTICULA_GL from
// the test's own environment (CI runs the suite once per back end) is dropped, so that each test
// says what it asks for.
Outcome renderWith(const std::string& name, const std::string& options, const std::string& env = "") {
  const fs::path out = freshDir("gl_choice_test", name);
  Outcome o = runExecutable(renderArgs(out / "frames" / "f_####.png", "0") + options,
                            "env -u ARTICULA_GL -u ARTICULA_GL_DEVICE " + env);
  EXPECT_EQ(listing(out), std::vector<std::string>{}) << "a run without a context must write nothing";
  return o;
}

const std::string kNoDriverDevice =
    "EGL device: libEGL has no EGL driver, so no EGL_EXT_device_enumeration, "
    "EGL_EXT_platform_device, EGL_EXT_platform_base (GLVND finds drivers in "
    "/usr/share/glvnd/egl_vendor.d; Debian: libegl-mesa0, or NVIDIA's driver)";
const std::string kNoDriverSurfaceless =
    "EGL surfaceless: libEGL has no EGL driver, so no EGL_MESA_platform_surfaceless, "
    "EGL_EXT_platform_base (GLVND finds drivers in /usr/share/glvnd/egl_vendor.d; Debian: "
    "libegl-mesa0, or NVIDIA's driver)";
const std::string kNoDriver = "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/egl.json";
const std::string kRefused = "MESA_GL_VERSION_OVERRIDE=2.1";
const std::string kRefusedSurfaceless =
    "eglCreateContext failed for an OpenGL 3.3 core-profile context on Mesa's surfaceless "
    "platform (EGL_BAD_MATCH); Mesa's environment has MESA_GL_VERSION_OVERRIDE=2.1, which may "
    "forbid it";
const std::string kRefusedOsmesa =
    "OSMesaCreateContextAttribs failed for an OpenGL 3.3 core-profile context (RGBA8, 24-bit "
    "depth); libOSMesa from Mesa with the llvmpipe driver is needed (Debian: libosmesa6); Mesa's "
    "environment has MESA_GL_VERSION_OVERRIDE=2.1, which may forbid it";

TEST(GlChoice, AnUnknownBackEndIsAUsageErrorNamingTheOptionOrTheVariable) {
  Outcome o = renderWith("unknown_option", "--gl vulkan");
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_EQ(o.err,
            "articula: error: --gl 'vulkan': no such GL back end (use auto, egl-device, "
            "egl-surfaceless or osmesa)\n");
  o = renderWith("unknown_variable", "", "ARTICULA_GL=OSMesa");
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_EQ(o.err,
            "articula: error: ARTICULA_GL=OSMesa: no such GL back end (use auto, egl-device, "
            "egl-surfaceless or osmesa)\n");
  o = renderWith("bad_device_variable", "", "ARTICULA_GL_DEVICE=first");
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_EQ(o.err, "articula: error: ARTICULA_GL_DEVICE=first is not a device index (0 is the first EGL device)\n");
}

TEST(GlChoice, TheOptionTakesThePlaceOfTheVariable) {
  // A bad variable is not even read when the option is given: the option's bad value is reported.
  const Outcome o = renderWith("option_wins", "--gl vulkan", "ARTICULA_GL=neither");
  EXPECT_EQ(o.exitCode, 2) << o.err;
  EXPECT_EQ(o.err,
            "articula: error: --gl 'vulkan': no such GL back end (use auto, egl-device, "
            "egl-surfaceless or osmesa)\n");
}

TEST(GlChoice, ADeviceOutOfRangeExitsThreeNamingTheDevicesThereAre) {
  Outcome o = renderWith("device_option", "--gl egl-device --gl-device 7");
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, "articula: error: EGL device: device 7 was asked for, but there is 1 EGL device (index 0)\n");
  o = renderWith("device_variable", "--gl egl-device", "ARTICULA_GL_DEVICE=7");
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, "articula: error: EGL device: device 7 was asked for, but there is 1 EGL device (index 0)\n");
}

TEST(GlChoice, NoEglDriverExitsThreeForEitherEglBackEnd) {
  Outcome o = renderWith("no_driver_surfaceless", "--gl egl-surfaceless", kNoDriver);
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, "articula: error: " + kNoDriverSurfaceless + "\n");
  o = renderWith("no_driver_device", "--gl egl-device", kNoDriver);
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, "articula: error: " + kNoDriverDevice + "\n");
}

TEST(GlChoice, ARefusedContextExitsThreeForSurfacelessAndOsmesa) {
  Outcome o = renderWith("refused_surfaceless", "--gl egl-surfaceless", kRefused);
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, "articula: error: EGL surfaceless: " + kRefusedSurfaceless + "\n");
  if (!built(render::GlBackend::Osmesa)) GTEST_SKIP() << "this build has no OSMesa";
  o = renderWith("refused_osmesa", "--gl osmesa", kRefused);
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, "articula: error: OSMesa: " + kRefusedOsmesa + "\n");
}

// Quiet or not, auto says nothing of what it skipped when all fail: the error names every reason.
TEST(GlChoice, AutoWhenEveryBackEndFailsExitsThreeGivingEveryReasonOnce) {
  std::string expected =
      "articula: error: GL: no OpenGL back end works here: egl-device: no hardware EGL device (1 "
      "software device); egl-surfaceless: " + kRefusedSurfaceless;
  if (built(render::GlBackend::Osmesa)) expected += "; osmesa: " + kRefusedOsmesa;
  for (const std::string quiet : {"-q", ""}) {
    const fs::path out = freshDir("gl_choice_test", "auto_fails");
    const Outcome o = runExecutable("render " + arm().string() + " --size 160x120 --frames 0 " + quiet + " -o " +
                                        (out / "f_####.png").string() + " --gl auto",
                                    kRefused);
    EXPECT_EQ(o.exitCode, 3) << o.err;
    EXPECT_EQ(o.err, expected + "\n");
  }
}

// Mesa's libEGL prints "libEGL warning: egl: failed to create dri2 screen" here on its own, once
// per display it tries: articula keeps stderr to its one line unless the user set EGL_LOG_LEVEL.
// When eglInitialize fails this way Mesa unloads its driver with a few kilobytes still allocated,
// which LeakSanitizer (in the asan build) reports from the unmapped library and no suppression can
// name: leak detection is off for these two runs only (ASAN_OPTIONS is ignored by other builds).
TEST(GlChoice, LibEglsOwnWarningsAreSilencedUnlessTheUserAsksForThem) {
  const std::string message =
      "articula: error: EGL surfaceless: eglInitialize failed for Mesa's surfaceless platform "
      "(EGL_NOT_INITIALIZED); Mesa's environment has GALLIUM_DRIVER=nonexistent, which may forbid "
      "it\n";
  Outcome o = renderWith("egl_warnings_silenced", "--gl egl-surfaceless", "-u EGL_LOG_LEVEL GALLIUM_DRIVER=nonexistent ASAN_OPTIONS=detect_leaks=0");
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, message);
  o = renderWith("egl_warnings_asked_for", "--gl egl-surfaceless", "EGL_LOG_LEVEL=warning GALLIUM_DRIVER=nonexistent ASAN_OPTIONS=detect_leaks=0");
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err, "libEGL warning: egl: failed to create dri2 screen\n" + message);
}

TEST(GlChoice, OsmesaInABuildWithoutItExitsThreeSayingSo) {
  if (built(render::GlBackend::Osmesa)) GTEST_SKIP() << "this build has OSMesa";
  const Outcome o = renderWith("osmesa_not_built", "--gl osmesa");
  EXPECT_EQ(o.exitCode, 3) << o.err;
  EXPECT_EQ(o.err,
            "articula: error: OSMesa: this build of articula has no OSMesa back end (libOSMesa was "
            "not found when it was built, or ARTICULA_WITH_OSMESA was OFF); use egl-surfaceless or "
            "egl-device\n");
}

// Mesa 22.3 dies of SIGSEGV creating a context under these two overrides (#19 item 7): each back
// end refuses them before asking Mesa, named or under auto, which then gives every reason.
TEST(GlChoice, MesaOverridesThatCrashMesaAreRefusedByEveryBackEnd) {
  const std::vector<std::pair<std::string, std::string>> overrides = {
      {"MESA_GLSL_VERSION_OVERRIDE=110",
       "MESA_GLSL_VERSION_OVERRIDE=110 is below GLSL 3.30, which articula's shaders are written in (Mesa 22.3 "
       "crashes creating a context with it); unset it or set 330 or more"},
      {"MESA_EXTENSION_OVERRIDE=-GL_ARB_framebuffer_object",
       "MESA_EXTENSION_OVERRIDE=-GL_ARB_framebuffer_object turns off GL_ARB_framebuffer_object, which OpenGL 3.3 "
       "includes and articula needs (Mesa 22.3 crashes creating a context without it); unset "
       "MESA_EXTENSION_OVERRIDE or take -GL_ARB_framebuffer_object out of it"}};
  const std::vector<std::pair<render::GlBackend, std::string>> backends = {
      {render::GlBackend::EglDevice, "EGL device"},
      {render::GlBackend::EglSurfaceless, "EGL surfaceless"},
      {render::GlBackend::Osmesa, "OSMesa"}};
  for (const auto& [variable, why] : overrides) {
    std::string reasons;
    for (const auto& [backend, prefix] : backends) {
      if (!built(backend)) continue;
      const std::string name(render::name(backend));
      reasons += (reasons.empty() ? "" : "; ") + name + ": " + why;
      const Outcome o = renderWith("override_" + name, "--gl " + name, variable);
      EXPECT_EQ(o.exitCode, 3) << variable << " " << name;
      EXPECT_EQ(o.err, "articula: error: " + prefix + ": " + why + "\n") << name;
    }
    const Outcome o = renderWith("override_auto", "--gl auto", variable);
    EXPECT_EQ(o.exitCode, 3) << variable;
    EXPECT_EQ(o.err, "articula: error: GL: no OpenGL back end works here: " + reasons + "\n");
  }
}

TEST(GlChoice, GlInfoWithNoBackEndWorkingExitsThreeAndSaysWhyForEach) {
  const std::string env = "env -u ARTICULA_GL_DEVICE " + kNoDriver + " " + kRefused;
  const ShellResult listed = capture(env + " " + articulaExe() + " gl-info 2>/dev/null");
  EXPECT_EQ(listed.exitCode, 3);
  std::string expected =
      "egl-device       fails: " + kNoDriverDevice + "\negl-surfaceless  fails: " + kNoDriverSurfaceless + "\n";
  expected += built(render::GlBackend::Osmesa) ? "osmesa           fails: OSMesa: " + kRefusedOsmesa + "\n"
                                               : "osmesa           not in this build\n";
  EXPECT_EQ(listed.output, expected + "auto finds none of them\n");
  const Outcome o = runExecutable("gl-info", env);
  EXPECT_EQ(o.exitCode, 3);
  EXPECT_EQ(o.err, "articula: error: gl-info: no OpenGL back end works here\n");
}

}  // namespace
}  // namespace articula::test
