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
  // From the bench's Pareto front (the Cornell box at 128², against Mitsuba): final gathering
  // at the vertices beats every finer mesh, and it only needs a rough solution underneath
  // (one shadow ray per form factor, a loose tolerance) to light what its rays land on.
  radiosity->shadow_rays = 1;
  radiosity->vertex_gather_rays = 256;
  std::string choice;
  if (solve < 0.3) {
    radiosity->meshing.patch_size = 2.0f * patch;
    radiosity->meshing.elements_per_patch = 4;
    radiosity->stop.tolerance = 0.05;
    radiosity->vertex_gather_rays = 64;
    choice = "coarse patches, 4x4 elements each, to 5 %, vertex gather 64 rays";
  } else if (solve < 0.6) {
    radiosity->meshing.patch_size = patch;
    radiosity->meshing.elements_per_patch = 3;
    radiosity->stop.tolerance = 0.05;
    radiosity->vertex_gather_rays = 128;
    choice = "default patches, 3x3 elements each, to 5 %, vertex gather 128 rays";
  } else if (solve < 2.0) {
    radiosity->meshing.patch_size = patch;
    radiosity->meshing.elements_per_patch = 4;
    radiosity->stop.tolerance = 0.05;
    choice = "default patches, 4x4 elements each, to 5 %, vertex gather 256 rays";
  } else if (solve < 6.0) {
    radiosity->meshing.patch_size = patch;
    radiosity->meshing.elements_per_patch = 8;
    radiosity->stop.tolerance = 0.01;
    choice = "default patches, 8x8 elements each, to 1 %, vertex gather 256 rays";
  } else {
    radiosity->meshing.patch_size = 0.5f * patch;
    radiosity->meshing.elements_per_patch = 4;
    radiosity->stop.tolerance = 0.01;
    choice = "fine patches, 4x4 elements each, to 1 %, vertex gather 256 rays";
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
