#include "app/pipeline/radiosity_pipeline.h"

#include <algorithm>
#include <cstdio>

#include "core/error.h"
#include "core/stopwatch.h"
#include "gl/gl_context.h"
#include "gl/hemicube_form_factors.h"
#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/meshing/elements_across_geometry.h"
#include "radiosity/radiosity_result.h"
#include "raytrace/embree_ray_queries.h"

namespace radlab {
namespace {

std::string gib(std::size_t bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GiB", static_cast<double>(bytes) / (1u << 30));
  return text;
}

}  // namespace

PreparedRadiosity prepare_radiosity(const Scene& scene, const RadiosityOptions& options) {
  const double elements = estimate_element_count(scene, options.meshing);
  if (elements > static_cast<double>(options.max_elements)) {
    char count[32];
    std::snprintf(count, sizeof count, "%.3g", elements);
    throw Error(scene.source, std::string("meshing would make ") + count +
                                  " elements, over the limit of " +
                                  std::to_string(options.max_elements) +
                                  "; use a larger --patch-size or fewer --elements-per-patch");
  }
  PreparedRadiosity out;
  out.mesh = build_radiosity_mesh(scene, options.meshing);
  out.rays = build_embree_ray_queries(scene);
  out.scene_radius = scene_bounds(scene).radius();
  out.covered_elements = mark_covered_elements(&out.mesh, *out.rays, out.scene_radius);
  if (options.split_across_geometry) {
    std::size_t split = 0;
    RadiosityMesh fine = split_across_geometry(out.mesh, *out.rays, out.scene_radius, &split,
                                               options.crossed_patches_by_element);
    if (fine.elements.size() > options.max_elements) {
      throw Error(scene.source, "splitting the elements across other geometry would make " +
                                    std::to_string(fine.elements.size()) +
                                    " elements, over the limit of " +
                                    std::to_string(options.max_elements));
    }
    out.mesh = std::move(fine);
    out.covered_elements = 0;
    for (const Element& e : out.mesh.elements) out.covered_elements += e.covered ? 1 : 0;
  }

  const std::size_t bytes = solver_matrix_bytes(options.solver.method, out.mesh);
  if (bytes > options.matrix_memory_budget) {
    throw Error(scene.source, std::string(solver_method_name(options.solver.method)) + " needs " +
                                  gib(bytes) + " for " + std::to_string(out.mesh.elements.size()) +
                                  " elements, over its " + gib(options.matrix_memory_budget) +
                                  " budget; use --method southwell or a larger --patch-size");
  }
  bool emits = !out.mesh.lights.empty();
  for (const glm::vec3& e : out.mesh.surface_emission) emits = emits || e != glm::vec3(0.0f);
  if (!emits && !scene.sky.lights()) {
    std::fprintf(stderr, "warning: %s: the scene has no emitter; the radiosity is black\n",
                 scene.source.c_str());
  }
  return out;
}

std::unique_ptr<GlContext> context_for_form_factors(const RadiosityOptions& options) {
  if (options.form_factors != FormFactorMethod::hemicube || gl_context_is_current()) return nullptr;
  return create_headless_context();
}

std::unique_ptr<FormFactors> make_form_factors(const RadiosityMesh& mesh, const RayQueries& rays,
                                               const RadiosityOptions& options,
                                               float scene_radius) {
  switch (options.form_factors) {
    case FormFactorMethod::hemicube:
      return make_hemicube_form_factors(
          mesh, HemicubeParams{options.hemicube_resolution, options.hemicube_jitter, scene_radius});
    case FormFactorMethod::analytic:
      return make_analytic_form_factors(mesh);
    case FormFactorMethod::raycast:
      break;
  }
  return make_raycast_form_factors(mesh, rays, RaycastParams{options.shadow_rays, scene_radius});
}

SolverMethod method_for(const RadiosityMesh& mesh, SolverMethod asked) {
  // The links join one-sided nodes; a translucent element's two sides are not one of them.
  if (asked == SolverMethod::hierarchical && mesh.translucent()) return SolverMethod::southwell;
  return asked;
}

std::unique_ptr<Solver> make_configured_solver(const RadiosityMesh& mesh, FormFactors& form_factors,
                                               const RayQueries& rays,
                                               const RadiosityOptions& options, float scene_radius,
                                               const Sky& sky) {
  SolverParams params = options.solver;
  params.method = method_for(mesh, options.solver.method);
  if (params.method != options.solver.method) {
    std::fprintf(stderr,
                 "note: %s radiosity does not support diffuse transmission; solving with %s\n",
                 solver_method_name(options.solver.method), solver_method_name(params.method));
  }
  params.rays = options.form_factors == FormFactorMethod::analytic ? nullptr : &rays;
  params.scene_radius = scene_radius;
  params.sky = sky;
  params.sky_visibility = &rays;
  return make_solver(mesh, form_factors, params);
}

RadiosityMesh refined_mesh(const Scene& scene, const RadiosityMesh& mesh,
                           const std::vector<glm::dvec3>& radiosity, const RayQueries& rays,
                           const RadiosityOptions& options, std::size_t* split_count) {
  const std::vector<bool> split = elements_to_refine(mesh, radiosity, options.refinement);
  *split_count = static_cast<std::size_t>(std::count(split.begin(), split.end(), true));
  const std::size_t count = mesh.elements.size() + 3 * *split_count;
  if (count > options.max_elements) {
    throw Error(scene.source, "adaptive meshing would make " + std::to_string(count) +
                                  " elements, over the limit of " +
                                  std::to_string(options.max_elements) +
                                  "; raise --adaptive-threshold or use a larger --patch-size");
  }
  RadiosityMesh fine = refine_mesh(mesh, split);
  mark_covered_elements(&fine, rays, scene_bounds(scene).radius());
  const std::size_t bytes = solver_matrix_bytes(options.solver.method, fine);
  if (bytes > options.matrix_memory_budget) {
    throw Error(scene.source, std::string(solver_method_name(options.solver.method)) + " needs " +
                                  gib(bytes) + " for the refined mesh's " +
                                  std::to_string(fine.elements.size()) + " elements, over its " +
                                  gib(options.matrix_memory_budget) +
                                  " budget; use --method southwell");
  }
  return fine;
}

RadiosityOutcome solve_radiosity(const Scene& scene, const RadiosityOptions& options,
                                 std::chrono::steady_clock::time_point started) {
  RadiosityOutcome out;
  const auto mesh_start = std::chrono::steady_clock::now();
  PreparedRadiosity prepared = prepare_radiosity(scene, options);
  out.covered_elements = prepared.covered_elements;
  out.mesh_seconds = seconds_since(mesh_start);
  out.mesh = std::move(prepared.mesh);

  const auto solve_start = std::chrono::steady_clock::now();
  // Declared before the form factors, so their GL objects go first.
  const std::unique_ptr<GlContext> context = context_for_form_factors(options);
  std::unique_ptr<FormFactors> form_factors =
      make_form_factors(out.mesh, *prepared.rays, options, prepared.scene_radius);
  std::unique_ptr<Solver> solver = make_configured_solver(
      out.mesh, *form_factors, *prepared.rays, options, prepared.scene_radius, scene.sky);
  if (options.adaptive) {
    // The first solve only has to show where the radiosity varies.
    StopCriteria coarse = options.stop;
    coarse.tolerance = std::max(coarse.tolerance, 0.01);
    run_solver(*solver, out.mesh, coarse, started);
    out.coarse_elements = out.mesh.elements.size();
    RadiosityMesh fine =
        refined_mesh(scene, out.mesh, shown_radiosity(out.mesh, solver->state(), options.ambient),
                     *prepared.rays, options, &out.refined_elements);
    out.covered_elements = 0;
    for (const Element& e : fine.elements) out.covered_elements += e.covered ? 1 : 0;
    solver.reset();
    form_factors.reset();
    out.mesh = std::move(fine);
    form_factors = make_form_factors(out.mesh, *prepared.rays, options, prepared.scene_radius);
    solver = make_configured_solver(out.mesh, *form_factors, *prepared.rays, options,
                                    prepared.scene_radius, scene.sky);
  }
  out.method = method_for(out.mesh, options.solver.method);
  out.run = run_solver(*solver, out.mesh, options.stop, started);
  if (out.run.stopped_by == "diverged")
    std::fprintf(stderr,
                 "warning: %s: the solve diverged after %d steps (unshot light %.3g times what "
                 "was emitted): the %s form factors sum past 1 (analytic ones ignore what casts "
                 "a shadow); use --form-factors raycast or hemicube\n",
                 scene.source.c_str(), out.run.iterations, out.run.unshot_fraction,
                 form_factor_method_name(options.form_factors));
  out.solve_seconds = seconds_since(solve_start);
  out.state = solver->state();
  out.power = power_balance(out.mesh, out.state);
  out.shown = shown_radiosity(out.mesh, out.state, options.ambient);
  return out;
}

}  // namespace radlab
