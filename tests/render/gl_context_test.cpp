// The GlContext seam: createGlContext() gives this build's context (OSMesa today), current on the
// calling thread, core profile 3.3 or later, and a second context does not disturb the first.
#include "render/gl_context.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <type_traits>

#include "render/gl.hpp"

namespace articula::render {
namespace {

static_assert(!std::is_copy_constructible_v<GlContext> && !std::is_move_constructible_v<GlContext>);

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

}  // namespace
}  // namespace articula::render
