#pragma once

#include <chrono>
#include <memory>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/radiosity_result.h"
#include "radiosity/solvers/solve_run.h"
#include "raytrace/embree_ray_queries.h"

#include "radiosity/physical_bound.h"

namespace radlab::testing {

enum class Backend { analytic, raycast };

constexpr double kExactCaseThreshold = 1e-7;

struct Solved {
  RadiosityMesh mesh;
  SolverState state;
  SolveRun run;
  PowerBalance power;
  std::vector<SurfaceRadiosity> surfaces;  // ambient off
};

// The whole pipeline short of the command line: mesh, covered elements, form factors, solve.
inline Solved solve_scene(const Scene& scene, const MeshingParams& meshing, SolverMethod method,
                          Backend backend = Backend::raycast, double tolerance = 1e-7,
                          bool overshooting = false, int max_steps = 0,
                          double hierarchical_threshold = kExactCaseThreshold) {
  Solved out;
  out.mesh = build_radiosity_mesh(scene, meshing);
  const auto rays = build_embree_ray_queries(scene);
  const float radius = scene_bounds(scene).radius();
  mark_covered_elements(&out.mesh, *rays, radius);
  std::unique_ptr<FormFactors> ff = backend == Backend::analytic
                                        ? make_analytic_form_factors(out.mesh)
                                        : make_raycast_form_factors(out.mesh, *rays, {16, radius});
  SolverParams params;
  params.method = method;
  params.overshooting = overshooting;
  params.rays = backend == Backend::raycast ? rays.get() : nullptr;
  params.scene_radius = radius;
  // Fine enough that links reach the elements wherever light flows: the exact cases test the
  // hierarchical solver's links and push–pull, as they test the others' form factors; its
  // default threshold has tests of its own.
  params.hierarchical_threshold = hierarchical_threshold;
  auto solver = make_solver(out.mesh, *ff, params);
  StopCriteria stop;
  stop.tolerance = tolerance;
  stop.max_steps = max_steps;
  out.run = run_solver(*solver, out.mesh, stop, std::chrono::steady_clock::now());
  out.state = solver->state();
  out.power = power_balance(out.mesh, out.state);
  out.surfaces = surface_radiosity(scene, out.mesh, out.state.radiosity);
  // Physics as an invariant: no element brighter than E + (ρ + τ)·π·L_max, on every scene a test
  // solves with occlusion (unoccluded analytic factors overlap wherever something casts a
  // shadow, so they may sum past 1 there) and lit by emitting surfaces (the bound counts
  // point lights' direct light only, not what their lit surfaces pass on).
  if (backend == Backend::raycast && out.mesh.lights.empty()) {
    expect_physical_bound(out.mesh, out.state,
                          std::string(solver_method_name(method)) + " on a test scene");
  }
  return out;
}

inline const SurfaceRadiosity& surface(const Solved& s, const std::string& name) {
  for (const auto& r : s.surfaces) {
    if (r.name == name) return r;
  }
  throw std::runtime_error("no surface " + name);
}

// Σ F(i → p)·A_i over p's uncovered area: the share of p's light its column delivers.
inline double delivered_share(const RadiosityMesh& mesh, FormFactors& form_factors, int patch) {
  std::vector<float> column(mesh.elements.size());
  form_factors.from_patch(patch, column);
  double arrived = 0.0, area = 0.0;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i)
    arrived += static_cast<double>(column[i]) * mesh.elements[i].area;
  const Patch& p = mesh.patches[patch];
  for (std::uint32_t i = p.first_element; i < p.first_element + p.element_count; ++i)
    if (!mesh.elements[i].covered) area += mesh.elements[i].area;
  return area > 0.0 ? arrived / area : -1.0;
}

}  // namespace radlab::testing
