#include "render/gl_objects.hpp"

#include <cstdio>
#include <string>
#include <vector>

#include "common/error.hpp"

namespace articula::render {
namespace gl_kind {
namespace {

// The glGen* functions fill an array; every handle here holds one name.
GLuint one(void (*generate)(GLsizei, GLuint*)) {
  GLuint id = 0;
  generate(1, &id);
  return id;
}

}  // namespace

GLuint Buffer::create() { return one(glGenBuffers); }
void Buffer::destroy(GLuint id) { glDeleteBuffers(1, &id); }

GLuint VertexArray::create() { return one(glGenVertexArrays); }
void VertexArray::destroy(GLuint id) { glDeleteVertexArrays(1, &id); }

GLuint Texture::create() { return one(glGenTextures); }
void Texture::destroy(GLuint id) { glDeleteTextures(1, &id); }

GLuint Framebuffer::create() { return one(glGenFramebuffers); }
void Framebuffer::destroy(GLuint id) { glDeleteFramebuffers(1, &id); }

GLuint Renderbuffer::create() { return one(glGenRenderbuffers); }
void Renderbuffer::destroy(GLuint id) { glDeleteRenderbuffers(1, &id); }

GLuint Shader::create(GLenum stage) {
  return glCreateShader(stage);
}
void Shader::destroy(GLuint id) {
  glDeleteShader(id);
}

GLuint Program::create() {
  return glCreateProgram();
}
void Program::destroy(GLuint id) {
  glDeleteProgram(id);
}

}  // namespace gl_kind

namespace {

// A GL enum as the hexadecimal that the GL headers and documents use, e.g. "0x0502".
std::string hex(GLenum value) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04x", value);
  return text;
}

template <class GetIv, class GetLog>
std::string infoLog(GLuint id, GetIv getIv, GetLog getLog) {
  GLint length = 0;
  getIv(id, GL_INFO_LOG_LENGTH, &length);
  if (length <= 1) return "(no info log)";
  std::string log(static_cast<std::size_t>(length), '\0');
  GLsizei written = 0;
  getLog(id, length, &written, log.data());
  log.resize(static_cast<std::size_t>(written));
  while (!log.empty() && (log.back() == '\n' || log.back() == '\0')) log.pop_back();
  return log;
}

}  // namespace

Shader compileShader(GLenum stage, std::initializer_list<std::string_view> sources,
                     std::string_view name) {
  Shader shader = Shader::create(stage);
  if (!shader)
    throw EnvironmentError("GL: glCreateShader failed for shader '" + std::string(name) + "'");
  std::vector<const GLchar*> strings;
  std::vector<GLint> lengths;
  for (std::string_view s : sources) {
    strings.push_back(s.data());
    lengths.push_back(static_cast<GLint>(s.size()));
  }
  glShaderSource(shader.id(), static_cast<GLsizei>(strings.size()), strings.data(), lengths.data());
  glCompileShader(shader.id());
  GLint ok = GL_FALSE;
  glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    throw EnvironmentError("GL: cannot compile shader '" + std::string(name) +
                           "': " + infoLog(shader.id(), glGetShaderiv, glGetShaderInfoLog));
  }
  return shader;
}

Program linkProgram(std::initializer_list<const Shader*> shaders, std::string_view name) {
  Program program = Program::create();
  if (!program)
    throw EnvironmentError("GL: glCreateProgram failed for program '" + std::string(name) + "'");
  for (const Shader* s : shaders) glAttachShader(program.id(), s->id());
  glLinkProgram(program.id());
  for (const Shader* s : shaders) glDetachShader(program.id(), s->id());
  GLint ok = GL_FALSE;
  glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    throw EnvironmentError("GL: cannot link program '" + std::string(name) +
                           "': " + infoLog(program.id(), glGetProgramiv, glGetProgramInfoLog));
  }
  return program;
}

void checkFramebuffer(GLenum target, std::string_view name) {
  const GLenum status = glCheckFramebufferStatus(target);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw EnvironmentError("GL: framebuffer '" + std::string(name) + "' is incomplete (status " +
                           hex(status) + ")");
  }
}

bool hasGlExtension(std::string_view name) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const auto* offered = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (offered != nullptr && name == offered) return true;
  }
  return false;
}

void checkGlError(std::string_view during) {
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR)
    throw EnvironmentError("GL: error " + hex(error) + " while " + std::string(during));
}

}  // namespace articula::render
