#pragma once

#include <cstddef>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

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
  // Optional wireframe overlays, as vertex index pairs: the radiosity mesh's element edges,
  // and the subset that bounds patches.
  std::vector<glm::uvec2> element_edges;
  std::vector<glm::uvec2> patch_edges;
};

}  // namespace radlab
