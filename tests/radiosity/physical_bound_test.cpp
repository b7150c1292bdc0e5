// The physical bound B ≤ E + ρ · max_emitter_B (+ τ · max_emitter_B on a translucent element)
// on every element, for the CPU back ends
// (analytic and ray-cast), on the Cornell box and on the near- and far-field stress scenes.
// The hemicube's checks, which need OpenGL, are in tests/gl/hemicube_physical_bound_test.cpp.

#include "radiosity/physical_bound.h"

#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "radiosity/radiosity_test_support.h"
#include "radiosity/translucent_test_scenes.h"
#include "scene/gltf/gltf_loader.h"

namespace radlab {
namespace {

using testing::Backend;
using testing::expect_physical_bound;
using testing::solve_scene;

const char* backend_name(Backend b) { return b == Backend::analytic ? "analytic" : "raycast"; }

void check(const Scene& scene, const MeshingParams& meshing, const std::string& what) {
  for (Backend backend : {Backend::analytic, Backend::raycast}) {
    const testing::Solved s = solve_scene(scene, meshing, SolverMethod::southwell, backend, 1e-4);
    const std::string name = what + " (" + backend_name(backend) + ")";
    const testing::PhysicalBound bound = expect_physical_bound(s.mesh, s.state, name);
    std::printf("physical bound: %s: max B / bound %.4f, max irradiance / max emitter B %.4f\n",
                name.c_str(), bound.worst_ratio, bound.worst_irradiance_ratio);
  }
}

TEST(PhysicalBound, HoldsOnTheCornellBox) {
  std::vector<std::string> warnings;
  const Scene scene = load_gltf(RADLAB_ASSETS_DIR "/cornell_box.gltf", &warnings);
  check(scene, MeshingParams{}, "Cornell box");
}

TEST(PhysicalBound, HoldsNearABrightEmitter) {
  check(testing::near_field_scene(), MeshingParams{1.0f, 16}, "near field");
}

TEST(PhysicalBound, HoldsOnTinyElementsFarAway) {
  check(testing::far_field_scene(), MeshingParams{1.0f, 32}, "far field");
}

TEST(PhysicalBound, CatchesAnElementBrighterThanPhysicsAllows) {
  // The check itself: one element given twice what the brightest emitter could send it.
  const testing::Solved s = solve_scene(testing::near_field_scene(), MeshingParams{1.0f, 4},
                                        SolverMethod::southwell, Backend::analytic, 1e-4);
  SolverState state = s.state;
  const testing::PhysicalBound ok = testing::physical_bound(s.mesh, state);
  EXPECT_EQ(ok.violations, 0u);
  EXPECT_LE(ok.worst_ratio, 1.0 + 1e-3);
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    const Element& e = s.mesh.elements[i];
    if (e.covered || s.mesh.emission(e) != glm::vec3(0.0f)) continue;
    state.radiosity[i] = 2.0 * glm::dvec3(s.mesh.reflectance(e)) * ok.max_emitter_b;
    break;
  }
  const testing::PhysicalBound bad = testing::physical_bound(s.mesh, state);
  EXPECT_EQ(bad.violations, 3u);  // all three channels
  EXPECT_NEAR(bad.worst_ratio, 2.0, 1e-9);
}

// A translucent element passes on τ of what its other side receives: the plate's back, lit
// only through it, is far brighter than ρ · max_emitter_B (with ρ = 0.05, τ = 0.9), inside the
// bound with τ; twice the most it could send is caught.
TEST(PhysicalBound, CountsWhatATranslucentElementPassesOn) {
  testing::ThinPlate plate;
  plate.rho = 0.05;
  plate.tau = 0.9;
  const Scene scene = plate.scene();
  const testing::Solved s =
      solve_scene(scene, {0.125f, 2}, SolverMethod::southwell, Backend::raycast, 1e-6);
  SolverState state = s.state;
  const testing::PhysicalBound ok = expect_physical_bound(s.mesh, state, "thin plate");
  double brightest_back = 0.0;
  std::size_t back = 0;
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    const Element& e = s.mesh.elements[i];
    if (e.covered || !s.mesh.patches[e.patch].back) continue;
    if (state.radiosity[i].x > brightest_back) brightest_back = state.radiosity[i].x, back = i;
  }
  EXPECT_GT(brightest_back, 5.0 * plate.rho * ok.max_emitter_b.x) << "a bound of ρ alone fails";
  state.radiosity[back] = 2.0 * (plate.rho + plate.tau) * ok.max_emitter_b;
  const testing::PhysicalBound bad = testing::physical_bound(s.mesh, state);
  EXPECT_EQ(bad.violations, 3u);  // all three channels
  EXPECT_NEAR(bad.worst_ratio, 2.0, 1e-6);
}

}  // namespace
}  // namespace radlab
