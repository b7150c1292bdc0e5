#pragma once

#include <string>
#include <string_view>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace radlab {

// The GLSL source of shaders/<name>, embedded at build time; empty when there is none.
std::string_view embedded_shader(std::string_view name);

// A linked GL program built from shaders/ files. Compile or link failures are programming
// errors (the shaders ship with the binary), so they abort with the driver's log.
class ShaderProgram {
 public:
  // `defines` (lines such as "#define X\n") go after each stage's #version line: one source,
  // several programs.
  ShaderProgram(std::string_view vertex_file, std::string_view fragment_file,
                std::string_view defines = {});
  // A compute program.
  explicit ShaderProgram(std::string_view compute_file);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  void use() const;
  unsigned id() const;
  void set(const char* name, const glm::mat4& value) const;
  void set(const char* name, const glm::vec3& value) const;
  void set(const char* name, float value) const;
  void set(const char* name, int value) const;
  void set(const char* name, const glm::ivec2& value) const;

 private:
  unsigned program_ = 0;
};

}  // namespace radlab
