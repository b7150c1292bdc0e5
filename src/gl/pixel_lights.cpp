#include "gl/pixel_lights.h"

#include <glm/vec4.hpp>

#include "gl/gl_api.h"
#include "gl/shader_program.h"

namespace radlab {

PixelLights::PixelLights(unsigned vertex_array) : vertex_array_(vertex_array) {
  glCreateBuffers(1, &weights_);
  glCreateBuffers(1, &direct_);
  glCreateBuffers(1, &lights_);
  const GLuint attributes[2] = {kWeightAttribute, kDirectAttribute};
  const GLuint buffers[2] = {weights_, direct_};
  for (int k = 0; k < 2; ++k) {
    glVertexArrayVertexBuffer(vertex_array_, attributes[k], buffers[k], 0, sizeof(float) * 3);
    glVertexArrayAttribFormat(vertex_array_, attributes[k], 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vertex_array_, attributes[k], attributes[k]);
  }
  RADLAB_CHECK_GL("PixelLights::PixelLights");
}

PixelLights::~PixelLights() {
  glDeleteBuffers(1, &weights_);
  glDeleteBuffers(1, &direct_);
  glDeleteBuffers(1, &lights_);
}

bool PixelLights::fits(const std::vector<DisplayMesh::Light>& lights, std::size_t weights,
                       std::size_t directs, std::size_t vertices) {
  if (lights.empty() || lights.size() > kMostLights) return false;
  if (weights != vertices || directs != vertices) return false;
  for (const DisplayMesh::Light& l : lights)
    if (l.polygon.size() < 3 || l.polygon.size() > kMostVertices) return false;
  return true;
}

void PixelLights::set(const std::vector<glm::vec3>& weight, const std::vector<glm::vec3>& direct,
                      const std::vector<DisplayMesh::Light>& lights, std::size_t vertices) {
  count_ =
      fits(lights, weight.size(), direct.size(), vertices) ? static_cast<int>(lights.size()) : 0;
  if (count_ == 0) {
    // A disabled attribute reads as (0, 0, 0, 1): no weight, no light, whatever the shader.
    glDisableVertexArrayAttrib(vertex_array_, kWeightAttribute);
    glDisableVertexArrayAttrib(vertex_array_, kDirectAttribute);
    return;
  }
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(vertices * sizeof(glm::vec3));
  glNamedBufferData(weights_, bytes, weight.data(), GL_STATIC_DRAW);
  glNamedBufferData(direct_, bytes, direct.data(), GL_STATIC_DRAW);
  glEnableVertexArrayAttrib(vertex_array_, kWeightAttribute);
  glEnableVertexArrayAttrib(vertex_array_, kDirectAttribute);
  std::vector<glm::vec4> packed;
  packed.reserve(kMostLights * (2 + kMostVertices));
  for (const DisplayMesh::Light& l : lights) {
    packed.emplace_back(l.radiance, static_cast<float>(l.polygon.size()));
    packed.emplace_back(l.normal, 0.0f);
    for (std::size_t v = 0; v < kMostVertices; ++v)
      packed.emplace_back(v < l.polygon.size() ? l.polygon[v] : glm::vec3(0.0f), 1.0f);
  }
  packed.resize(kMostLights * (2 + kMostVertices), glm::vec4(0.0f));  // the block's whole size
  glNamedBufferData(lights_, static_cast<GLsizeiptr>(packed.size() * sizeof(glm::vec4)),
                    packed.data(), GL_STATIC_DRAW);
  RADLAB_CHECK_GL("PixelLights::set_mesh");
}

void PixelLights::bind(const ShaderProgram& program) const {
  program.set("u_light_count", count_);
  if (count_ > 0) glBindBufferBase(GL_UNIFORM_BUFFER, 0, lights_);
}

}  // namespace radlab
