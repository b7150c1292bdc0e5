#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {

// Final gathering with few rays a vertex leaves blotches on flat walls: each vertex's
// indirect estimate carries its own noise. The indirect light is smooth where the element
// solution is, so the noise is filtered out of the *correction* the gather makes to that
// solution, not out of the values: for each gathered vertex i,
//   filtered_i = guide_i + Σ_j w_ij (gathered_j − guide_j) / Σ_j w_ij,
// over the gathered vertices j of its surface within three times its elements' size,
// facing within about 25° of it, w_ij = (1 − d/R)². The guide (the element solution's indirect
// radiance at the vertex) keeps the solution's own gradients, contact darkening included, and
// the direct light, exact per vertex, is not touched at all.
struct GatherFilterParams {
  float radius_in_elements = 3.0f;  // R over √(mean area of the vertex's elements)
  float min_facing = 0.9f;          // cos of the largest normal difference filtered across
};

// `vertices` are the gathered mesh positions; `gathered` and `guide` are per mesh position
// and only `vertices`' entries of `gathered` are read and changed.
void filter_gathered_indirect(const RadiosityMesh& mesh, const std::vector<std::uint32_t>& vertices,
                              const std::vector<glm::vec3>& guide, std::vector<glm::vec3>* gathered,
                              const GatherFilterParams& params = {});

}  // namespace radlab
