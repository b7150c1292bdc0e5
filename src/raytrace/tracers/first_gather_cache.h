#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec2.hpp>

#include "raytrace/tracers/irradiance_cache.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {

struct IrradianceCacheParams {
  int rays = 256;          // gather rays a record (a k × k Sobol net, k = ceil(√rays))
  float accuracy = 0.25f;  // Ward's a: how far a record reaches, in its R
  // Candidate records at pixel centres every `coarsest_spacing` pixels, then every half of
  // that where none reaches yet, down to `finest_spacing`; where none reaches then, the camera
  // samples gather for themselves.
  int coarsest_spacing = 32, finest_spacing = 4;
  // A record reaches (a·R) at least this many pixels and at most that many, where its point
  // lies: R alone is 0 in a corner and unbounded on an open plane.
  float min_reach_pixels = 1.0f, max_reach_pixels = 48.0f;
  bool gradients = true;  // Ward & Heckbert's, to extrapolate each record over its reach
  // On the finest grid, a record wherever the view changes within `edge_pixels` (another
  // surface, facing or depth), reached by others or not: the furnished room, `render
  // --time-limit S`, two runs each, without / with (3 pixels): S = 0.5 3.41-3.43 / 3.11-3.26 %,
  // S = 0.75 2.71-2.76 / 2.51-2.53 %, S = 1 2.51-2.79 / 2.30 %, for 822 records where 615 were.
  bool records_at_edges = true;
  float edge_pixels = 3.0f;
  // Seconds the cache may take (0: no bound): no finer grid starts that would, by the last
  // one's time, end past it, but as many of its quarters (grid_quarter) as would not.
  double budget_seconds = 0.0;
};

// Quarter q (0-3) of a grid's pixels, `spacing` apart: those of one parity of their grid
// coordinates, (0, 0), (1, 1), (1, 0), (0, 1) in turn, a grid twice as wide; each 2 × 2 block of
// the grid holds one of each, so that any of them spreads over the whole view.
std::vector<glm::ivec2> grid_quarter(const std::vector<glm::ivec2>& pixels, int spacing,
                                     int quarter);

// The irradiance cache of the camera's view for the Whitted tracer's final gather at its
// first hits (DiffuseMode::gather): camera rays through pixel centres on ever finer grids,
// and a record made with `rays` gather rays wherever the hit takes a gather and no record
// made before reaches it (Ward, Rubinstein & Clear 1988). Records of one grid are made in
// parallel. Indirect light on flat walls is then the mean of a few hundred rays, where each
// camera sample's own few rays left visible noise; near other geometry (R small) records are
// close together, and where even the finest grid leaves a gap the samples gather as before.
IrradianceCache build_irradiance_cache(const WhittedTracer& tracer, const PinholeCamera& camera,
                                       const IrradianceCacheParams& params, RayCounts* counts);

}  // namespace radlab
