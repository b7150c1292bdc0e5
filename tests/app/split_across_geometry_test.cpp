// --split-across-geometry through the pipeline: the elements a wall cuts are split before the
// solve, and the solve on the finer mesh keeps the physics (energy balance, no element
// brighter than E + ρ·(its irradiance bound)) with the dark room dark.

#include <gtest/gtest.h>

#include <chrono>

#include "app/pipeline/radiosity_pipeline.h"
#include "radiosity/physical_bound.h"
#include "radiosity/radiosity_test_scenes.h"

namespace radlab {
namespace {

RadiosityOutcome solve_partitioned_box(bool split) {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.meshing.patch_size = 0.25f;
  options.meshing.elements_per_patch = 1;
  options.stop.tolerance = 1e-4;
  options.ambient = false;
  options.split_across_geometry = split;
  return solve_radiosity(testing::partitioned_box(), options, std::chrono::steady_clock::now());
}

TEST(SplitAcrossGeometry, SplitsTheCutElementsAndKeepsThePhysics) {
  const RadiosityOutcome whole = solve_partitioned_box(false);
  const RadiosityOutcome split = solve_partitioned_box(true);
  // testing::partitioned_box's 16 cut elements, each in four.
  EXPECT_EQ(split.mesh.elements.size(), whole.mesh.elements.size() + 3 * 16);
  for (const RadiosityOutcome* o : {&whole, &split}) {
    const PowerBalance& p = o->power;
    EXPECT_NEAR(p.absorbed.x + p.escaped.x + p.unshot.x, p.emitted.x, 1e-9 * p.emitted.x);
    EXPECT_LT(p.unshot.x, 1e-3 * p.emitted.x);
    testing::expect_physical_bound(o->mesh, o->state, o == &split ? "split" : "whole");
  }
  // Nothing reaches the dark room's far part (its elements' samples see no lit surface).
  for (std::size_t k = 0; k < split.mesh.elements.size(); ++k) {
    const Element& e = split.mesh.elements[k];
    if (e.center.x > 0.4f && !e.covered) {
      EXPECT_LT(split.shown[k].x, 1e-6) << e.center.x;
    }
  }
}

}  // namespace
}  // namespace radlab
