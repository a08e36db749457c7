// The GlContext seam: back-end names, auto's order and what it skipped, the device an index picks,
// contexts of different back ends in one process, and each failure with its whole message. The
// failures that depend on the environment EGL and Mesa read once per process run in a child
// process (a death test) with that environment.
#include "render/gl_context.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "common/error.hpp"
#include "render/gl.hpp"

namespace articula::render {
namespace {

static_assert(!std::is_copy_constructible_v<GlContext> && !std::is_move_constructible_v<GlContext>);

bool built(GlBackend backend) {
  const std::span<const GlBackend> backends = builtGlBackends();
  return std::find(backends.begin(), backends.end(), backend) != backends.end();
}

std::string messageOf(const GlRequest& request) {
  try {
    createGlContext(request);
  } catch (const EnvironmentError& e) {
    return e.what();
  }
  return "(no error)";
}

// For a death test: creates the context with `name=value` in the environment and exits with 3
// and the message as the last line of stderr, or with 0 and the back end's name.
[[noreturn]] void createInThisEnvironment(const char* name, const char* value,
                                          const GlRequest& request) {
  setenv(name, value, 1);
  try {
    std::vector<std::string> skipped;
    const std::unique_ptr<GlContext> context = createGlContext(request, &skipped);
    for (const std::string& line : skipped) std::fprintf(stderr, "\nskipped %s", line.c_str());
    std::fprintf(stderr, "\ncreated %s\n", std::string(render::name(context->backend())).c_str());
    std::_Exit(0);
  } catch (const EnvironmentError& e) {
    std::fprintf(stderr, "\n%s\n", e.what());
    std::_Exit(3);
  }
}

// The whole message, as the last line of the child's stderr (Mesa may warn on lines before it).
testing::Matcher<const std::string&> lastLineIs(const std::string& line) {
  return testing::EndsWith("\n" + line + "\n");
}

class GlContextDeathTest : public testing::Test {
 protected:
  // A fresh process per test, so that libEGL and Mesa read the environment the test sets.
  GlContextDeathTest() {
    GTEST_FLAG_SET(death_test_style, "threadsafe");
  }
};

TEST(GlContext, NamesParseBackAndAutoIsNoBackEnd) {
  for (const GlBackend backend : {GlBackend::EglDevice, GlBackend::EglSurfaceless, GlBackend::Osmesa})
    EXPECT_EQ(parseGlBackend(name(backend)), backend) << name(backend);
  EXPECT_EQ(name(GlBackend::EglDevice), "egl-device");
  EXPECT_EQ(name(GlBackend::EglSurfaceless), "egl-surfaceless");
  EXPECT_EQ(name(GlBackend::Osmesa), "osmesa");
  EXPECT_EQ(parseGlBackend("auto"), std::nullopt);
  EXPECT_EQ(parseGlBackend("OSMesa"), std::nullopt);
  EXPECT_EQ(parseGlBackend(""), std::nullopt);
}

TEST(GlContext, BuiltBackEndsAreInAutosOrderAndAlwaysHaveEgl) {
  const std::span<const GlBackend> backends = builtGlBackends();
  ASSERT_GE(backends.size(), 2u);
  EXPECT_EQ(backends[0], GlBackend::EglDevice);
  EXPECT_EQ(backends[1], GlBackend::EglSurfaceless);
  if (backends.size() > 2) {
    EXPECT_EQ(backends[2], GlBackend::Osmesa);
  }
  EXPECT_LE(backends.size(), 3u);
}

TEST(GlContext, CreatedContextIsCurrentCoreProfile33OrLater) {
  const std::unique_ptr<GlContext> context = createGlContext();
  ASSERT_NE(context, nullptr);
  EXPECT_TRUE(context->isCurrent());
  EXPECT_FALSE(context->glRenderer().empty());
  EXPECT_NE(context->glVersion().find("Core Profile"), std::string::npos) << context->glVersion();
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  EXPECT_GE(major * 10 + minor, 33);
}

// This machine has one EGL device, Mesa's software one: auto passes it over for surfaceless.
TEST(GlContext, AutoSkipsASoftwareDeviceForSurfacelessAndSaysSo) {
  std::vector<std::string> skipped;
  const std::unique_ptr<GlContext> context = createGlContext({}, &skipped);
  EXPECT_EQ(context->backend(), GlBackend::EglSurfaceless);
  EXPECT_EQ(context->device(), "");
  EXPECT_EQ(skipped, std::vector<std::string>{"egl-device: no hardware EGL device (1 software device)"});
}

TEST(GlContext, AutoWithADeviceIndexTakesThatDeviceEvenInSoftware) {
  std::vector<std::string> skipped;
  const std::unique_ptr<GlContext> context = createGlContext({.backend = std::nullopt, .device = 0}, &skipped);
  EXPECT_EQ(context->backend(), GlBackend::EglDevice);
  EXPECT_EQ(context->device(), "EGL device 0 (software)");
  EXPECT_EQ(skipped, std::vector<std::string>{});
}

TEST(GlContext, EglDeviceByNameWithoutIndexFallsBackToTheSoftwareDevice) {
  const std::unique_ptr<GlContext> context = createGlContext({.backend = GlBackend::EglDevice, .device = std::nullopt});
  EXPECT_EQ(context->device(), "EGL device 0 (software)");
  EXPECT_NE(context->glRenderer().find("llvmpipe"), std::string::npos) << context->glRenderer();
}

TEST(GlContext, ADeviceIndexOutOfRangeNamesTheDevicesThereAre) {
  EXPECT_EQ(messageOf({.backend = GlBackend::EglDevice, .device = 1}),
            "EGL device: device 1 was asked for, but there is 1 EGL device (index 0)");
  EXPECT_EQ(messageOf({.backend = GlBackend::EglDevice, .device = -1}),
            "EGL device: device -1 was asked for, but there is 1 EGL device (index 0)");
}

TEST(GlContext, ABackEndNotBuiltIsAnEnvironmentErrorNamingIt) {
  if (built(GlBackend::Osmesa)) GTEST_SKIP() << "this build has OSMesa";
  EXPECT_EQ(messageOf({.backend = GlBackend::Osmesa, .device = std::nullopt}),
            "OSMesa: this build of articula has no OSMesa back end (libOSMesa was not found when "
            "it was built, or ARTICULA_WITH_OSMESA was OFF); use egl-surfaceless or egl-device");
}

TEST(GlContext, MakeCurrentSwitchesBetweenTwoContexts) {
  const std::unique_ptr<GlContext> first = createGlContext();
  const std::unique_ptr<GlContext> second = createGlContext();
  EXPECT_TRUE(second->isCurrent());
  EXPECT_FALSE(first->isCurrent());
  first->makeCurrent();
  EXPECT_TRUE(first->isCurrent());
  EXPECT_FALSE(second->isCurrent());
  first->makeCurrent();  // already current: nothing changes
  EXPECT_TRUE(first->isCurrent());
}

// Contexts of every back end alive at once: each draws through its own entry points (reloaded on
// each switch of back end) and clears to its own colour.
TEST(GlContext, ContextsOfEveryBackEndTakeTurnsInOneProcess) {
  std::vector<std::unique_ptr<GlContext>> contexts;
  for (const GlBackend backend : builtGlBackends())
    contexts.push_back(createGlContext({.backend = backend, .device = std::nullopt}));
  for (int round = 0; round < 2; ++round)
    for (std::size_t i = 0; i < contexts.size(); ++i) {
      contexts[i]->makeCurrent();
      for (std::size_t j = 0; j < contexts.size(); ++j) EXPECT_EQ(contexts[j]->isCurrent(), i == j);
      GLuint renderbuffer = 0, framebuffer = 0;
      glGenRenderbuffers(1, &renderbuffer);
      glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
      glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, 2, 2);
      glGenFramebuffers(1, &framebuffer);
      glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, renderbuffer);
      const float level = static_cast<float>(i + 1) / 4.0f;
      glClearColor(level, 0.0f, 1.0f - level, 1.0f);
      glClear(GL_COLOR_BUFFER_BIT);
      unsigned char pixel[4] = {};
      glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
      EXPECT_EQ(pixel[0], std::lround(255 * level)) << name(contexts[i]->backend());
      EXPECT_EQ(pixel[2], std::lround(255 * (1.0f - level))) << name(contexts[i]->backend());
      glDeleteFramebuffers(1, &framebuffer);
      glDeleteRenderbuffers(1, &renderbuffer);
      EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << name(contexts[i]->backend());
    }
}

// GLVND's libEGL with no vendor library is what a system without an EGL driver has.
TEST_F(GlContextDeathTest, NoEglDriverFailsBothEglBackEnds) {
  EXPECT_EXIT(createInThisEnvironment("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl.json",
                                      {.backend = GlBackend::EglSurfaceless, .device = std::nullopt}),
              testing::ExitedWithCode(3),
              lastLineIs("EGL surfaceless: libEGL has no EGL driver, so no "
                         "EGL_MESA_platform_surfaceless, EGL_EXT_platform_base (GLVND finds "
                         "drivers in /usr/share/glvnd/egl_vendor.d; Debian: libegl-mesa0, or "
                         "NVIDIA's driver)"));
  EXPECT_EXIT(createInThisEnvironment("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl.json",
                                      {.backend = GlBackend::EglDevice, .device = 0}),
              testing::ExitedWithCode(3),
              lastLineIs("EGL device: libEGL has no EGL driver, so no EGL_EXT_device_enumeration, "
                         "EGL_EXT_platform_device, EGL_EXT_platform_base (GLVND finds drivers in "
                         "/usr/share/glvnd/egl_vendor.d; Debian: libegl-mesa0, or NVIDIA's "
                         "driver)"));
}

// libOSMesa is opened when an OSMesa context is first asked for, not linked: where it is missing
// (Mesa 25.1 and later have none) the back end fails with the file and why.
TEST_F(GlContextDeathTest, AMissingOsmesaLibraryFailsTheOsmesaBackEndNamingIt) {
  if (!built(GlBackend::Osmesa)) GTEST_SKIP() << "this build has no OSMesa";
  EXPECT_EXIT(createInThisEnvironment("ARTICULA_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so.8",
                                      {.backend = GlBackend::Osmesa, .device = std::nullopt}),
              testing::ExitedWithCode(3),
              lastLineIs("OSMesa: cannot load /nonexistent/libOSMesa.so.8 (/nonexistent/libOSMesa.so.8: "
                         "cannot open shared object file: No such file or directory); Debian: apt "
                         "install libosmesa6, or use an EGL back end (Mesa 25.1 and later have no "
                         "OSMesa)"));
}

// Opened, not linked: a process that draws through EGL never maps libOSMesa (nor needs it to
// start).
TEST_F(GlContextDeathTest, AnEglContextLeavesLibOsmesaUnloaded) {
  EXPECT_EXIT(
      {
        const std::unique_ptr<GlContext> context =
            createGlContext({.backend = GlBackend::EglSurfaceless, .device = std::nullopt});
        std::ifstream maps("/proc/self/maps");
        const std::string text((std::istreambuf_iterator<char>(maps)), std::istreambuf_iterator<char>());
        std::fprintf(stderr, "\n%s\n", text.find("libOSMesa") == std::string::npos ? "no libOSMesa" : "libOSMesa mapped");
        std::_Exit(0);
      },
      testing::ExitedWithCode(0), lastLineIs("no libOSMesa"));
}

TEST_F(GlContextDeathTest, NoEglDriverLeavesAutoWithOsmesaOrNothing) {
  const std::string device =
      "egl-device: libEGL has no EGL driver, so no EGL_EXT_device_enumeration, "
      "EGL_EXT_platform_device, EGL_EXT_platform_base (GLVND finds drivers in "
      "/usr/share/glvnd/egl_vendor.d; Debian: libegl-mesa0, or NVIDIA's driver)";
  const std::string surfaceless =
      "egl-surfaceless: libEGL has no EGL driver, so no EGL_MESA_platform_surfaceless, "
      "EGL_EXT_platform_base (GLVND finds drivers in /usr/share/glvnd/egl_vendor.d; Debian: "
      "libegl-mesa0, or NVIDIA's driver)";
  if (built(GlBackend::Osmesa))
    EXPECT_EXIT(createInThisEnvironment("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl.json", {}),
                testing::ExitedWithCode(0),
                testing::EndsWith("\nskipped " + device + "\nskipped " + surfaceless + "\ncreated osmesa\n"));
  else
    EXPECT_EXIT(createInThisEnvironment("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/egl.json", {}),
                testing::ExitedWithCode(3),
                lastLineIs("GL: no OpenGL back end works here: " + device + "; " + surfaceless));
}

// Mesa told to offer GL 2.1 only refuses a 3.3 core context, as a driver without it would.
TEST_F(GlContextDeathTest, ARefusedContextNamesWhatWasAskedForAndTheEglError) {
  EXPECT_EXIT(createInThisEnvironment("MESA_GL_VERSION_OVERRIDE", "2.1",
                                      {.backend = GlBackend::EglSurfaceless, .device = std::nullopt}),
              testing::ExitedWithCode(3),
              lastLineIs("EGL surfaceless: eglCreateContext failed for an OpenGL 3.3 core-profile "
                         "context on Mesa's surfaceless platform (EGL_BAD_MATCH); Mesa's "
                         "environment has MESA_GL_VERSION_OVERRIDE=2.1, which may forbid it"));
  EXPECT_EXIT(createInThisEnvironment("MESA_GL_VERSION_OVERRIDE", "2.1",
                                      {.backend = GlBackend::EglDevice, .device = 0}),
              testing::ExitedWithCode(3),
              lastLineIs("EGL device: eglCreateContext failed for an OpenGL 3.3 core-profile "
                         "context on EGL device 0 (software) (EGL_BAD_MATCH); Mesa's environment "
                         "has MESA_GL_VERSION_OVERRIDE=2.1, which may forbid it"));
}

TEST_F(GlContextDeathTest, AutoWhenEveryBackEndFailsGivesEveryReason) {
  std::string expected =
      "GL: no OpenGL back end works here: egl-device: no hardware EGL device (1 software device); "
      "egl-surfaceless: eglCreateContext failed for an OpenGL 3.3 core-profile context on Mesa's "
      "surfaceless platform (EGL_BAD_MATCH); Mesa's environment has MESA_GL_VERSION_OVERRIDE=2.1, "
      "which may forbid it";
  if (built(GlBackend::Osmesa))
    expected +=
        "; osmesa: OSMesaCreateContextAttribs failed for an OpenGL 3.3 core-profile context "
        "(RGBA8, 24-bit depth); libOSMesa from Mesa with the llvmpipe driver is needed (Debian: "
        "libosmesa6); Mesa's environment has MESA_GL_VERSION_OVERRIDE=2.1, which may forbid it";
  EXPECT_EXIT(createInThisEnvironment("MESA_GL_VERSION_OVERRIDE", "2.1", {}),
              testing::ExitedWithCode(3), lastLineIs(expected));
}

// A GALLIUM_DRIVER that Mesa does not have: EGL cannot even initialise the display.
TEST_F(GlContextDeathTest, AnUnknownGalliumDriverFailsEglInitialize) {
  EXPECT_EXIT(createInThisEnvironment("GALLIUM_DRIVER", "nonexistent",
                                      {.backend = GlBackend::EglSurfaceless, .device = std::nullopt}),
              testing::ExitedWithCode(3),
              lastLineIs("EGL surfaceless: eglInitialize failed for Mesa's surfaceless platform "
                         "(EGL_NOT_INITIALIZED); Mesa's environment has GALLIUM_DRIVER=nonexistent, "
                         "which may forbid it"));
}

}  // namespace
}  // namespace articula::render
