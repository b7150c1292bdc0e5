#pragma once

#include <vector>

#include "scene/display_mesh.h"
#include "scene/pixel_shares.h"

namespace radlab {

class ShaderProgram;

// The GL side of DisplayMesh's per-pixel direct light: the vertices' light weights and light
// direct as vertex attributes 8 and 9 of the renderer's vertex array, and the lights' polygons
// in a uniform block (binding 0) that scene.frag integrates per pixel in its correction pass
// (Renderer::render). A mesh without them, or with more lights than scene.frag takes, leaves
// the attributes off (they read as zero) and no light.
// With the vertices' ρ/π (DisplayMesh::light_albedo, attribute 10) and a frame's PixelShares
// (a texture), the pass takes the visible share per pixel instead of the vertices'.
class PixelLights {
 public:
  static constexpr int kWeightAttribute = 8, kDirectAttribute = 9, kAlbedoAttribute = 10;
  static constexpr int kShareTextureUnit = 2;  // after the albedo and emission textures
  // scene.frag's limits: lights, and vertices a light's polygon.
  static constexpr std::size_t kMostLights = 16;
  static constexpr std::size_t kMostVertices = 8;

  // `vertex_array`: the renderer's, whose attributes 8 and 9 this sets up.
  explicit PixelLights(unsigned vertex_array);
  ~PixelLights();
  PixelLights(const PixelLights&) = delete;
  PixelLights& operator=(const PixelLights&) = delete;

  // Whether the mesh's lights fit scene.frag's limits and its weights its vertices.
  static bool fits(const DisplayMesh& mesh) {
    return fits(mesh.lights, mesh.light_weight.size(), mesh.light_direct.size(),
                mesh.positions.size());
  }
  static bool fits(const std::vector<DisplayMesh::Light>& lights, std::size_t weights,
                   std::size_t directs, std::size_t vertices);
  void set_mesh(const DisplayMesh& mesh) {
    set(mesh.light_weight, mesh.light_direct, mesh.lights, mesh.positions.size(),
        &mesh.light_albedo);
  }
  // The same from its parts, for a mesh of `vertices` already uploaded; none where they do not
  // fit (empty lights: none). `albedo` (optional, per vertex): what per-pixel shares need.
  void set(const std::vector<glm::vec3>& weight, const std::vector<glm::vec3>& direct,
           const std::vector<DisplayMesh::Light>& lights, std::size_t vertices,
           const std::vector<glm::vec3>* albedo = nullptr);
  // The visible shares of the next frames' pixels (null or empty: none, the vertices' shares).
  void set_shares(const PixelShares* shares);
  // Before a draw with the scene program into a target of width × height: its light count,
  // the buffer bound, and the shares where they are of that size and the mesh has its albedo.
  void bind(const ShaderProgram& program, int width, int height) const;
  int count() const { return count_; }

 private:
  unsigned vertex_array_ = 0;
  unsigned weights_ = 0;  // per vertex, vec3
  unsigned direct_ = 0;   // per vertex, vec3
  unsigned albedo_ = 0;   // per vertex, vec3
  unsigned lights_ = 0;   // std140: {vec4 radiance, vertex count in w; vec4 normal; vec4[8]}
  unsigned shares_ = 0;   // texture, RGBA32F: share, distance
  int count_ = 0;
  bool has_albedo_ = false;
  int share_width_ = 0, share_height_ = 0;  // 0: no shares
};

}  // namespace radlab
