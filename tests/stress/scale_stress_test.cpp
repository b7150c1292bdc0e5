// The Cornell box at 1e-4 and 1e4 times its size. The radiosity equation is scale-free (form
// factors are ratios of areas), so every surface must show the same radiosity; what can break
// is an absolute epsilon somewhere (ray offsets, contact distances, welding, clipping), which
// the covered-element count and the per-surface values would show.

#include <cstdio>

#include <gtest/gtest.h>

#include "stress_support.h"

namespace radlab {
namespace {

using testing::Backend;
using testing::solve_scene;

struct Case {
  Backend backend;
  const char* name;
  MeshingParams meshing;  // patch size 0: a fifth of the scene's radius, so the same mesh
  double tolerance;
};

TEST(ScaleStress, CornellBoxRadiosityIsTheSameAt1em4And1e4) {
  const Case cases[] = {{Backend::analytic, "analytic", {0.0f, 2}, 1e-6},
                        {Backend::raycast, "raycast", {0.0f, 1}, 1e-5}};
  for (const Case& c : cases) {
    const Scene base = stress::cornell_box();
    const auto reference =
        solve_scene(base, c.meshing, SolverMethod::southwell, c.backend, c.tolerance);
    ASSERT_TRUE(reference.run.converged);
    std::size_t covered = 0;
    for (const Element& e : reference.mesh.elements) covered += e.covered;
    ASSERT_GT(covered, 0u);
    for (float factor : {1e-4f, 1e4f}) {
      Scene scene = base;
      stress::scale_scene(&scene, factor);
      const auto s = solve_scene(scene, c.meshing, SolverMethod::southwell, c.backend, c.tolerance);
      ASSERT_TRUE(s.run.converged);
      ASSERT_EQ(s.mesh.elements.size(), reference.mesh.elements.size());
      // The same elements covered: the light 0.1 mm under the ceiling is 1e-8 m under it at
      // 1e-4, and the floor under the blocks.
      for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
        ASSERT_EQ(s.mesh.elements[i].covered, reference.mesh.elements[i].covered)
            << c.name << " ×" << factor << " element " << i;
      }
      double worst = 0.0;
      for (std::size_t k = 0; k < s.surfaces.size(); ++k) {
        for (int ch = 0; ch < 3; ++ch) {
          const double r = reference.surfaces[k].radiosity[ch];
          const double d = std::fabs(s.surfaces[k].radiosity[ch] - r) / r;
          worst = std::max(worst, d);
          // Float positions round differently at each scale (1e-4 is not a power of two),
          // which moves form factors by ~1e-7 and can reorder near-tied shots; the remaining
          // unshot light (the tolerance) bounds how far two shot orders can disagree.
          EXPECT_LT(d, 1e-4) << c.name << " ×" << factor << " " << s.surfaces[k].name;
        }
      }
      std::printf(
          "[scale %s ×%g] %zu elements, %zu covered, %d shots (×1: %d), max surface "
          "difference %.2e\n",
          c.name, factor, s.mesh.elements.size(), covered, s.run.iterations,
          reference.run.iterations, worst);
    }
  }
}

}  // namespace
}  // namespace radlab
