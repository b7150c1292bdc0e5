// --split-across-geometry through the pipeline: the elements a wall cuts are split before the
// solve, and the solve on the finer mesh keeps the physics (energy balance, no element
// brighter than E + ρ·(its irradiance bound)) with the dark room dark.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "app/pipeline/radiosity_pipeline.h"
#include "radiosity/physical_bound.h"
#include "radiosity/radiosity_test_scenes.h"

namespace radlab {
namespace {

RadiosityOutcome solve_partitioned_box(bool split, float patch = 0.25f, int elements = 1,
                                       bool by_element = false) {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.meshing.patch_size = patch;
  options.meshing.elements_per_patch = elements;
  options.crossed_patches_by_element = by_element;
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

// The dark room's far part's brightest element (x > 0.4, uncovered).
double darkest_rooms_most(const RadiosityOutcome& o) {
  double most = 0.0;
  for (std::size_t k = 0; k < o.mesh.elements.size(); ++k) {
    const Element& e = o.mesh.elements[k];
    if (e.center.x > 0.4f && !e.covered) most = std::max(most, o.shown[k].x);
  }
  return most;
}

TEST(SplitAcrossGeometry, CoarsePatchesItCutsShootFromEachElementAndCarryNoLightThrough) {
  // Patches of 0.5 m over 2 × 2 elements: the floor's, the ceiling's and two walls' patches
  // over x = 0 … 0.5 hold lit elements and dark ones. Shooting their mean from their whole
  // area sends the lit room's light into the dark room; from each element, none.
  const RadiosityOutcome whole = solve_partitioned_box(true, 0.5f, 2, false);
  const RadiosityOutcome by_element = solve_partitioned_box(true, 0.5f, 2, true);
  EXPECT_GT(by_element.mesh.patches.size(), whole.mesh.patches.size());
  EXPECT_EQ(by_element.mesh.elements.size(), whole.mesh.elements.size());
  for (const RadiosityOutcome* o : {&whole, &by_element}) {
    const PowerBalance& p = o->power;
    EXPECT_NEAR(p.absorbed.x + p.escaped.x + p.unshot.x, p.emitted.x, 1e-9 * p.emitted.x);
    testing::expect_physical_bound(o->mesh, o->state, o == &whole ? "whole" : "by element");
  }
  EXPECT_GT(darkest_rooms_most(whole), 1e-3);
  EXPECT_LT(darkest_rooms_most(by_element), 1e-6);
}

}  // namespace
}  // namespace radlab
