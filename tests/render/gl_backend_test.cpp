// Each GL back end this build has (egl-device on device 0, Mesa's software device here), and on
// each of them GL object handles, shader errors and the read-back row order. A test's name ends
// with its back end, so that `ctest -R osmesa` (or egl_surfaceless, egl_device) selects one.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <type_traits>
#include <vector>

#include "common/error.hpp"
#include "image/color.hpp"
#include "render/gl_objects.hpp"
#include "render/egl_context.hpp"
#include "render/gl_context.hpp"
#include "render/readback.hpp"
#include "render/renderer.hpp"
#include "render/shaders.hpp"

namespace articula::render {
namespace {

using image::linearToSrgb;

static_assert(!std::is_copy_constructible_v<Buffer> && !std::is_copy_assignable_v<Buffer>);
static_assert(std::is_nothrow_move_constructible_v<Program> &&
              std::is_nothrow_move_assignable_v<Program>);
static_assert(!std::is_copy_constructible_v<Framebuffer> && !std::is_copy_constructible_v<Shader>);
static_assert(!std::is_copy_constructible_v<EglContext> && !std::is_move_constructible_v<EglContext>);

constexpr std::string_view kVersion = "#version 330 core\n";

// Clip-space rectangle [x0, x1] x [y0, y1] from gl_VertexID (triangle strip of four), one colour.
constexpr std::string_view kRectVert = R"(
uniform vec4 uRect;  // x0, y0, x1, y1 in clip space
void main() {
  gl_Position = vec4((gl_VertexID & 1) != 0 ? uRect.z : uRect.x, (gl_VertexID & 2) != 0 ? uRect.w : uRect.y, 0.0, 1.0);
}
)";
constexpr std::string_view kRectFrag = R"(
uniform vec4 uColor;
out vec4 fragColor;
void main() { fragColor = uColor; }
)";

// A single-sample RGBA8 framebuffer object, bound for drawing and reading.
struct Target {
  Renderbuffer color;
  Framebuffer fbo;
  Target(int w, int h) : color(Renderbuffer::create()), fbo(Framebuffer::create()) {
    glBindRenderbuffer(GL_RENDERBUFFER, color.id());
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo.id());
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color.id());
    checkFramebuffer(GL_FRAMEBUFFER, "test target");
    glViewport(0, 0, w, h);
  }
};

::testing::AssertionResult pixelIs(const image::Image& image, int x, int y,
                                   std::array<int, 4> expected, int tolerance = 0) {
  const std::uint8_t* p = image.pixel(x, y);
  for (std::size_t c = 0; c < 4; ++c) {
    if (std::abs(p[c] - expected[c]) > tolerance) {
      return ::testing::AssertionFailure()
             << "pixel (" << x << ", " << y << ") is (" << int(p[0]) << ", " << int(p[1]) << ", "
             << int(p[2]) << ", " << int(p[3]) << "), expected (" << expected[0] << ", "
             << expected[1] << ", " << expected[2] << ", " << expected[3] << ") within "
             << tolerance;
    }
  }
  return ::testing::AssertionSuccess();
}

// The back ends under test: every one built, egl-device on device 0 by index.
std::vector<GlRequest> backendsUnderTest() {
  std::vector<GlRequest> requests;
  for (const GlBackend backend : builtGlBackends())
    requests.push_back({.backend = backend,
                        .device = backend == GlBackend::EglDevice ? std::optional(0) : std::nullopt});
  return requests;
}

class GlBackendTest : public testing::TestWithParam<GlRequest> {
 protected:
  const std::unique_ptr<GlContext> context_ = createGlContext(GetParam());
};

TEST_P(GlBackendTest, ContextIsCoreProfile33OrLaterOnLlvmpipe) {
  GlContext& context = *context_;
  EXPECT_TRUE(context.isCurrent());
  EXPECT_EQ(context.backend(), GetParam().backend);
  EXPECT_NE(context.glRenderer().find("llvmpipe"), std::string::npos) << context.glRenderer();
  EXPECT_NE(context.glVersion().find("Core Profile"), std::string::npos) << context.glVersion();
  EXPECT_EQ(context.device(), context.backend() == GlBackend::EglDevice ? "EGL device 0 (software)" : "");
  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 33);
  EXPECT_NE(profile & GL_CONTEXT_CORE_PROFILE_BIT, 0);
  GLint samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &samples);
  EXPECT_GE(samples, 4) << "4x MSAA is what the renderer asks for";
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

// Clear to one colour, draw an off-centre rectangle in the top-left with a shader, read back:
// the rectangle must land in the Image's top-left (rows top-down), with exact edges and colours.
TEST_P(GlBackendTest, FramebufferReadbackIsTopDownWithExactPixels) {
  constexpr int w = 64, h = 48;
  Target target(w, h);
  const Shader vs = compileShader(GL_VERTEX_SHADER, {kVersion, kRectVert}, "rect.vert");
  const Shader fs = compileShader(GL_FRAGMENT_SHADER, {kVersion, kRectFrag}, "rect.frag");
  const Program program = linkProgram({&vs, &fs}, "rect");
  const VertexArray vao = VertexArray::create();

  glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glUseProgram(program.id());
  glBindVertexArray(vao.id());
  // x from -1 to -0.5 (pixels 0..15), y from 0.5 to 1 (GL rows 36..47 = Image rows 0..11).
  glUniform4f(glGetUniformLocation(program.id(), "uRect"), -1.0f, 0.5f, -0.5f, 1.0f);
  glUniform4f(glGetUniformLocation(program.id(), "uColor"), 1.0f, 0.0f, 0.0f, 1.0f);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  // A second, smaller green mark at the bottom right, to catch a mirrored x as well.
  glUniform4f(glGetUniformLocation(program.id(), "uRect"), 0.75f, -1.0f, 1.0f, -0.75f);
  glUniform4f(glGetUniformLocation(program.id(), "uColor"), 0.0f, 1.0f, 0.0f, 0.6f);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);

  glBindFramebuffer(GL_READ_FRAMEBUFFER, target.fbo.id());
  const image::Image image = readPixelsTopDown(w, h);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  ASSERT_EQ(image.width, w);
  ASSERT_EQ(image.height, h);
  const std::array<int, 4> clear{51, 102, 153, 255}, red{255, 0, 0, 255}, green{0, 255, 0, 153};
  EXPECT_TRUE(pixelIs(image, 0, 0, red));
  EXPECT_TRUE(pixelIs(image, 15, 11, red));
  EXPECT_TRUE(pixelIs(image, 16, 11, clear));
  EXPECT_TRUE(pixelIs(image, 15, 12, clear));
  EXPECT_TRUE(pixelIs(image, 0, h - 1, clear));
  EXPECT_TRUE(pixelIs(image, w - 1, 0, clear));
  EXPECT_TRUE(pixelIs(image, w - 1, h - 1, green));
  EXPECT_TRUE(pixelIs(image, w - 8, h - 6, green));
  EXPECT_TRUE(pixelIs(image, w - 9, h - 6, clear));
  EXPECT_TRUE(pixelIs(image, w - 8, h - 7, clear));
  int reds = 0, greens = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      reds += pixelIs(image, x, y, red) ? 1 : 0;
      greens += pixelIs(image, x, y, green) ? 1 : 0;
    }
  EXPECT_EQ(reds, 16 * 12);
  EXPECT_EQ(greens, 8 * 6);
}

// The shaders write sRGB-encoded values into RGBA8 themselves: check common.glsl's encoding
// against the CPU's through the whole path (shader, framebuffer, glReadPixels).
TEST_P(GlBackendTest, SrgbEncodingInTheShaderReadsBackAsExpected) {
  Target target(4, 1);
  constexpr std::string_view frag = R"(
out vec4 fragColor;
void main() {
  float v = gl_FragCoord.x < 1.0 ? 0.5 : gl_FragCoord.x < 2.0 ? 0.05 : gl_FragCoord.x < 3.0 ? 0.002 : 1.0;
  fragColor = vec4(linearToSrgb(vec3(v, 0.0, 0.18)), 1.0);
}
)";
  const Shader vs = compileShader(GL_VERTEX_SHADER, {kVersion, kRectVert}, "rect.vert");
  const Shader fs = compileShader(GL_FRAGMENT_SHADER,
                                  {kVersion, embeddedShader("common.glsl"), frag}, "srgb.frag");
  const Program program = linkProgram({&vs, &fs}, "srgb");
  const VertexArray vao = VertexArray::create();
  glUseProgram(program.id());
  glBindVertexArray(vao.id());
  glUniform4f(glGetUniformLocation(program.id(), "uRect"), -1, -1, 1, 1);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  const image::Image image = readPixelsTopDown(4, 1);
  const float values[] = {0.5f, 0.05f, 0.002f, 1.0f};
  for (int x = 0; x < 4; ++x) {
    const int expected = static_cast<int>(std::lround(255 * linearToSrgb(values[x])));
    EXPECT_TRUE(pixelIs(image, x, 0, {expected, 0, 118, 255}, 1)) << "linear " << values[x];
  }
  EXPECT_EQ(image.pixel(0, 0)[0], 188);  // 0.5 linear is 0.735 in sRGB
}

TEST_P(GlBackendTest, ShaderCompileErrorNamesTheShaderAndGivesTheLog) {
  try {
    compileShader(GL_FRAGMENT_SHADER, {kVersion, "void main() { undefinedThing = 1.0; }\n"},
                  "broken.frag");
    FAIL() << "expected an EnvironmentError";
  } catch (const EnvironmentError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind("GL: cannot compile shader 'broken.frag': ", 0), 0u) << message;
    EXPECT_NE(message.find("undefinedThing"), std::string::npos) << message;
  }
}

TEST_P(GlBackendTest, ProgramLinkErrorNamesTheProgram) {
  // The fragment stage calls a function that no stage defines: compiles, does not link.
  const Shader vs = compileShader(
      GL_VERTEX_SHADER, {kVersion, "void main() { gl_Position = vec4(0.0); }\n"}, "a.vert");
  const Shader fs = compileShader(
      GL_FRAGMENT_SHADER,
      {kVersion, "vec4 nowhere(); out vec4 c; void main() { c = nowhere(); }\n"}, "b.frag");
  try {
    linkProgram({&vs, &fs}, "mismatched");
    FAIL() << "expected an EnvironmentError";
  } catch (const EnvironmentError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("GL: cannot link program 'mismatched': ", 0), 0u)
        << e.what();
  }
}

TEST_P(GlBackendTest, GlObjectMoveZeroesTheSourceAndDestructionDeletes) {
  GLuint name = 0;
  {
    Buffer a = Buffer::create();
    name = a.id();
    ASSERT_NE(name, 0u);
    glBindBuffer(GL_ARRAY_BUFFER, name);  // a name becomes a buffer object when first bound
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    Buffer b = std::move(a);
    EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): the moved-from state is the point
    EXPECT_EQ(b.id(), name);
    Buffer c;
    c = std::move(b);
    EXPECT_EQ(b.id(), 0u);  // NOLINT(bugprone-use-after-move)
    EXPECT_EQ(c.id(), name);
    EXPECT_EQ(glIsBuffer(name), GL_TRUE);
  }
  EXPECT_EQ(glIsBuffer(name), GL_FALSE);
}

TEST(EmbeddedShaders, EveryEmbeddedShaderIsThere) {
  for (const char* name :
       {"common.glsl", "lighting.glsl", "mesh.vert", "mesh.frag", "shadow.vert", "shadow.frag",
        "ground.vert", "ground.frag", "fullscreen.vert", "background.frag", "fxaa.frag"}) {
    EXPECT_FALSE(embeddedShader(name).empty()) << name;
  }
  EXPECT_THROW(embeddedShader("missing.frag"), std::out_of_range);
}

INSTANTIATE_TEST_SUITE_P(Built, GlBackendTest, testing::ValuesIn(backendsUnderTest()),
                         [](const testing::TestParamInfo<GlRequest>& p) {
                           std::string label(name(*p.param.backend));
                           std::replace(label.begin(), label.end(), '-', '_');
                           return label;
                         });

}  // namespace
}  // namespace articula::render
