#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/texture.h"

namespace radlab {

// What the GL renderer draws: triangles with per-vertex colours, interpolated (Gouraud).
// The albedo view fills it from materials; the radiosity view from the solution's vertex
// radiosities. Colours are linear; the renderer shades
//   radiance = emission + color × (headlight ? |n·v| : 1).
struct DisplayMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec3> colors;
  std::vector<glm::vec3> emission;
  std::vector<glm::uvec3> triangles;
  // The first this many triangles are drawn pushed back in depth (glPolygonOffset), so that
  // anything coplanar with them wins: surfaces lying under others.
  std::size_t recessed_triangles = 0;
  // The last this many triangles are drawn with back faces culled: the two coincident layers
  // of a translucent surface, each showing its own side's radiosity from that side.
  std::size_t one_sided_triangles = 0;
  // Optional wireframe overlays, as vertex index pairs: the radiosity mesh's element edges,
  // and the subset that bounds patches.
  std::vector<glm::uvec2> element_edges;
  std::vector<glm::uvec2> patch_edges;

  // Textures (all empty on an untextured mesh). A triangle in a textured range is shaded
  //   radiance = max(color − emission_mean, 0) / albedo_mean × ρ(uv) × shade + E(uv),
  // ρ(uv) = min(albedo_factor × base colour texture, 0.999), E(uv) = emission_factor ×
  // emissive texture: the irradiance the vertex colours carry (B/ρ̄) times the albedo at the
  // pixel, so that the texture stays sharp however coarse the mesh.
  struct Material {
    TextureRef albedo, emission;  // index into *textures
    glm::vec3 albedo_factor{1.0f};
    glm::vec3 emission_factor{0.0f};
  };
  struct TexturedRange {
    std::size_t first_triangle = 0;
    std::size_t triangle_count = 0;
    int material = 0;  // index into materials
  };
  std::array<std::vector<glm::vec2>, 2> texcoords;  // per vertex, before the transforms
  std::vector<glm::vec3> albedo_mean;               // per vertex: ρ̄, what colours divide by
  std::vector<glm::vec3> emission_mean;             // per vertex: the E/π inside the colours
  std::vector<Material> materials;
  std::vector<TexturedRange> textured_ranges;  // in triangle order, disjoint
  // The scene's textures, read only by Renderer::set_mesh (the scene outlives that call).
  const std::vector<Texture>* textures = nullptr;
  bool textured() const { return !textured_ranges.empty() && textures; }
};

}  // namespace radlab
