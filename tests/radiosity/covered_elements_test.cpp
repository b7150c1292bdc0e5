#include "radiosity/meshing/covered_elements.h"

#include <gtest/gtest.h>

#include "radiosity_test_scenes.h"
#include "raytrace/embree_ray_queries.h"
#include "scene/gltf/gltf_loader.h"

namespace radlab {
namespace {

int surface_index(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    if (scene.surfaces[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

TEST(CoveredElements, CornellCeilingBehindTheLightAndFloorUnderTheBlocks) {
  std::vector<std::string> warnings;
  const Scene scene = load_gltf(RADLAB_ASSETS_DIR "/cornell_box.gltf", &warnings);
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.02f, 1});
  const auto rays = build_embree_ray_queries(scene);
  mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius());

  const int ceiling = surface_index(scene, "ceiling");
  const int floor = surface_index(scene, "floor");
  int ceiling_covered = 0, floor_covered = 0, other_covered = 0;
  for (const Element& e : mesh.elements) {
    // The light spans x ∈ [0.213, 0.343], z ∈ [0.227, 0.332].
    const bool above_light =
        e.center.x > 0.213f && e.center.x < 0.343f && e.center.z > 0.227f && e.center.z < 0.332f;
    if (e.surface == ceiling) {
      EXPECT_EQ(e.covered, above_light) << e.center.x << " " << e.center.z;
      ceiling_covered += e.covered;
    } else if (e.surface == floor) {
      floor_covered += e.covered;
    } else {
      other_covered += e.covered;
    }
  }
  // The light's 0.13 × 0.105 m² in 0.02 m elements, and the blocks' footprints
  // (about 0.166² and 0.166² m²).
  EXPECT_NEAR(ceiling_covered, (0.130 * 0.105) / (0.02 * 0.02), 12);
  EXPECT_NEAR(floor_covered * 0.02 * 0.02, 2 * 0.0276, 0.01);
  EXPECT_EQ(other_covered, 0);
}

TEST(CoveredElements, TheExactCoplanarCornellLightCoversTheCeilingAndNotItself) {
  // The official data: the light lies exactly in the ceiling's plane (y = 0.5488), both
  // facing down. Exactly one of the two may be covered, and it must be the ceiling.
  std::vector<std::string> warnings;
  Scene scene = load_gltf(RADLAB_ASSETS_DIR "/cornell_box.gltf", &warnings);
  const int light = surface_index(scene, "light");
  const int ceiling = surface_index(scene, "ceiling");
  for (glm::vec3& p : scene.surfaces[light].positions) p.y = 0.5488f;
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.02f, 1});
  const auto rays = build_embree_ray_queries(scene);
  mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius());
  int ceiling_covered = 0;
  for (const Element& e : mesh.elements) {
    if (e.surface == light) EXPECT_FALSE(e.covered);
    if (e.surface != ceiling) continue;
    const bool above_light =
        e.center.x > 0.213f && e.center.x < 0.343f && e.center.z > 0.227f && e.center.z < 0.332f;
    EXPECT_EQ(e.covered, above_light) << e.center.x << " " << e.center.z;
    ceiling_covered += e.covered;
  }
  EXPECT_GT(ceiling_covered, 20);
}

TEST(CoveredElements, NothingIsCoveredInsideAnEmptyBox) {
  Scene scene;
  const int m = testing::add_material(&scene, glm::vec3(0.5f));
  testing::add_closed_box(&scene, m, 1.0f);
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.25f, 1});
  const auto rays = build_embree_ray_queries(scene);
  EXPECT_EQ(mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius()), 0u);
}

}  // namespace
}  // namespace radlab
