#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace radlab {

// One surface of a baked scene: triangles with per-vertex linear colours.
struct BakedSurface {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<glm::vec3> colors;  // linear radiance (W·sr⁻¹·m⁻²), written as COLOR_0
  std::vector<glm::uvec3> triangles;
};

// Writes .glb or .gltf (buffers embedded) by extension: one node and mesh per surface, each
// with an unlit white material (KHR_materials_unlit) so viewers show COLOR_0 as it is.
// COLOR_0 holds the radiance clamped to [0, 1], as glTF requires; _RADIANCE holds all of it.
// Throws Error(path) when the file cannot be written.
void write_baked_gltf(const std::string& path, const std::vector<BakedSurface>& surfaces);

}  // namespace radlab
