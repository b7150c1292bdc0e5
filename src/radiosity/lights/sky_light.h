#pragma once

#include <vector>

#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/ray_queries.h"
#include "scene/sky.h"

namespace radlab {

// The sky and the sun (scene/sky.h) as radiosity sources: like the point lights, they shoot
// once, before the first step, and never receive. What they deliver is direct irradiance, per
// element, found with rays from the element's centre:
//  - the sky: `sky_rays` cosine-weighted directions, stratified over a k × k grid (k =
//    ceil(sqrt(sky_rays))) and jittered, deterministic per element. The estimate is the
//    closed-form unoccluded irradiance times the visible share of the sampled sky radiance,
//    so an element that sees all of its sky (or none) is exact; only partly open ones are noisy.
//  - the sun: one shadow ray towards it, times the irradiance × max(0, n·s).
// `rays` null: nothing occludes. `offset`: how far rays start off the element.
struct SkyLightParams {
  int sky_rays = 64;
  const RayQueries* rays = nullptr;
  float offset = 1e-5f;
};

// Per element, W/m² per unit colour; 0 for covered elements (they lie under other geometry).
std::vector<double> sky_irradiance(const RadiosityMesh& mesh, const Sky& sky,
                                   const SkyLightParams& params);

}  // namespace radlab
