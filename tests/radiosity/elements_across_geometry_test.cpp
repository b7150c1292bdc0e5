// Elements that other geometry cuts (contact lines), found by rays along their edges, and
// split so that each side of the cut gets elements of its own.

#include "radiosity/meshing/elements_across_geometry.h"

#include <cmath>

#include <gtest/gtest.h>

#include "radiosity/meshing/covered_elements.h"
#include "radiosity_test_scenes.h"
#include "raytrace/embree_ray_queries.h"

namespace radlab {
namespace {

bool cut_by_the_partition(const Scene& scene, const Element& e, float width) {
  const std::string& surface = scene.surfaces[e.surface].name;
  const bool meets =
      surface == "floor" || surface == "ceiling" || surface == "z0" || surface == "z1";
  // The partition spans x = 0.26 … 0.28; an element of this width centred at c straddles it.
  return meets && e.center.x - 0.5f * width < 0.26f && e.center.x + 0.5f * width > 0.26f;
}

// The scene's mesh (covered elements marked), its ray queries, and the elements other
// geometry cuts.
struct Crossed {
  RadiosityMesh mesh;
  std::unique_ptr<RayQueries> rays;
  std::vector<bool> crossed;
};
Crossed crossed_mesh(const Scene& scene, const MeshingParams& params) {
  Crossed c;
  c.mesh = build_radiosity_mesh(scene, params);
  c.rays = build_embree_ray_queries(scene);
  mark_covered_elements(&c.mesh, *c.rays, scene_bounds(scene).radius());
  c.crossed = elements_across_geometry(c.mesh, *c.rays);
  return c;
}

TEST(ElementsAcrossGeometry, AreThoseAWallCuts) {
  const Scene scene = testing::partitioned_box();
  const Crossed c = crossed_mesh(scene, {0.25f, 1});
  const RadiosityMesh& mesh = c.mesh;
  const std::vector<bool>& crossed = c.crossed;
  ASSERT_EQ(crossed.size(), mesh.elements.size());
  int room_elements = 0, found = 0;
  for (std::size_t k = 0; k < crossed.size(); ++k) {
    const Element& e = mesh.elements[k];
    if (scene.surfaces[e.surface].name == "partition") continue;
    ++room_elements;
    EXPECT_EQ(crossed[k], cut_by_the_partition(scene, e, 0.25f))
        << scene.surfaces[e.surface].name << " element at " << e.center.x << ", " << e.center.y
        << ", " << e.center.z;
    found += crossed[k] ? 1 : 0;
  }
  EXPECT_EQ(room_elements, 6 * 16);
  EXPECT_EQ(found, 4 * 4);  // a row of 4 on each of the four surfaces the partition meets
}

// The scene's mesh (covered elements marked), and the same split across geometry.
struct Split {
  RadiosityMesh mesh, fine;
  std::unique_ptr<RayQueries> rays;
  std::size_t split = 0;
};
Split split_mesh(const Scene& scene, const MeshingParams& params) {
  Split s;
  s.mesh = build_radiosity_mesh(scene, params);
  s.rays = build_embree_ray_queries(scene);
  const float radius = scene_bounds(scene).radius();
  mark_covered_elements(&s.mesh, *s.rays, radius);
  s.fine = split_across_geometry(s.mesh, *s.rays, radius, &s.split);
  return s;
}

TEST(ElementsAcrossGeometry, SplittingThemAcrossTheWallLeavesNoneThatStraddles) {
  const Scene scene = testing::partitioned_box();
  const Split s = split_mesh(scene, {0.25f, 1});
  const RadiosityMesh& mesh = s.mesh;
  const RadiosityMesh& fine = s.fine;
  const RayQueries* rays = s.rays.get();
  EXPECT_EQ(s.split, 16u);
  // Each cut along the partition's two faces (radiosity/meshing/contact_cuts.h) into three.
  EXPECT_EQ(fine.elements.size(), mesh.elements.size() + 2 * 16);
  double area = 0.0, fine_area = 0.0;
  for (const Element& e : mesh.elements) area += e.area;
  for (const Element& e : fine.elements) fine_area += e.area;
  EXPECT_NEAR(fine_area, area, 1e-5 * area);
  // No element straddles it any more, and the pieces inside it are covered.
  const std::vector<bool> crossed = elements_across_geometry(fine, *rays);
  int covered_inside = 0;
  for (std::size_t k = 0; k < crossed.size(); ++k) {
    const Element& e = fine.elements[k];
    if (scene.surfaces[e.surface].name == "partition") continue;
    EXPECT_FALSE(crossed[k]) << e.center.x;
    if (e.center.x > 0.26f && e.center.x < 0.28f) {
      EXPECT_TRUE(e.covered) << scene.surfaces[e.surface].name << " " << e.center.z;
      covered_inside += 1;
    }
  }
  EXPECT_EQ(covered_inside, 16);
}

// A patch the cuts part into two sides (the partition's: 0.26 … 0.28 inside the patches over
// x = 0 … 0.5) shoots from each of its elements; one a box on the floor cuts keeps one side
// around the box, and shoots whole.
TEST(ElementsAcrossGeometry, OnlyPatchesTheCutsPartShootFromEachElement) {
  const Scene boxed =
      testing::lit_box_holding("block", glm::vec3(0.2f, 0, 0.2f), glm::vec3(0.3f, 0.1f, 0.3f));
  for (const bool partition : {true, false}) {
    const Split s = split_mesh(partition ? testing::partitioned_box() : boxed, {0.5f, 2});
    const RadiosityMesh& mesh = s.mesh;
    const RadiosityMesh& fine = s.fine;
    EXPECT_GT(s.split, 0u);
    if (partition)
      EXPECT_GT(fine.patches.size(), mesh.patches.size());
    else
      EXPECT_EQ(fine.patches.size(), mesh.patches.size());
  }
}

TEST(ElementsAcrossGeometry, TheirPatchesMayShootFromEachElement) {
  // Patches of 0.5 m, 2 × 2 elements: those of the floor, ceiling and walls z = 0 and 1 that
  // span x = 0 … 0.5 straddle the partition (2 each: 8), and become 4 patches each.
  const Crossed c = crossed_mesh(testing::partitioned_box(), {0.5f, 2});
  const RadiosityMesh& mesh = c.mesh;
  const RadiosityMesh by_element = shoot_crossed_patches_by_element(mesh, c.crossed);
  EXPECT_EQ(by_element.patches.size(), mesh.patches.size() + 8 * 3);
  ASSERT_EQ(by_element.elements.size(), mesh.elements.size());
  double area = 0.0, patch_area = 0.0;
  for (const Patch& p : mesh.patches) area += p.area;
  for (const Patch& p : by_element.patches) patch_area += p.area;
  EXPECT_NEAR(patch_area, area, 1e-5 * area);
  for (std::size_t k = 0; k < mesh.elements.size(); ++k) {
    const Element& e = by_element.elements[k];
    EXPECT_EQ(e.center, mesh.elements[k].center);  // the elements keep their order
    const Patch& p = by_element.patches[e.patch];
    ASSERT_GE(k, p.first_element);
    ASSERT_LT(k, p.first_element + p.element_count);
    if (p.element_count == 1) {
      // Its own polygon shoots.
      EXPECT_EQ(p.corner_count, e.vertex_count);
      EXPECT_FLOAT_EQ(p.area, e.area);
      for (int c = 0; c < e.vertex_count; ++c)
        EXPECT_EQ(p.corners[c], by_element.positions[e.vertices[c]]);
    } else {
      EXPECT_EQ(p.element_count, 4u);  // a patch the partition does not cut stays whole
    }
  }
}

}  // namespace
}  // namespace radlab
