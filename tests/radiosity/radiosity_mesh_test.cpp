#include "radiosity/meshing/radiosity_mesh.h"

#include <numbers>
#include <set>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "radiosity_test_scenes.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;

double element_area(const RadiosityMesh& mesh, int surface) {
  double a = 0.0;
  for (const Element& e : mesh.elements) {
    if (e.surface == surface) a += e.area;
  }
  return a;
}

TEST(RadiosityMesh, QuadsStayQuadsOnASharedGrid) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "square", m, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.25f, 2});
  EXPECT_EQ(mesh.patches.size(), 16u);    // 4 × 4 patches of 0.25
  EXPECT_EQ(mesh.elements.size(), 64u);   // 2 × 2 elements each
  EXPECT_EQ(mesh.positions.size(), 81u);  // a 9 × 9 grid: every interior vertex shared
  for (const Patch& p : mesh.patches) {
    EXPECT_EQ(p.corner_count, 4);
    EXPECT_NEAR(p.area, 0.0625f, 1e-6f);
    EXPECT_EQ(p.element_count, 4u);
    EXPECT_NEAR(p.normal.z, 1.0f, 1e-6f);
    for (std::uint32_t i = p.first_element; i < p.first_element + p.element_count; ++i) {
      EXPECT_EQ(mesh.elements[i].patch, &p - mesh.patches.data());
      // Each element lies inside its patch.
      EXPECT_LE(glm::length(mesh.elements[i].center - p.center), 0.125f * std::sqrt(2.0f));
    }
  }
  EXPECT_NEAR(element_area(mesh, 0), 1.0, 1e-6);
}

TEST(RadiosityMesh, PatchEdgesNeverExceedThePatchSize) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "wall", m, {0, 0, 0}, {2.05f, 0, 0}, {2.05f, 0.3f, 0}, {0, 0.3f, 0});
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 3});
  EXPECT_EQ(mesh.patches.size(), 5u * 1u);
  for (const Patch& p : mesh.patches) {
    for (int c = 0; c < 4; ++c) EXPECT_LE(glm::length(p.corners[(c + 1) % 4] - p.corners[c]), 0.5f);
  }
  EXPECT_EQ(mesh.elements.size(), 5u * 9u);
}

TEST(RadiosityMesh, TrianglesAreSplitAndConserveArea) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  testing::add_disk(&scene, "disk", m, {0, 0, 0}, 1.0f, true, 13);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.3f, 2});
  EXPECT_NEAR(element_area(mesh, 0), std::numbers::pi, 1e-4);
  for (const Element& e : mesh.elements) {
    // Neighbouring fan triangles form convex quads and are merged; the rest stay triangles.
    EXPECT_TRUE(e.vertex_count == 3 || e.vertex_count == 4);
    EXPECT_GT(e.area, 0.0f);
    EXPECT_NEAR(e.normal.z, 1.0f, 1e-5f);
  }
  // The fan's triangles share their spokes: no vertex is duplicated along them.
  std::set<std::tuple<float, float, float>> unique;
  for (const glm::vec3& p : mesh.positions) unique.insert({p.x, p.y, p.z});
  EXPECT_EQ(unique.size(), mesh.positions.size());
}

TEST(RadiosityMesh, CoplanarQuadsOfOneSurfaceShareTheirEdge) {
  // Two quads side by side in one surface (as one glTF primitive): their common edge's
  // vertices are welded, so Gouraud shading is continuous across it.
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  Surface s;
  s.name = "two";
  s.material = m;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {2, 0, 0}, {2, 1, 0}};
  s.normals.assign(6, glm::vec3(0, 0, 1));
  s.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  scene.surfaces.push_back(s);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 1});
  EXPECT_EQ(mesh.elements.size(), 8u);
  EXPECT_EQ(mesh.positions.size(), 5u * 3u);  // a 5 × 3 grid, not 2 × (3 × 3)
}

TEST(RadiosityMesh, CreasesKeepSeparateVertices) {
  // Two faces of a box meeting at 90° within one surface keep their own vertices.
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  Surface s;
  s.name = "corner";
  s.material = m;
  s.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {1, 0, -1}, {1, 1, -1}};
  s.normals.assign(6, glm::vec3(0, 0, 1));
  s.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
  scene.surfaces.push_back(s);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {1.0f, 1});
  EXPECT_EQ(mesh.elements.size(), 2u);
  EXPECT_EQ(mesh.positions.size(), 8u);
}

TEST(RadiosityMesh, EmissionIsExitance) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f), glm::vec3(2.0f, 1.0f, 0.0f));
  add_quad(&scene, "lamp", m, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {});
  EXPECT_FLOAT_EQ(mesh.surface_emission[0].x, 2.0f * std::numbers::pi_v<float>);
  EXPECT_FLOAT_EQ(mesh.surface_reflectance[0].y, 0.5f);
}

}  // namespace
}  // namespace radlab
