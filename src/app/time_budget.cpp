#include "app/time_budget.h"

#include <algorithm>

#include "radiosity/radiosity_mesh.h"

namespace radlab {

std::string choose_for_time_limit(const Scene& scene, RenderMode mode, double seconds,
                                  RadiosityOptions* radiosity, TraceParams* trace) {
  const bool traced = mode == RenderMode::raytrace || mode == RenderMode::pathtrace;
  // The passes of a traced mode take the time the solve leaves, so as many as fit.
  if (traced) trace->spp = 1 << 20;
  if (mode == RenderMode::pathtrace) return "path tracing until the time is up";
  const double solve = mode == RenderMode::raytrace ? seconds / 3.0 : seconds;
  const float patch = default_patch_size(scene);
  radiosity->form_factors = FormFactorMethod::raycast;
  radiosity->solver.method = SolverMethod::southwell;
  radiosity->meshing.elements_per_patch = 2;
  std::string choice;
  if (solve < 1.0) {
    radiosity->meshing.patch_size = 2.0f * patch;
    radiosity->stop.tolerance = 0.01;
    choice = "coarse patches, ray-cast, to 1 %";
  } else if (solve < 8.0) {
    radiosity->meshing.patch_size = patch;
    radiosity->stop.tolerance = 0.003;
    choice = "default patches, ray-cast, to 0.3 %";
  } else {
    radiosity->meshing.patch_size = patch;
    radiosity->adaptive = true;
    radiosity->stop.tolerance = 0.001;
    choice = "default patches, adaptive meshing, ray-cast, to 0.1 %";
  }
  if (traced) {
    // The solve's own stop: a third of S counted from the start, so the passes get the rest.
    radiosity->stop.time_limit_s = solve;
    choice += ", then tracing until the time is up";
  } else {
    // Room for the render after the solve (a headless context, one frame, the file).
    radiosity->stop.time_limit_s = std::max(0.5 * seconds, 0.9 * seconds - 0.05);
  }
  return choice;
}

}  // namespace radlab
