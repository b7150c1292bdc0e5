// Gauss–Seidel a patch's row a step (the lecture figures' count) and the display mesh's edge
// overlays.

#include "radiosity/solvers/patch_gauss_seidel.h"

#include <gtest/gtest.h>

#include "radiosity/radiosity_result.h"
#include "radiosity_test_scenes.h"
#include "radiosity_test_support.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;

// Two facing unit squares a distance 1 apart, one emitting, both reflecting.
Scene facing_squares() {
  Scene scene;
  const int light = add_material(&scene, glm::vec3(0.5f), glm::vec3(1.0f));
  const int grey = add_material(&scene, glm::vec3(0.8f));
  add_quad(&scene, "bottom", light, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "top", grey, {0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1});
  return scene;
}

TEST(PatchGaussSeidel, OneStepSolvesOnePatchRowAndManySweepsMatchTheSweepingSolver) {
  const Scene scene = facing_squares();
  const MeshingParams meshing{0.5f, 2};
  RadiosityMesh mesh = build_radiosity_mesh(scene, meshing);
  ASSERT_EQ(mesh.patches.size(), 8u);
  auto ff = make_analytic_form_factors(mesh);
  auto rows = make_patch_gauss_seidel(mesh, *ff);
  const std::vector<glm::dvec3> initial = rows->state().radiosity;

  rows->step();
  EXPECT_EQ(rows->state().iterations, 1);
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    if (mesh.elements[i].patch == 0) continue;
    EXPECT_EQ(rows->state().radiosity[i], initial[i]) << "only patch 0's row is solved";
  }
  // Patch 0 is on the emitting square, which sees the unlit top: nothing to gather yet.
  // Its elements keep B = E, and the first row of the top (patch 4) gathers light.
  for (int k = 1; k < 5; ++k) rows->step();
  const Patch& top = mesh.patches[4];
  EXPECT_GT(rows->state().radiosity[top.first_element].x, 0.0);

  for (int sweep = 0; sweep < 60; ++sweep) {
    for (std::size_t p = 0; p < mesh.patches.size(); ++p) rows->step();
  }
  const testing::Solved reference =
      testing::solve_scene(scene, meshing, SolverMethod::gauss_seidel, testing::Backend::analytic);
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(rows->state().radiosity[i][c], reference.state.radiosity[i][c], 1e-6);
    }
  }
}

TEST(DisplayEdges, ElementEdgesOnceAndPatchEdgesOnPatchBordersOnly) {
  Scene scene;
  add_quad(&scene, "square", add_material(&scene, glm::vec3(0.5f)), {0, 0, 0}, {2, 0, 0}, {2, 1, 0},
           {0, 1, 0});
  // Two patches of 1 × 1, each split into 2 × 2 elements: a 4 × 2 grid of elements.
  const RadiosityMesh mesh = build_radiosity_mesh(scene, MeshingParams{1.0f, 2});
  ASSERT_EQ(mesh.patches.size(), 2u);
  ASSERT_EQ(mesh.elements.size(), 8u);
  const DisplayMesh d = radiosity_display_mesh(mesh, std::vector<glm::dvec3>(mesh.elements.size()));
  // A 4 × 2 grid has 4·3 horizontal and 5·2 vertical edges.
  EXPECT_EQ(d.element_edges.size(), 22u);
  // The outline (2·4 + 2·2 = 12 element edges) plus the 2 edges between the patches.
  EXPECT_EQ(d.patch_edges.size(), 14u);
  for (const glm::uvec2& e : d.element_edges) {
    EXPECT_LT(e.x, d.positions.size());
    EXPECT_LT(e.y, d.positions.size());
  }
}

}  // namespace
}  // namespace radlab
