// A closed room lets no light out: whatever the solve shoots must arrive somewhere. The
// furnished room is closed, and full of what real models hold: boxes standing open-bottomed on
// the floor with others resting on them (a sofa's base and its cushions), books pressed
// together, chairs whose seats the walls' patches cross. Its light must stay in the room at
// the ray-cast back end's cheapest setting, one shadow ray a form factor, which
// `render --time-limit` uses below 4 s.
#include <gtest/gtest.h>

#include <chrono>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/meshing/elements_across_geometry.h"
#include "radiosity/solvers/solve_run.h"
#include "raytrace/embree_ray_queries.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {
namespace {

TEST(ClosedRoomEnergy, OneShadowRayLosesLittleOfTheFurnishedRoomsLight) {
  const Scene scene = make_furnished_room(1);
  const float radius = scene_bounds(scene).radius();
  RadiosityMesh mesh = build_radiosity_mesh(scene, {default_patch_size(scene), 2});
  const auto rays = build_embree_ray_queries(scene);
  mark_covered_elements(&mesh, *rays, radius);
  std::size_t split = 0;
  mesh = split_across_geometry(mesh, *rays, radius, &split);
  EXPECT_GT(split, 0u);
  auto form_factors = make_raycast_form_factors(mesh, *rays, {1, radius});
  SolverParams params;
  params.method = SolverMethod::southwell;
  params.rays = rays.get();
  params.scene_radius = radius;
  auto solver = make_solver(mesh, *form_factors, params);
  StopCriteria stop;
  stop.tolerance = 0.05;
  run_solver(*solver, mesh, stop, std::chrono::steady_clock::now());
  const PowerBalance power = power_balance(mesh, solver->state());
  // The three channels' mean share (their reflectances differ). Until session 14, 4.0 %
  // escaped (the floor under the sofa's cushions uncovered; the patches that the seats' planes
  // cut dropping their whole factor whenever the one ray's point fell behind); then 3.0 %;
  // 0.66 % since the columns are kept to what their patch's own rays see land.
  const double escaped = (power.escaped.x / power.emitted.x + power.escaped.y / power.emitted.y +
                          power.escaped.z / power.emitted.z) /
                         3.0;
  EXPECT_LT(escaped, 0.012);
  EXPECT_GT(escaped, -0.01);
  std::printf("escaped %.4f %.4f %.4f of the emitted power\n", power.escaped.x / power.emitted.x,
              power.escaped.y / power.emitted.y, power.escaped.z / power.emitted.z);
}

}  // namespace
}  // namespace radlab
