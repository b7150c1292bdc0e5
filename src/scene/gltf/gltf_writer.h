#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace radlab {

// One surface of a baked scene: triangles with per-vertex linear colours.
struct BakedSurface {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec3> colors;  // linear radiance (W·sr⁻¹·m⁻²), written as COLOR_0
  std::vector<glm::uvec3> triangles;
  // A surface with a base colour texture: TEXCOORD_0 (its coordinates, before the transform)
  // and the texture under an unlit material of factor albedo_factor. `colors` then hold the
  // irradiance over π, (B − E)/(π ρ̄), which glTF's unlit model multiplies the texture and the
  // factor by, and `radiance` holds B/π (for _RADIANCE).
  std::vector<glm::vec2> texcoords;
  TextureRef texture;  // index into the textures write_baked_gltf is given
  glm::vec3 albedo_factor{1.0f};
  std::vector<glm::vec3> radiance;
  bool textured() const { return texture.used() && texcoords.size() == positions.size(); }
};

// Writes .glb or .gltf (buffers embedded) by extension: one node and mesh per surface, each
// with an unlit white material (KHR_materials_unlit) so viewers show COLOR_0 as it is.
// COLOR_0 holds the radiance clamped to [0, 1], as glTF requires; _RADIANCE holds all of it.
// A textured surface gets an unlit material of its own with its base colour texture (PNG,
// embedded, with its sampler and KHR_texture_transform), and COLOR_0 the irradiance to
// multiply it by (see BakedSurface).
// Throws Error(path) when the file cannot be written.
void write_baked_gltf(const std::string& path, const std::vector<BakedSurface>& surfaces,
                      const std::vector<Texture>& textures = {});

// Writes a scene as it is, .glb or .gltf (buffers embedded) by extension, so that load_gltf
// reads it back the same: one node and mesh per surface with the surface's name, POSITION,
// NORMAL (where there is one a position) and indices (16-bit where they fit); every material
// (baseColorFactor, metallic and roughness factors, emission as emissiveFactor with
// KHR_materials_emissive_strength when it exceeds 1, KHR_materials_transmission,
// KHR_materials_diffuse_transmission and KHR_materials_ior where they differ from glTF's defaults);
// the cameras and the punctual lights (KHR_lights_punctual) on nodes of their own; radlab's node
// extras (sphere, analytic_radiance). Surfaces without triangles are left out. Throws Error(path)
// when the file cannot be written.
void write_scene_gltf(const Scene& scene, const std::string& path);

}  // namespace radlab
