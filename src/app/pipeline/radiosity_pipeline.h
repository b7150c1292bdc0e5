#pragma once

#include <chrono>
#include <cstddef>
#include <memory>
#include <vector>

#include "app/cli_options.h"
#include "gl/gl_context.h"
#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/solvers/solve_run.h"
#include "radiosity/solvers/solver.h"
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
  SolverMethod method = SolverMethod::southwell;  // what solved it (method_for)
  double mesh_seconds = 0.0;                      // meshing, ray-query structure, covered elements
  double solve_seconds = 0.0;                     // form factors and iterations
  // Adaptive meshing: the first solve's mesh size and how many of its elements were split.
  std::size_t coarse_elements = 0, refined_elements = 0;
};

// What every radiosity run starts from, `solve`, `render` and the viewer alike: the mesh with
// its covered elements marked and the ray queries that found them.
struct PreparedRadiosity {
  RadiosityMesh mesh;
  std::unique_ptr<RayQueries> rays;
  std::size_t covered_elements = 0;
  float scene_radius = 1.0f;
};

// Meshes within the options' limits: throws Error(scene file) over options.max_elements or,
// for the full-matrix solvers, over the memory budget; warns when nothing emits and no sky or
// sun lights the scene (the result is black, which is correct).
PreparedRadiosity prepare_radiosity(const Scene& scene, const RadiosityOptions& options);

// The hemicube's own headless context when it needs one and none is current, else null.
// Keep it alive longer than the form factors.
std::unique_ptr<GlContext> context_for_form_factors(const RadiosityOptions& options);

// The form-factor back end the options ask for. The hemicube needs a current GL context.
std::unique_ptr<FormFactors> make_form_factors(const RadiosityMesh& mesh, const RayQueries& rays,
                                               const RadiosityOptions& options, float scene_radius);

// The method that solves `mesh` when `asked` is asked for: the hierarchical solver's links
// join one-sided nodes, so a mesh with translucent surfaces is solved with Southwell instead.
SolverMethod method_for(const RadiosityMesh& mesh, SolverMethod asked);

// The solver the options ask for (method_for, with a note on stderr where it differs);
// hierarchical links cast their visibility rays against `rays` (none with analytic form
// factors, which see no occlusion). The scene's `sky` and sun are shot first, their visibility
// always cast against `rays`.
std::unique_ptr<Solver> make_configured_solver(const RadiosityMesh& mesh, FormFactors& form_factors,
                                               const RayQueries& rays,
                                               const RadiosityOptions& options, float scene_radius,
                                               const Sky& sky = {});

// Adaptive meshing's second mesh: `mesh` with the elements split where `radiosity` varies
// most, covered elements marked again. Throws Error(scene file) over options.max_elements.
RadiosityMesh refined_mesh(const Scene& scene, const RadiosityMesh& mesh,
                           const std::vector<glm::dvec3>& radiosity, const RayQueries& rays,
                           const RadiosityOptions& options, std::size_t* split_count);

// Mesh, form factors and solve, as the options say (see prepare_radiosity for the errors).
// With options.adaptive, the first solve stops at a tolerance of 0.01 at the finest, the
// mesh is refined, and the second solve goes to the options' stop.
RadiosityOutcome solve_radiosity(const Scene& scene, const RadiosityOptions& options,
                                 std::chrono::steady_clock::time_point started);

}  // namespace radlab
