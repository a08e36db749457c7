#pragma once
// Owning handles for OpenGL objects: one move-only type per object kind. Copy is deleted, a move
// leaves zero in the source, and the destructor deletes a non-zero name. Every handle must die
// while its context is current (render::Renderer makes sure of that).
#include <initializer_list>
#include <string_view>
#include <utility>

#include "render/gl.hpp"

namespace articula::render {

template <class Kind>
class GlObject {
 public:
  GlObject() = default;  // no object (name 0)
  ~GlObject() {
    if (id_ != 0) Kind::destroy(id_);
  }
  GlObject(const GlObject&) = delete;
  GlObject& operator=(const GlObject&) = delete;
  GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
  GlObject& operator=(GlObject&& other) noexcept {
    if (this != &other) {
      if (id_ != 0) Kind::destroy(id_);
      id_ = std::exchange(other.id_, 0);
    }
    return *this;
  }

  // Creates a new object of this kind (for shaders, pass the stage, e.g. GL_VERTEX_SHADER).
  template <class... Args>
  static GlObject create(Args... args) {
    GlObject o;
    o.id_ = Kind::create(args...);
    return o;
  }

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
};

namespace gl_kind {
struct Buffer {
  static GLuint create();
  static void destroy(GLuint id);
};
struct VertexArray {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Texture {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Framebuffer {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Renderbuffer {
  static GLuint create();
  static void destroy(GLuint id);
};
struct Shader {
  static GLuint create(GLenum stage);
  static void destroy(GLuint id);
};
struct Program {
  static GLuint create();
  static void destroy(GLuint id);
};
}  // namespace gl_kind

using Buffer = GlObject<gl_kind::Buffer>;
using VertexArray = GlObject<gl_kind::VertexArray>;
using Texture = GlObject<gl_kind::Texture>;
using Framebuffer = GlObject<gl_kind::Framebuffer>;
using Renderbuffer = GlObject<gl_kind::Renderbuffer>;
using Shader = GlObject<gl_kind::Shader>;
using Program = GlObject<gl_kind::Program>;

// Compiles one shader stage from source pieces concatenated in order (e.g. a shared prelude, then
// the stage's file). `name` names the stage in errors (e.g. "mesh.frag"). Throws EnvironmentError
// ("GL: cannot compile shader 'NAME': <info log>").
Shader compileShader(GLenum stage, std::initializer_list<std::string_view> sources,
                     std::string_view name);

// Links the shaders into a program. Throws EnvironmentError("GL: cannot link program 'NAME':
// <log>").
Program linkProgram(std::initializer_list<const Shader*> shaders, std::string_view name);

// Checks the bound draw framebuffer for completeness; throws EnvironmentError("GL: framebuffer
// 'NAME' is incomplete (status 0x...)") if it is not.
void checkFramebuffer(GLenum target, std::string_view name);

// Throws EnvironmentError("GL: error 0x... while DURING") if glGetError reports an error.
void checkGlError(std::string_view during);

// Whether the current context offers the extension `name` (e.g. "GL_ARB_texture_gather").
bool hasGlExtension(std::string_view name);

}  // namespace articula::render
