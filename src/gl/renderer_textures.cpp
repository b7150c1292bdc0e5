// The renderer's textured surfaces: their textures uploaded as linear half floats with
// mipmaps, and the draws of the triangle ranges that use them (renderer.h).

#include <algorithm>
#include <cmath>
#include <vector>

#include "gl/gl_api.h"
#include "gl/renderer.h"
#include "gl/shader_program.h"

namespace radlab {
namespace {

template <typename T>
void upload_attribute(GLuint buffer, const std::vector<T>& data) {
  glNamedBufferData(buffer, static_cast<GLsizeiptr>(data.size() * sizeof(T)),
                    data.empty() ? nullptr : data.data(), GL_STATIC_DRAW);
}

}  // namespace

void Renderer::release_textures() {
  if (!textures_.empty())
    glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
  textures_.clear();
  materials_.clear();
  textured_ranges_.clear();
}

namespace {

GLint gl_wrap(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::clamp_to_edge:
      return GL_CLAMP_TO_EDGE;
    case TextureWrap::mirrored_repeat:
      return GL_MIRRORED_REPEAT;
    default:
      return GL_REPEAT;
  }
}

}  // namespace

void Renderer::upload_textures(const DisplayMesh& mesh) {
  release_textures();
  const bool textured = mesh.textured() && mesh.texcoords[0].size() == mesh.positions.size() &&
                        mesh.texcoords[1].size() == mesh.positions.size() &&
                        mesh.albedo_mean.size() == mesh.positions.size() &&
                        mesh.emission_mean.size() == mesh.positions.size();
  for (GLuint k = 0; k < 4; ++k) {
    if (textured)
      glEnableVertexArrayAttrib(vertex_array_, 4 + k);
    else
      glDisableVertexArrayAttrib(vertex_array_, 4 + k);
  }
  if (!textured) return;
  upload_attribute(texture_buffers_[0], mesh.texcoords[0]);
  upload_attribute(texture_buffers_[1], mesh.texcoords[1]);
  upload_attribute(texture_buffers_[2], mesh.albedo_mean);
  upload_attribute(texture_buffers_[3], mesh.emission_mean);
  const std::vector<Texture>& source = *mesh.textures;
  textures_.resize(source.size());
  if (!textures_.empty())
    glCreateTextures(GL_TEXTURE_2D, static_cast<GLsizei>(textures_.size()), textures_.data());
  std::vector<float> linear;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const Texture& t = source[i];
    const GLuint name = textures_[i];
    int levels = 1;
    for (int size = std::max(t.width, t.height); size > 1; size /= 2) ++levels;
    // Decoded here, exactly as the CPU samples it (GL_SRGB8's decoding is approximate on
    // llvmpipe, by up to 2 %), and kept as half floats.
    linear.resize(t.srgb.size());
    for (std::size_t k = 0; k < linear.size(); ++k) linear[k] = srgb_to_linear(t.srgb[k]);
    glTextureStorage2D(name, levels, GL_RGB16F, t.width, t.height);
    // Row 0 of the image is v = 0, as GL's first row is t = 0: no flip.
    glTextureSubImage2D(name, 0, 0, 0, t.width, t.height, GL_RGB, GL_FLOAT, linear.data());
    glGenerateTextureMipmap(name);
    glTextureParameteri(name, GL_TEXTURE_WRAP_S, gl_wrap(t.wrap_s));
    glTextureParameteri(name, GL_TEXTURE_WRAP_T, gl_wrap(t.wrap_t));
    glTextureParameteri(name, GL_TEXTURE_MAG_FILTER, t.nearest ? GL_NEAREST : GL_LINEAR);
    glTextureParameteri(name, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  }
  materials_ = mesh.materials;
  textured_ranges_ = mesh.textured_ranges;
}

namespace {

// KHR_texture_transform as two rows of an affine map: uv' = (row0 · (u, v, 1), row1 · ...).
void set_transform(const ShaderProgram& program, const char* row0, const char* row1,
                   const TextureTransform& t) {
  const float c = std::cos(t.rotation), s = std::sin(t.rotation);
  program.set(row0, glm::vec3(c * t.scale.x, s * t.scale.y, t.offset.x));
  program.set(row1, glm::vec3(-s * t.scale.x, c * t.scale.y, t.offset.y));
}

}  // namespace

// Triangles [first, first + count), the textured ranges among them with their textures.
void Renderer::draw_triangles(const ShaderProgram& program, std::size_t first, std::size_t count) {
  auto draw = [](std::size_t from, std::size_t n) {
    if (n == 0) return;
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(n * 3), GL_UNSIGNED_INT,
                   reinterpret_cast<const void*>(from * 3 * sizeof(std::uint32_t)));
  };
  const std::size_t end = first + count;
  std::size_t at = first;
  for (const DisplayMesh::TexturedRange& r : textured_ranges_) {
    const std::size_t from = std::max(r.first_triangle, at);
    const std::size_t to = std::min(r.first_triangle + r.triangle_count, end);
    if (from >= to) continue;
    draw(at, from - at);
    const DisplayMesh::Material& m = materials_[r.material];
    auto bind = [&](const TextureRef& ref, int unit, const char* has, const char* set,
                    const char* row0, const char* row1) {
      const bool used = ref.used() && static_cast<std::size_t>(ref.texture) < textures_.size();
      program.set(has, used ? 1 : 0);
      if (!used) return;
      glBindTextureUnit(static_cast<GLuint>(unit), textures_[ref.texture]);
      program.set(set, ref.texcoord);
      set_transform(program, row0, row1, ref.transform);
    };
    program.set("u_textured", 1);
    program.set("u_albedo_texture", 0);
    program.set("u_emission_texture", 1);
    bind(m.albedo, 0, "u_has_albedo_texture", "u_albedo_set", "u_albedo_row0", "u_albedo_row1");
    bind(m.emission, 1, "u_has_emission_texture", "u_emission_set", "u_emission_row0",
         "u_emission_row1");
    program.set("u_albedo_factor", m.albedo_factor);
    program.set("u_emission_factor", m.emission_factor);
    draw(from, to - from);
    program.set("u_textured", 0);
    at = to;
  }
  draw(at, end - at);
}

}  // namespace radlab
