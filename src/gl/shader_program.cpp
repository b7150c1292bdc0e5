#include "gl/shader_program.h"

#include <cstdio>
#include <cstdlib>
#include <string>

#include <glm/gtc/type_ptr.hpp>

#include "gl/gl_api.h"

namespace radlab {
namespace {

[[noreturn]] void die(const std::string& what, const std::string& log) {
  std::fprintf(stderr, "radlab: %s\n%s\n", what.c_str(), log.c_str());
  std::abort();
}

GLuint compile(GLenum stage, std::string_view file) {
  const std::string_view source = embedded_shader(file);
  if (source.empty()) die("shader not embedded: " + std::string(file), "");
  const GLuint shader = glCreateShader(stage);
  const char* text = source.data();
  const GLint length = static_cast<GLint>(source.size());
  glShaderSource(shader, 1, &text, &length);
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

}  // namespace

ShaderProgram::ShaderProgram(std::string_view vertex_file, std::string_view fragment_file) {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_file);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_file);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096];
    glGetProgramInfoLog(program_, sizeof log, nullptr, log);
    die("cannot link " + std::string(vertex_file) + " + " + std::string(fragment_file), log);
  }
}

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
void ShaderProgram::set(const char* name, int value) const {
  glProgramUniform1i(program_, glGetUniformLocation(program_, name), value);
}

}  // namespace radlab
