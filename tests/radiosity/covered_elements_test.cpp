#include "radiosity/meshing/covered_elements.h"

#include <gtest/gtest.h>

#include "radiosity_test_scenes.h"
#include "raytrace/embree_ray_queries.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/procedural/procedural_scenes.h"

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

// The closed unit box with a sofa's base standing on its floor (a box with no bottom face,
// x, z in [0.3, 0.7], 0.2 high) and a cushion resting exactly on the base's top. A probe from
// the floor under the cushion leaves the base through its top face where the cushion's bottom
// face lies: the nearest hit may be either, and the cushion's is a front face.
Scene base_with_a_cushion() {
  Scene scene;
  const int m = testing::add_material(&scene, glm::vec3(0.5f));
  testing::add_closed_box(&scene, m, 1.0f);
  scene.surfaces.push_back(make_box("base", m, {0.3f, 0.0f, 0.3f}, {0.7f, 0.2f, 0.7f}, false));
  scene.surfaces.push_back(make_box("cushion", m, {0.32f, 0.2f, 0.32f}, {0.68f, 0.3f, 0.68f}));
  return scene;
}

TEST(CoveredElements, TheFloorUnderABoxIsCoveredWhereAnotherRestsOnTheBox) {
  const Scene scene = base_with_a_cushion();
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.05f, 1});
  const auto rays = build_embree_ray_queries(scene);
  mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius());
  const int floor = surface_index(scene, "floor");
  int under = 0, covered = 0;
  for (const Element& e : mesh.elements) {
    if (e.surface != floor) continue;
    const bool inside =
        e.center.x > 0.3f && e.center.x < 0.7f && e.center.z > 0.3f && e.center.z < 0.7f;
    const bool outside =
        e.center.x < 0.3f || e.center.x > 0.7f || e.center.z < 0.3f || e.center.z > 0.7f;
    if (inside) {
      ++under;
      covered += e.covered;
      EXPECT_TRUE(e.covered) << e.center.x << " " << e.center.z;
    } else if (outside) {
      EXPECT_FALSE(e.covered) << e.center.x << " " << e.center.z;
    }
  }
  EXPECT_EQ(under, 64);  // 8 × 8 elements of 0.05 m under the base
  EXPECT_EQ(covered, under);
}

TEST(CoveredElements, NothingIsCoveredInARoomWhoseWallsAreModelledTwiceBackToBack) {
  // Each face of the room twice: facing in, and the same quad again facing out. From inside,
  // every probe meets a front face with a back face coincident, which is also what leaving a
  // box through a face another object rests on looks like; only a clean back face says the
  // element is shut in.
  Scene scene;
  const int m = testing::add_material(&scene, glm::vec3(0.5f));
  testing::add_closed_box(&scene, m, 1.0f);
  const std::size_t faces = scene.surfaces.size();
  for (std::size_t i = 0; i < faces; ++i) {
    Surface back = scene.surfaces[i];
    back.name += "_outside";
    for (glm::uvec3& t : back.triangles) std::swap(t.y, t.z);
    for (glm::vec3& n : back.normals) n = -n;
    scene.surfaces.push_back(back);
  }
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.25f, 1});
  const auto rays = build_embree_ray_queries(scene);
  mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius());
  for (const Element& e : mesh.elements) {
    if (e.surface < static_cast<int>(faces)) {
      EXPECT_FALSE(e.covered) << e.surface;
    }
  }
}

// A plate of 10 × 10 small quads over [0, 0.2]² at z = 0.1, facing +z: at a patch size of 0.2
// and one element a patch, one grouped element of 200 triangles.
Surface fine_plate(int material) {
  Surface s;
  s.name = "plate";
  s.material = material;
  constexpr int kCells = 10;
  for (int j = 0; j <= kCells; ++j) {
    for (int i = 0; i <= kCells; ++i) {
      s.positions.emplace_back(0.2f * i / kCells, 0.2f * j / kCells, 0.1f);
      s.normals.emplace_back(0.0f, 0.0f, 1.0f);
    }
  }
  for (int j = 0; j < kCells; ++j) {
    for (int i = 0; i < kCells; ++i) {
      const unsigned a = j * (kCells + 1) + i, b = a + 1, c = a + kCells + 2, d = a + kCells + 1;
      s.triangles.emplace_back(a, b, c);
      s.triangles.emplace_back(a, c, d);
    }
  }
  return s;
}

// The plate's one element, with a solid box [lo, hi] through it.
Element plate_through_a_box(glm::vec3 lo, glm::vec3 hi) {
  Scene scene;
  const int m = testing::add_material(&scene, glm::vec3(0.5f));
  scene.surfaces.push_back(fine_plate(m));
  scene.surfaces.push_back(make_box("box", m, lo, hi));
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.2f, 1});
  const auto rays = build_embree_ray_queries(scene);
  mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius());
  std::vector<Element> plate;
  for (const Element& e : mesh.elements)
    if (e.surface == 0) plate.push_back(e);
  EXPECT_EQ(plate.size(), 1u);
  EXPECT_TRUE(!plate.empty() && plate.front().is_grouped());
  return plate.empty() ? Element{} : plate.front();
}

TEST(CoveredElements, AGroupedElementIsCoveredWhereMostOfItsAreaIs) {
  // A pillar through the plate's middle holds its central faces, 9 % of its area (a teapot's
  // spout entering its body): the rest sees the sky, so the element is not covered. Probed
  // from its centre face alone, it was.
  EXPECT_FALSE(plate_through_a_box({0.07f, 0.07f, 0.0f}, {0.13f, 0.13f, 0.2f}).covered);
  // A block over 72 % of it, the centre included: covered.
  EXPECT_TRUE(plate_through_a_box({-0.01f, -0.01f, 0.0f}, {0.17f, 0.17f, 0.2f}).covered);
  // Over a corner, 30 % of it: not.
  EXPECT_FALSE(plate_through_a_box({-0.01f, -0.01f, 0.0f}, {0.11f, 0.11f, 0.2f}).covered);
}

}  // namespace
}  // namespace radlab
