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
  // Optional per-pixel direct light (empty: none). Each pixel gets, on top of the Gouraud
  // colour, the correction
  //   light_weight × Σ E(light) − light_direct,
  // E being the light's exact unoccluded irradiance at the pixel (Lambert's formula over its
  // polygon, clipped to the pixel's horizon), light_weight ρ/π × the lights' visible share and
  // light_direct the lights' part of the colours, both interpolated from the vertices: where
  // all of a light is seen its falloff is then exact at every pixel however coarse the mesh,
  // and only the shadows' visibility is interpolated. The correction is small and smooth
  // within a surface, so the renderer works it out once a pixel, at its centre, whatever the
  // frame's samples.
  struct Light {
    std::vector<glm::vec3> polygon;  // convex or not, planar; emits on `normal`'s side only
    glm::vec3 normal{0.0f, 0.0f, 1.0f};
    glm::vec3 radiance{0.0f};  // W·sr⁻¹·m⁻²
  };
  std::vector<glm::vec3> light_weight;  // per vertex
  std::vector<glm::vec3> light_direct;  // per vertex, part of `colors`
  // Optional with them, per vertex: ρ/π alone, by which a frame's shares per pixel
  // (scene/pixel_shares.h) take the vertices' place: then the shadows are per pixel too.
  std::vector<glm::vec3> light_albedo;
  std::vector<Light> lights;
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
