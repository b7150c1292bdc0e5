// Adaptive meshing: which elements split, the refined mesh's bookkeeping, and no T-vertex
// cracks in what the renderer draws.

#include "radiosity/meshing/adaptive_mesh.h"

#include <gtest/gtest.h>

#include <map>

#include "radiosity/radiosity_result.h"
#include "radiosity_test_scenes.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;

// A 4 × 1 strip of unit patches, one element each.
RadiosityMesh strip() {
  Scene scene;
  add_quad(&scene, "strip", add_material(&scene, glm::vec3(0.5f)), {0, 0, 0}, {4, 0, 0}, {4, 1, 0},
           {0, 1, 0});
  return build_radiosity_mesh(scene, MeshingParams{1.0f, 1});
}

TEST(AdaptiveMesh, SplitsWhereTheRadiosityVariesAndNowhereElse) {
  const RadiosityMesh mesh = strip();
  ASSERT_EQ(mesh.elements.size(), 4u);
  // Flat at 1 on the left half, a step up to 3 in the right half: the elements beside the
  // step see their shared vertices differ from themselves.
  std::vector<glm::dvec3> b(4, glm::dvec3(1.0));
  for (std::size_t i = 0; i < 4; ++i) {
    if (mesh.elements[i].center.x > 2.0f) b[i] = glm::dvec3(3.0);
  }
  const std::vector<bool> split = elements_to_refine(mesh, b, RefinementParams{});
  for (std::size_t i = 0; i < 4; ++i) {
    const float x = mesh.elements[i].center.x;
    EXPECT_EQ(split[i], x > 1.0f && x < 3.0f) << "element at x = " << x;
  }
  // A uniform solution splits nothing.
  const std::vector<bool> none =
      elements_to_refine(mesh, std::vector<glm::dvec3>(4, glm::dvec3(2.0)), RefinementParams{});
  for (bool s : none) EXPECT_FALSE(s);
}

TEST(AdaptiveMesh, RefinedMeshKeepsPatchesAreasAndHangsTheMidpoints) {
  const RadiosityMesh mesh = strip();
  std::vector<bool> split(mesh.elements.size(), false);
  split[1] = true;  // the second unit square
  const RadiosityMesh fine = refine_mesh(mesh, split);
  EXPECT_EQ(fine.elements.size(), mesh.elements.size() + 3);
  ASSERT_EQ(fine.patches.size(), mesh.patches.size());
  for (std::size_t p = 0; p < fine.patches.size(); ++p) {
    const Patch& patch = fine.patches[p];
    float area = 0.0f;
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count;
         ++i) {
      EXPECT_EQ(fine.elements[i].patch, static_cast<int>(p));
      area += fine.elements[i].area;
    }
    EXPECT_NEAR(area, patch.area, 1e-6f);
  }
  // Its unsplit neighbours each get one hanging vertex, on the shared edge.
  int hanging = 0;
  for (const Element& e : fine.elements) {
    for (int v = 0; v < e.vertex_count; ++v) {
      if (e.hanging[v] == Element::kNoVertex) continue;
      ++hanging;
      const glm::vec3 m = fine.positions[e.hanging[v]];
      const glm::vec3 mid = 0.5f * (fine.positions[e.vertices[v]] +
                                    fine.positions[e.vertices[(v + 1) % e.vertex_count]]);
      EXPECT_EQ(m, mid);
    }
  }
  EXPECT_EQ(hanging, 2);
}

TEST(AdaptiveMesh, DisplayMeshHasNoTJunctionAndHangingVerticesFollowTheCoarseEdge) {
  const RadiosityMesh mesh = strip();
  std::vector<bool> split(mesh.elements.size(), false);
  split[1] = split[2] = true;
  const RadiosityMesh fine = refine_mesh(mesh, split);
  std::vector<glm::dvec3> b(fine.elements.size());
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = glm::dvec3(1.0 + fine.elements[i].center.x);
  const DisplayMesh d = radiosity_display_mesh(fine, b);

  // Watertight: every triangle edge is shared by exactly two triangles, except on the
  // strip's outline (a T-junction would leave a long edge used once inside the strip).
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> uses;
  double area = 0.0;
  for (const glm::uvec3& t : d.triangles) {
    const std::uint32_t v[3] = {t.x, t.y, t.z};
    for (int k = 0; k < 3; ++k) ++uses[std::minmax(v[k], v[(k + 1) % 3])];
    area += 0.5 * glm::length(glm::cross(d.positions[t.y] - d.positions[t.x],
                                         d.positions[t.z] - d.positions[t.x]));
  }
  EXPECT_NEAR(area, 4.0, 1e-5) << "the triangles tile the strip";
  for (const auto& [edge, count] : uses) {
    const glm::vec3 a = d.positions[edge.first], c = d.positions[edge.second];
    const bool outline = (a.y == 0.0f && c.y == 0.0f) || (a.y == 1.0f && c.y == 1.0f) ||
                         (a.x == 0.0f && c.x == 0.0f) || (a.x == 4.0f && c.x == 4.0f);
    EXPECT_EQ(count, outline ? 1 : 2)
        << "edge (" << a.x << "," << a.y << ")-(" << c.x << "," << c.y << ")";
  }
  // A hanging vertex shows the mean of its coarse edge's ends.
  for (const Element& e : fine.elements) {
    for (int v = 0; v < e.vertex_count; ++v) {
      if (e.hanging[v] == Element::kNoVertex) continue;
      const glm::vec3 expected =
          0.5f * (d.colors[e.vertices[v]] + d.colors[e.vertices[(v + 1) % e.vertex_count]]);
      EXPECT_NEAR(d.colors[e.hanging[v]].x, expected.x, 1e-6f);
    }
  }
}

}  // namespace
}  // namespace radlab
