#pragma once

// Scenes under a sky (scene/sky.h, +Y up) for the radiosity and ray-tracer tests, and the
// solve they share: answers in closed form from Howell's view factors.

#include <chrono>
#include <memory>
#include <string>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/radiosity_result.h"
#include "radiosity/solvers/solve_run.h"
#include "radiosity/solvers/solver.h"
#include "radiosity_test_scenes.h"
#include "raytrace/embree_ray_queries.h"
#include "scene/scene.h"

namespace radlab::testing {

// A unit floor [0, 1]² in y = 0, facing up.
inline void add_sky_floor(Scene* scene, int material) {
  add_quad(scene, "floor", material, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0});
}

// The floor with four walls of height h facing in, and no top: open to the sky.
inline Scene open_box(float h, glm::vec3 floor_rho, glm::vec3 wall_rho) {
  Scene scene;
  const int floor = add_material(&scene, floor_rho);
  const int wall = add_material(&scene, wall_rho);
  add_sky_floor(&scene, floor);
  add_quad(&scene, "x0", wall, {0, 0, 0}, {0, h, 0}, {0, h, 1}, {0, 0, 1});  // normal +x
  add_quad(&scene, "x1", wall, {1, 0, 0}, {1, 0, 1}, {1, h, 1}, {1, h, 0});  // normal −x
  add_quad(&scene, "z0", wall, {0, 0, 0}, {1, 0, 0}, {1, h, 0}, {0, h, 0});  // normal +z
  add_quad(&scene, "z1", wall, {0, 0, 1}, {0, h, 1}, {1, h, 1}, {1, 0, 1});  // normal −z
  return scene;
}

struct SkySolved {
  RadiosityMesh mesh;
  SolverState state;
  SolveRun run;
  PowerBalance power;
  std::vector<SurfaceRadiosity> surfaces;  // ambient off
};

// Mesh, covered elements, form factors (ray-cast, or analytic where nothing occludes the
// exchange between surfaces: an open box's inside is convex), and a solve lit by scene.sky,
// its visibility ray-cast in either case.
inline SkySolved solve_under_sky(const Scene& scene, const MeshingParams& meshing,
                                 SolverMethod method, bool analytic, int sky_rays = 64,
                                 double tolerance = 1e-7) {
  SkySolved out;
  out.mesh = build_radiosity_mesh(scene, meshing);
  const auto rays = build_embree_ray_queries(scene);
  const float radius = scene_bounds(scene).radius();
  mark_covered_elements(&out.mesh, *rays, radius);
  const std::unique_ptr<FormFactors> ff =
      analytic ? make_analytic_form_factors(out.mesh)
               : make_raycast_form_factors(out.mesh, *rays, {16, radius});
  SolverParams params;
  params.method = method;
  params.rays = analytic ? nullptr : rays.get();
  params.scene_radius = radius;
  params.hierarchical_threshold = 1e-7;
  params.sky = scene.sky;
  params.sky_rays = sky_rays;
  params.sky_visibility = rays.get();
  const auto solver = make_solver(out.mesh, *ff, params);
  StopCriteria stop;
  stop.tolerance = tolerance;
  out.run = run_solver(*solver, out.mesh, stop, std::chrono::steady_clock::now());
  out.state = solver->state();
  out.power = power_balance(out.mesh, out.state);
  out.surfaces = surface_radiosity(scene, out.mesh, out.state.radiosity);
  return out;
}

// The area-weighted mean over a surface's uncovered elements of what the sky and sun delivered
// directly (SolverState::direct_irradiance), one channel.
inline double mean_direct(const SkySolved& s, int surface) {
  double sum = 0.0, area = 0.0;
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    const Element& e = s.mesh.elements[i];
    if (e.surface != surface || e.covered) continue;
    sum += s.state.direct_irradiance[i].x * e.area;
    area += e.area;
  }
  return sum / area;
}

}  // namespace radlab::testing
