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
//
// Where each gathered value's noise is known (its standard error σ, `noise`), the filter is
// bilateral too (Tomasi & Manduchi 1998): w_ij is also multiplied by
//   exp(−|r_j − r_i|² / (2 κ² (σ_i² + σ_j²))),
// r the residuals (gathered − guide), |·|² their channels' mean square, κ = range_sigmas. A
// residual that differs from the vertex's by far more than their noise is structure the rays
// resolved and the elements missed (a floor's darkening towards the foot of what stands on it,
// the light falling towards a room's corners), which the plain filter blurred over its radius:
// it counts less; noise of that size still averages out. It then bears a wider radius (below).
// The teapot box at fixed settings (its coarse patches of 4 × 4 elements, two passes), plain /
// bilateral at 4.5 elements: 25 rays a vertex 2.69 / 2.48 %, 49 rays 2.29 / 2.18 %, 100 rays
// 2.11 / 2.05 %, 400 rays 2.00 / 1.80 % (unfiltered 1.86 %, 1 024 rays unfiltered 1.81 %).
struct GatherFilterParams {
  float radius_in_elements = 3.0f;  // R over √(mean area of the vertex's elements)
  float min_facing = 0.9f;          // cos of the largest normal difference filtered across
  // Per mesh position (null: not known), the standard error of each of `vertices`' gathered
  // values (GatheredRadiance::indirect_noise), and κ.
  const std::vector<float>* noise = nullptr;
  float range_sigmas = 2.0f;
};

// The radius in elements with `noise` known: measured with it (the teapot box at fixed settings,
// 25 / 49 / 400 rays a vertex, κ = 2: 3 elements 2.74 / 2.25 / 1.79 %, 4.5 elements 2.48 /
// 2.18 / 1.80 %, 6 elements 2.52 / 2.25 %).
constexpr float kBilateralRadiusInElements = 4.5f;

// `vertices` are the gathered mesh positions; `gathered` and `guide` are per mesh position
// and only `vertices`' entries of `gathered` are read and changed.
void filter_gathered_indirect(const RadiosityMesh& mesh, const std::vector<std::uint32_t>& vertices,
                              const std::vector<glm::vec3>& guide, std::vector<glm::vec3>* gathered,
                              const GatherFilterParams& params = {});

}  // namespace radlab
