// The official Cornell data puts the light exactly in the ceiling's plane (y = 0.5488 m), both
// facing down; our asset lowers it 0.1 mm to dodge the coincidence. radiosity must handle
// the exact data: the ceiling under the light covered (covered_elements_test checks which
// elements), no light lost to shadow rays that start inside the coplanar pair, and the
// answer the same as with the lowered light.

#include <cstdio>

#include <gtest/gtest.h>

#include "stress_support.h"

namespace radlab {
namespace {

using testing::Backend;
using testing::solve_scene;

TEST(CoplanarLightStress, AgreesWithTheLoweredLightAndStaysFinite) {
  const Scene lowered = stress::cornell_box();
  Scene exact = lowered;
  const int light = stress::surface_index(exact, "light");
  const int ceiling = stress::surface_index(exact, "ceiling");
  ASSERT_GE(light, 0);
  ASSERT_GE(ceiling, 0);
  for (glm::vec3& p : exact.surfaces[light].positions) p.y = 0.5488f;

  for (Backend backend : {Backend::raycast, Backend::analytic}) {
    const char* name = backend == Backend::raycast ? "raycast" : "analytic";
    const MeshingParams meshing{0.0f, 2};
    const auto a = solve_scene(lowered, meshing, SolverMethod::southwell, backend, 1e-5);
    const auto b = solve_scene(exact, meshing, SolverMethod::southwell, backend, 1e-5);
    ASSERT_TRUE(a.run.converged && b.run.converged) << name;
    EXPECT_EQ(stress::first_non_finite(b.state.radiosity), -1) << name;
    std::size_t covered_a = 0, covered_b = 0;
    for (std::size_t i = 0; i < a.mesh.elements.size(); ++i) {
      const bool on_ceiling = a.mesh.elements[i].surface == ceiling;
      covered_a += on_ceiling && a.mesh.elements[i].covered;
      covered_b += on_ceiling && b.mesh.elements[i].covered;
      EXPECT_FALSE(b.mesh.elements[i].surface == light && b.mesh.elements[i].covered);
    }
    EXPECT_GT(covered_b, 0u) << name;
    EXPECT_EQ(covered_b, covered_a) << name;
    // Everything the light emits is shot into the room in both: the same emitted power.
    EXPECT_NEAR(stress::sum(b.power.emitted) / stress::sum(a.power.emitted), 1.0, 1e-6);
    double worst = 0.0;
    for (std::size_t k = 0; k < a.surfaces.size(); ++k) {
      for (int c = 0; c < 3; ++c) {
        const double ra = a.surfaces[k].radiosity[c], rb = b.surfaces[k].radiosity[c];
        const double d = std::fabs(rb - ra) / ra;
        worst = std::max(worst, d);
        // 0.1 mm in a 0.55 m room moves the form factors to the light by ~2e-4 (analytic).
        // With shadow rays, the ceiling patches that the light partly covers still shoot from
        // their whole polygon: with the light 0.1 mm below, the rays from the covered part
        // hit the light's back and that light is lost; with the light in the plane they start
        // level with it and pass. That (the lowered asset loses ~1 % of the ceiling's light)
        // is the difference here.
        const double allowed = backend == Backend::raycast ? 1.5e-2 : 2e-3;
        EXPECT_LT(d, allowed) << name << " " << a.surfaces[k].name << " channel " << c;
      }
    }
    std::printf(
        "[coplanar light %s] %zu ceiling elements covered; max surface difference from "
        "the lowered light %.2e; escaped %.4f of the emitted power (lowered: %.4f)\n",
        name, covered_b, worst, stress::sum(b.power.escaped) / stress::sum(b.power.emitted),
        stress::sum(a.power.escaped) / stress::sum(a.power.emitted));
  }
}

}  // namespace
}  // namespace radlab
