#include "gl/pixel_lights.h"

#include <cassert>

#include <glm/vec4.hpp>

#include "gl/gl_api.h"
#include "gl/shader_program.h"

namespace radlab {

PixelLights::PixelLights(unsigned vertex_array) : vertex_array_(vertex_array) {
  glCreateBuffers(1, &weights_);
  glCreateBuffers(1, &direct_);
  glCreateBuffers(1, &albedo_);
  glCreateBuffers(1, &lights_);
  const GLuint attributes[3] = {kWeightAttribute, kDirectAttribute, kAlbedoAttribute};
  const GLuint buffers[3] = {weights_, direct_, albedo_};
  for (int k = 0; k < 3; ++k) {
    glVertexArrayVertexBuffer(vertex_array_, attributes[k], buffers[k], 0, sizeof(float) * 3);
    glVertexArrayAttribFormat(vertex_array_, attributes[k], 3, GL_FLOAT, GL_FALSE, 0);
    glVertexArrayAttribBinding(vertex_array_, attributes[k], attributes[k]);
  }
  RADLAB_CHECK_GL("PixelLights::PixelLights");
}

PixelLights::~PixelLights() {
  glDeleteBuffers(1, &weights_);
  glDeleteBuffers(1, &direct_);
  glDeleteBuffers(1, &albedo_);
  glDeleteBuffers(1, &lights_);
  if (shares_ != 0) glDeleteTextures(1, &shares_);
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
                      const std::vector<DisplayMesh::Light>& lights, std::size_t vertices,
                      const std::vector<glm::vec3>* albedo) {
  count_ =
      fits(lights, weight.size(), direct.size(), vertices) ? static_cast<int>(lights.size()) : 0;
  has_albedo_ = count_ > 0 && albedo && albedo->size() == vertices;
  if (count_ == 0) {
    // A disabled attribute reads as (0, 0, 0, 1): no weight, no light, whatever the shader.
    glDisableVertexArrayAttrib(vertex_array_, kWeightAttribute);
    glDisableVertexArrayAttrib(vertex_array_, kDirectAttribute);
    glDisableVertexArrayAttrib(vertex_array_, kAlbedoAttribute);
    return;
  }
  const GLsizeiptr bytes = static_cast<GLsizeiptr>(vertices * sizeof(glm::vec3));
  glNamedBufferData(weights_, bytes, weight.data(), GL_STATIC_DRAW);
  glNamedBufferData(direct_, bytes, direct.data(), GL_STATIC_DRAW);
  glEnableVertexArrayAttrib(vertex_array_, kWeightAttribute);
  glEnableVertexArrayAttrib(vertex_array_, kDirectAttribute);
  if (has_albedo_) {
    glNamedBufferData(albedo_, bytes, albedo->data(), GL_STATIC_DRAW);
    glEnableVertexArrayAttrib(vertex_array_, kAlbedoAttribute);
  } else {
    glDisableVertexArrayAttrib(vertex_array_, kAlbedoAttribute);
  }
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

void PixelLights::set_shares(const PixelShares* shares) {
  if (!shares || shares->empty() || shares->width <= 0 || shares->height <= 0) {
    share_width_ = share_height_ = 0;
    return;
  }
  const auto pixels = static_cast<std::size_t>(shares->width) * shares->height;
  assert(shares->share.size() == pixels && shares->distance.size() == pixels);
  if (shares_ == 0 || shares->width != share_width_ || shares->height != share_height_) {
    if (shares_ != 0) glDeleteTextures(1, &shares_);
    glCreateTextures(GL_TEXTURE_2D, 1, &shares_);
    glTextureStorage2D(shares_, 1, GL_RGBA32F, shares->width, shares->height);
    glTextureParameteri(shares_, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(shares_, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  }
  // GL's rows run bottom-up.
  std::vector<glm::vec4> texels(pixels);
  for (int y = 0; y < shares->height; ++y) {
    for (int x = 0; x < shares->width; ++x) {
      const auto from = static_cast<std::size_t>(y) * shares->width + x;
      const auto to = static_cast<std::size_t>(shares->height - 1 - y) * shares->width + x;
      texels[to] = glm::vec4(shares->share[from], shares->distance[from]);
    }
  }
  glTextureSubImage2D(shares_, 0, 0, 0, shares->width, shares->height, GL_RGBA, GL_FLOAT,
                      texels.data());
  share_width_ = shares->width;
  share_height_ = shares->height;
  RADLAB_CHECK_GL("PixelLights::set_shares");
}

void PixelLights::bind(const ShaderProgram& program, int width, int height) const {
  program.set("u_light_count", count_);
  if (count_ > 0) glBindBufferBase(GL_UNIFORM_BUFFER, 0, lights_);
  const bool shares = count_ > 0 && has_albedo_ && share_width_ == width && share_height_ == height;
  program.set("u_pixel_shares", shares ? 1 : 0);
  if (shares) {
    glBindTextureUnit(kShareTextureUnit, shares_);
    program.set("u_share_texture", kShareTextureUnit);
  }
}

}  // namespace radlab
