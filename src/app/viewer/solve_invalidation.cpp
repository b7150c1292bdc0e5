#include "app/viewer/solve_invalidation.h"

namespace radlab {

Invalidation invalidation_between(const RadiosityOptions& before, const RadiosityOptions& after) {
  if (before.meshing.patch_size != after.meshing.patch_size ||
      before.meshing.elements_per_patch != after.meshing.elements_per_patch ||
      before.max_elements != after.max_elements ||
      before.matrix_memory_budget != after.matrix_memory_budget) {
    return Invalidation::remesh;
  }
  if (before.form_factors != after.form_factors ||
      before.hemicube_resolution != after.hemicube_resolution ||
      before.hemicube_jitter != after.hemicube_jitter || before.shadow_rays != after.shadow_rays) {
    return Invalidation::form_factors;
  }
  if (before.solver.method != after.solver.method ||
      before.solver.overshooting != after.solver.overshooting ||
      before.solver.hierarchical_threshold != after.solver.hierarchical_threshold ||
      before.solver.link_rays != after.solver.link_rays ||
      before.solver.sky_rays != after.solver.sky_rays) {
    return Invalidation::restart;
  }
  if (before.ambient != after.ambient) return Invalidation::recolor;
  return Invalidation::none;
}

const char* invalidation_name(Invalidation invalidation) {
  switch (invalidation) {
    case Invalidation::none:
      return "none";
    case Invalidation::recolor:
      return "recolor";
    case Invalidation::restart:
      return "restart";
    case Invalidation::form_factors:
      return "form factors";
    case Invalidation::remesh:
      return "remesh";
  }
  return "?";
}

}  // namespace radlab
