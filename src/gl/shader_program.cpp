#include "gl/shader_program.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_api.h"

namespace radlab {
namespace {

[[noreturn]] void die(const std::string& what, const std::string& log) {
  std::fprintf(stderr, "radlab: %s\n%s\n", what.c_str(), log.c_str());
  std::abort();
}

GLuint compile(GLenum stage, std::string_view file, std::string_view defines = {}) {
  const std::string_view source = embedded_shader(file);
  if (source.empty()) die("shader not embedded: " + std::string(file), "");
  const GLuint shader = glCreateShader(stage);
  // The #version line first, then the defines, then the rest, as one string.
  const std::size_t line = std::min(source.find('\n'), source.size() - 1) + 1;
  std::string text(source.substr(0, line));
  text.append(defines);
  text.append(source.substr(line));
  const char* chars = text.c_str();
  const GLint length = static_cast<GLint>(text.size());
  glShaderSource(shader, 1, &chars, &length);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetShaderInfoLog(shader, sizeof log, nullptr, log);
    die("cannot compile " + std::string(file), log);
  }
  return shader;
}

// Links the compiled stages into a program and releases them.
GLuint link(std::initializer_list<GLuint> shaders, const std::string& what) {
  const GLuint program = glCreateProgram();
  for (GLuint s : shaders) glAttachShader(program, s);
  glLinkProgram(program);
  for (GLuint s : shaders) glDeleteShader(s);
  GLint ok = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(program, sizeof log, nullptr, log);
    die("cannot link " + what, log);
  }
  return program;
}

}  // namespace

ShaderProgram::ShaderProgram(std::string_view vertex_file, std::string_view fragment_file,
                             std::string_view defines)
    : program_(link({compile(GL_VERTEX_SHADER, vertex_file, defines),
                     compile(GL_FRAGMENT_SHADER, fragment_file, defines)},
                    std::string(vertex_file) + " + " + std::string(fragment_file))) {}

ShaderProgram::ShaderProgram(std::string_view compute_file)
    : program_(link({compile(GL_COMPUTE_SHADER, compute_file)}, std::string(compute_file))) {}

unsigned ShaderProgram::id() const { return program_; }

ShaderProgram::~ShaderProgram() { glDeleteProgram(program_); }

void ShaderProgram::use() const { glUseProgram(program_); }

void ShaderProgram::set(const char* name, const glm::mat4& value) const {
  glProgramUniformMatrix4fv(program_, glGetUniformLocation(program_, name), 1, GL_FALSE,
                            glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, const glm::vec3& value) const {
  glProgramUniform3fv(program_, glGetUniformLocation(program_, name), 1, glm::value_ptr(value));
}
void ShaderProgram::set(const char* name, float value) const {
  glProgramUniform1f(program_, glGetUniformLocation(program_, name), value);
}
void ShaderProgram::set(const char* name, const glm::ivec2& value) const {
  glProgramUniform2i(program_, glGetUniformLocation(program_, name), value.x, value.y);
}
void ShaderProgram::set(const char* name, int value) const {
  glProgramUniform1i(program_, glGetUniformLocation(program_, name), value);
}

}  // namespace radlab
