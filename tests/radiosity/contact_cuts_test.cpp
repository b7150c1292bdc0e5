// Contact lines cut into the mesh: the elements a partition cuts are cut along its two faces,
// the piece inside it marked, and the neighbours the cut line reaches take its vertices, so
// the mesh stays conforming (no vertex inside another element's edge).

#include "radiosity/meshing/contact_cuts.h"

#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "radiosity/meshing/covered_elements.h"
#include "radiosity/meshing/elements_across_geometry.h"
#include "radiosity_test_scenes.h"
#include "raytrace/embree_ray_queries.h"

namespace radlab {
namespace {

struct Prepared {
  RadiosityMesh mesh;
  std::unique_ptr<RayQueries> rays;
  std::vector<bool> crossed;
};

Prepared prepare(const Scene& scene, float patch) {
  Prepared p;
  p.mesh = build_radiosity_mesh(scene, {patch, 1});
  p.rays = build_embree_ray_queries(scene);
  mark_covered_elements(&p.mesh, *p.rays, scene_bounds(scene).radius());
  p.crossed = elements_across_geometry(p.mesh, *p.rays);
  return p;
}

// Per surface, the elements' total area.
std::map<int, double> surface_areas(const RadiosityMesh& mesh) {
  std::map<int, double> out;
  for (const Element& e : mesh.elements) out[e.surface] += e.area;
  return out;
}

// No vertex of a surface lies inside the edge of one of its elements: what a T-vertex crack
// would be.
void expect_conforming(const RadiosityMesh& mesh) {
  std::map<int, std::vector<std::uint32_t>> vertices;
  for (const Element& e : mesh.elements)
    for (int c = 0; c < e.vertex_count; ++c) vertices[e.surface].push_back(e.vertices[c]);
  for (const Element& e : mesh.elements) {
    for (int c = 0; c < e.vertex_count; ++c) {
      const std::uint32_t a = e.vertices[c], b = e.vertices[(c + 1) % e.vertex_count];
      const glm::vec3 pa = mesh.positions[a], d = mesh.positions[b] - pa;
      for (std::uint32_t v : vertices[e.surface]) {
        if (v == a || v == b) continue;
        const glm::vec3 q = mesh.positions[v] - pa;
        const float t = glm::dot(q, d) / glm::dot(d, d);
        if (!(t > 1e-4f && t < 1.0f - 1e-4f)) continue;
        EXPECT_GT(glm::length(q - t * d), 1e-5f)
            << "vertex " << v << " inside the edge " << a << "-" << b << " of an element at "
            << e.center.x << ", " << e.center.y << ", " << e.center.z;
      }
    }
  }
}

TEST(ContactCuts, CutTheCrossedElementsAlongThePartitionsTwoFaces) {
  // testing::partitioned_box on 0.25 m elements: the partition (x = 0.26 … 0.28) cuts a row of
  // 4 elements on each of the four surfaces it meets, each into three: the lit side's 1 cm,
  // the 2 cm inside it, the dark side's 22 cm.
  const Scene scene = testing::partitioned_box();
  const Prepared p = prepare(scene, 0.25f);
  const ContactCuts cuts = cut_along_contacts(p.mesh, *p.rays, p.crossed);
  EXPECT_EQ(cuts.cut, 16u);
  ASSERT_EQ(cuts.mesh.elements.size(), p.mesh.elements.size() + 2 * 16);
  ASSERT_EQ(cuts.crossed.size(), cuts.mesh.elements.size());
  ASSERT_EQ(cuts.inside.size(), cuts.mesh.elements.size());
  const std::map<int, double> before = surface_areas(p.mesh), after = surface_areas(cuts.mesh);
  for (const auto& [surface, area] : before) EXPECT_NEAR(after.at(surface), area, 1e-6);
  int inside = 0, pieces = 0;
  for (std::size_t k = 0; k < cuts.mesh.elements.size(); ++k) {
    const Element& e = cuts.mesh.elements[k];
    float lo = 2.0f, hi = -2.0f;
    for (int c = 0; c < e.vertex_count; ++c) {
      lo = std::min(lo, cuts.mesh.positions[e.vertices[c]].x);
      hi = std::max(hi, cuts.mesh.positions[e.vertices[c]].x);
    }
    // Nothing straddles a face of the partition.
    for (const float face : {0.26f, 0.28f})
      EXPECT_FALSE(lo < face - 1e-5f && hi > face + 1e-5f) << lo << " … " << hi;
    const bool between = e.center.x > 0.26f && e.center.x < 0.28f;
    EXPECT_EQ(cuts.inside[k], between && cuts.crossed[k]) << e.center.x;
    inside += cuts.inside[k] ? 1 : 0;
    pieces += cuts.crossed[k] ? 1 : 0;
    EXPECT_FALSE(cuts.uncut[k]);
  }
  EXPECT_EQ(inside, 16);
  EXPECT_EQ(pieces, 3 * 16);
  expect_conforming(cuts.mesh);
}

TEST(ContactCuts, NeighboursTheCutLineReachesTakeItsVerticesIntoTheirOutlines) {
  // A partition over z = 0 … 0.6 only: the floor's element at z = 0.5 … 0.75 is cut along the
  // whole of x = 0.26 and 0.28, and its neighbour at z = 0.75 … 1, which the partition does
  // not reach, takes the two new vertices on the edge they share (as triangles).
  const Scene scene =
      testing::lit_box_holding("partition", glm::vec3(0.26f, 0, 0), glm::vec3(0.28f, 1, 0.6f));
  const Prepared p = prepare(scene, 0.25f);
  const ContactCuts cuts = cut_along_contacts(p.mesh, *p.rays, p.crossed);
  EXPECT_GT(cuts.cut, 0u);
  const std::map<int, double> before = surface_areas(p.mesh), after = surface_areas(cuts.mesh);
  for (const auto& [surface, area] : before) EXPECT_NEAR(after.at(surface), area, 1e-6);
  int triangles = 0;
  for (const Element& e : cuts.mesh.elements)
    if (scene.surfaces[e.surface].name == "floor" && e.center.z > 0.75f && e.vertex_count == 3)
      ++triangles;
  EXPECT_GT(triangles, 0);
  expect_conforming(cuts.mesh);
}

TEST(ContactCuts, LeaveAMeshNoGeometryCutsAsItIs) {
  const Scene scene = testing::stacked_shelves();
  const Prepared p = prepare(scene, 0.25f);
  const std::vector<bool> none(p.mesh.elements.size(), false);
  const ContactCuts cuts = cut_along_contacts(p.mesh, *p.rays, none);
  EXPECT_EQ(cuts.cut, 0u);
  ASSERT_EQ(cuts.mesh.elements.size(), p.mesh.elements.size());
  EXPECT_EQ(cuts.mesh.positions.size(), p.mesh.positions.size());
}

}  // namespace
}  // namespace radlab
