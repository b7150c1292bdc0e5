// time_budget's chooser looks at the scene: what it picks for a scene of a few large polygons
// and for a model of thousands of small triangles at the same budget.

#include <string>

#include <gtest/gtest.h>

#include "app/pipeline/time_budget.h"
#include "scene/scene_loader.h"

namespace radlab {
namespace {

std::string choice_for(const std::string& asset, double seconds, RadiosityOptions* radiosity) {
  const Scene scene = load_scene(std::string(RADLAB_ASSETS_DIR) + "/" + asset, nullptr);
  TraceParams trace;
  return choose_for_time_limit(scene, RenderMode::radiosity, seconds, radiosity, &trace);
}

// Between S = 1.2 and 2.5 the Cornell box (32 triangles) converges at 4x4 elements and wins
// there (2.26 % at S = 1.6 against 2.75 % with 6x6); the teapot box (6 332) wants 6x6 (1.98 %
// against 5.0 %). Below and above that range both get the same rows.
TEST(TimeBudget, GivesAFewLargePolygonsCoarserElementsThanAModel) {
  RadiosityOptions cornell, teapot;
  EXPECT_EQ(choice_for("cornell_box.gltf", 1.6, &cornell).rfind("4x4 elements, 4 shadow rays", 0),
            0u);
  EXPECT_EQ(cornell.meshing.elements_per_patch, 4);
  EXPECT_EQ(cornell.shadow_rays, 4);
  EXPECT_EQ(choice_for("teapot_box.glb", 1.6, &teapot).rfind("6x6 elements, 4 shadow rays", 0), 0u);
  EXPECT_EQ(teapot.meshing.elements_per_patch, 6);
  for (double seconds : {1.0, 3.0}) {
    RadiosityOptions a, b;
    choice_for("cornell_box.gltf", seconds, &a);
    choice_for("teapot_box.glb", seconds, &b);
    EXPECT_EQ(a.meshing.elements_per_patch, b.meshing.elements_per_patch) << seconds;
    EXPECT_EQ(a.shadow_rays, b.shadow_rays) << seconds;
  }
}

}  // namespace
}  // namespace radlab
