#pragma once

#include "app/cli_options.h"

namespace radlab {

// What a change of radiosity options costs the viewer, cheapest first. Display settings
// (exposure, tone map, edges, false colour) and the camera are not radiosity options at all,
// so by construction they never re-solve.
enum class Invalidation {
  none,          // e.g. the tolerance: the same solution, judged differently
  recolor,       // the ambient term: the same solution, shown differently
  restart,       // solver method, overshooting, sky rays: same mesh and form factors, a new solve
  form_factors,  // back end, resolution, rays: same mesh, new form factors, a new solve
  remesh,        // patch size, elements per patch: everything anew
};

Invalidation invalidation_between(const RadiosityOptions& before, const RadiosityOptions& after);

const char* invalidation_name(Invalidation invalidation);

}  // namespace radlab
