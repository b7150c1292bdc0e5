// A closed room lets no light out: whatever the solve shoots must arrive somewhere. The
// furnished room is closed, and full of what real models hold: boxes standing open-bottomed on
// the floor with others resting on them (a sofa's base and its cushions), books pressed
// together, chairs whose seats the walls' patches cross. Its light must stay in the room at
// the ray-cast back end's cheapest setting, one shadow ray a form factor, which
// `render --time-limit` uses below 4 s.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/meshing/elements_across_geometry.h"
#include "radiosity/solvers/solve_run.h"
#include "radiosity_test_support.h"
#include "raytrace/embree_ray_queries.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {
namespace {

// The furnished room as render --time-limit meshes it: covered elements marked, and the
// elements that other geometry cuts split.
RadiosityMesh furnished_room_mesh(const Scene& scene, const RayQueries& rays, float radius) {
  RadiosityMesh mesh = build_radiosity_mesh(scene, {default_patch_size(scene), 2});
  mark_covered_elements(&mesh, rays, radius);
  std::size_t split = 0;
  mesh = split_across_geometry(mesh, rays, radius, &split);
  EXPECT_GT(split, 0u);
  return mesh;
}

TEST(ClosedRoomEnergy, OneShadowRayLosesLittleOfTheFurnishedRoomsLight) {
  const Scene scene = make_furnished_room(1);
  const float radius = scene_bounds(scene).radius();
  const auto rays = build_embree_ray_queries(scene);
  const RadiosityMesh mesh = furnished_room_mesh(scene, *rays, radius);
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

TEST(ClosedRoomEnergy, TheLightsColumnsDeliverAllOfTheirLight) {
  // The furnished room is closed: no light leaves, so every column should deliver all of its
  // patch's light. At one shadow ray a pair, as sampled, the covered elements' visible rims
  // (books pressed together, the floor along the sofa's foot) and the elements whose centres
  // lie under an object drop some. Where objects touch, the probe's rays land on faces the
  // columns cannot light (covered ones), and those patches keep their loss.
  const Scene scene = make_furnished_room(1);
  const float radius = scene_bounds(scene).radius();
  const auto rays = build_embree_ray_queries(scene);
  // Split as render --time-limit meshes it: an element half under the sofa sends half of its
  // probe's rays from inside it, which count as lost.
  const RadiosityMesh mesh = furnished_room_mesh(scene, *rays, radius);
  auto conserving = make_raycast_form_factors(mesh, *rays, {1, radius});
  auto sampled = make_raycast_form_factors(mesh, *rays, {1, radius, false});
  // The lights' patches, which shoot the most: all of their light, where as sampled they
  // lost 1-3 %. No patch delivers more than all (as sampled, split elements beside a patch
  // summed to up to 4 times that).
  double kept = 0.0, as_sampled = 0.0, lights = 0.0;
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    const double share = testing::delivered_share(mesh, *conserving, static_cast<int>(p));
    EXPECT_LE(share, 1.0 + 1e-4) << p;
    if (scene.surfaces[mesh.patches[p].surface].name.rfind("light", 0) != 0) continue;
    const double a = mesh.patches[p].area;
    lights += a;
    kept += a * share;
    as_sampled += a * testing::delivered_share(mesh, *sampled, static_cast<int>(p));
  }
  ASSERT_GT(lights, 0.0);
  EXPECT_NEAR(kept / lights, 1.0, 1e-3);
  EXPECT_LT(as_sampled / lights, 0.99) << "the lights no longer lose light as sampled";
  std::printf("the lights deliver %.4f as sampled, %.4f kept\n", as_sampled / lights,
              kept / lights);
}

}  // namespace
}  // namespace radlab
