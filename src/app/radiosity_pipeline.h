#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <vector>

#include "app/cli_options.h"
#include "radiosity/form_factors.h"
#include "radiosity/radiosity_mesh.h"
#include "radiosity/solve_run.h"
#include "radiosity/solver.h"
#include "scene/scene.h"

namespace radlab {

// A finished radiosity solve, as `solve` reports it and `render` shows it.
struct RadiosityOutcome {
  RadiosityMesh mesh;
  SolverState state;
  SolveRun run;
  PowerBalance power;
  std::vector<glm::dvec3> shown;  // per element: B, with the ambient term when it is on
  std::size_t covered_elements = 0;
  double mesh_seconds = 0.0;   // meshing, ray-query structure, covered elements
  double solve_seconds = 0.0;  // form factors and iterations
};

// The mesh the options ask for. Throws Error(scene file) when it would have more elements than
// options.max_elements.
RadiosityMesh build_mesh_within_limits(const Scene& scene, const RadiosityOptions& options);

// The form-factor back end the options ask for. The hemicube needs a current GL context.
std::unique_ptr<FormFactors> make_form_factors(const RadiosityMesh& mesh, const RayQueries& rays,
                                               const RadiosityOptions& options, float scene_radius);

// Mesh, form factors and solve, as the options say. Throws Error(scene file) when a
// full-matrix solver would exceed its memory budget. Prints a warning for a scene without
// emitters (the result is black, which is correct).
RadiosityOutcome solve_radiosity(const Scene& scene, const RadiosityOptions& options,
                                 std::chrono::steady_clock::time_point started);

}  // namespace radlab
