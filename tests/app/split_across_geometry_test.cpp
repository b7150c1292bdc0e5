// --split-across-geometry through the pipeline: the elements a wall cuts are split before the
// solve, and the solve on the finer mesh keeps the physics (energy balance, no element
// brighter than E + ρ·(its irradiance bound)) with the dark room dark.

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "app/pipeline/radiosity_pipeline.h"
#include "radiosity/physical_bound.h"
#include "radiosity/radiosity_result.h"
#include "radiosity/radiosity_test_scenes.h"

namespace radlab {
namespace {

RadiosityOutcome solve_partitioned_box(bool split, float patch = 0.25f, int elements = 1,
                                       bool by_element = false,
                                       const Scene& scene = testing::partitioned_box()) {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.meshing.patch_size = patch;
  options.meshing.elements_per_patch = elements;
  options.crossed_patches_by_element = by_element;
  options.stop.tolerance = 1e-4;
  options.ambient = false;
  options.split_across_geometry = split;
  return solve_radiosity(scene, options, std::chrono::steady_clock::now());
}

TEST(SplitAcrossGeometry, SplitsTheCutElementsAndKeepsThePhysics) {
  const RadiosityOutcome whole = solve_partitioned_box(false);
  const RadiosityOutcome split = solve_partitioned_box(true);
  // testing::partitioned_box's 16 cut elements, each cut along the partition's two faces into
  // three (radiosity/meshing/contact_cuts.h).
  EXPECT_EQ(split.mesh.elements.size(), whole.mesh.elements.size() + 2 * 16);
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

// testing::partitioned_box with its partition at x = x0 … x0 + 0.02.
Scene partition_at(float x0) {
  return testing::lit_box_holding("partition", glm::vec3(x0, 0, 0), glm::vec3(x0 + 0.02f, 1, 1));
}

// The partition at x = 0.46 … 0.48 shuts the dark room (x > 0.48) off from the light: its
// vertices, those along the partition's foot included, show none. Unsplit, the elements over
// x = 0.25 … 0.5 have their centres on the lit side, and their light reaches the dark room's
// vertices they share.
TEST(SplitAcrossGeometry, TheDarkRoomIsDarkAtEveryVertexUpToThePartition) {
  for (const bool split : {false, true}) {
    const RadiosityOutcome o = solve_partitioned_box(split, 0.25f, 1, false, partition_at(0.46f));
    const std::vector<glm::vec3> vertex = vertex_radiosity(o.mesh, o.shown);
    double most = 0.0;
    for (const Element& e : o.mesh.elements) {
      if (e.covered) continue;
      for (int c = 0; c < e.vertex_count; ++c) {
        const std::uint32_t v = e.vertices[c];
        if (o.mesh.positions[v].x >= 0.48f - 1e-5f) most = std::max(most, double(vertex[v].x));
      }
    }
    if (split)
      EXPECT_LT(most, 1e-6);
    else
      EXPECT_GT(most, 1e-3);
    const PowerBalance& p = o.power;
    EXPECT_NEAR(p.absorbed.x + p.escaped.x + p.unshot.x, p.emitted.x, 1e-9 * p.emitted.x);
    testing::expect_physical_bound(o.mesh, o.state, split ? "split" : "whole");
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

TEST(SplitAcrossGeometry, CoarsePatchesItCutsShootFromEachPieceAndCarryNoLightThrough) {
  // Patches of 0.5 m over 2 × 2 elements: the floor's, the ceiling's and two walls' patches
  // over x = 0 … 0.5 hold lit elements and dark ones. Shooting their mean from their whole
  // area sends the lit room's light into the dark room; cut, they shoot from each element,
  // as the cuts part them into two sides (and with crossed_patches_by_element, any patch an
  // element of which other geometry crosses does), and send none.
  const RadiosityOutcome whole = solve_partitioned_box(false, 0.5f, 2, false);
  const RadiosityOutcome cut = solve_partitioned_box(true, 0.5f, 2, false);
  const RadiosityOutcome by_element = solve_partitioned_box(true, 0.5f, 2, true);
  EXPECT_GT(cut.mesh.patches.size(), whole.mesh.patches.size());
  EXPECT_GE(by_element.mesh.patches.size(), cut.mesh.patches.size());
  EXPECT_EQ(by_element.mesh.elements.size(), cut.mesh.elements.size());
  for (const RadiosityOutcome* o : {&whole, &cut, &by_element}) {
    const PowerBalance& p = o->power;
    EXPECT_NEAR(p.absorbed.x + p.escaped.x + p.unshot.x, p.emitted.x, 1e-9 * p.emitted.x);
    testing::expect_physical_bound(o->mesh, o->state, o == &whole ? "whole" : "cut");
  }
  EXPECT_GT(darkest_rooms_most(whole), 1e-3);
  EXPECT_LT(darkest_rooms_most(cut), 1e-6);
  EXPECT_LT(darkest_rooms_most(by_element), 1e-6);
}

}  // namespace
}  // namespace radlab
