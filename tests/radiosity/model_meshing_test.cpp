// Meshing that follows the model: small triangles are never cut, and gather into patches and
// elements of about the patch and element sizes, so counts follow the scene's area.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "radiosity/display_normals.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/radiosity_result.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {
namespace {

int surface_named(const Scene& scene, const std::string& name) {
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    if (scene.surfaces[s].name == name) return static_cast<int>(s);
  }
  ADD_FAILURE() << "no surface " << name;
  return 0;
}

struct Counts {
  std::size_t patches = 0, elements = 0, grouped = 0;
};

Counts counts_on(const RadiosityMesh& mesh, int surface) {
  Counts c;
  for (const Patch& p : mesh.patches) c.patches += p.surface == surface;
  for (const Element& e : mesh.elements) {
    c.elements += e.surface == surface;
    c.grouped += e.surface == surface && e.is_grouped();
  }
  return c;
}

TEST(ModelMeshing, CountsFollowTheAreaNotTheTriangles) {
  const Scene coarse = make_sphere_box(16), fine = make_sphere_box(96);
  const int sc = surface_named(coarse, "sphere"), sf = surface_named(fine, "sphere");
  ASSERT_GT(fine.surfaces[sf].triangles.size(), 30 * coarse.surfaces[sc].triangles.size());
  const Counts c = counts_on(build_radiosity_mesh(coarse, {}), sc);
  const Counts f = counts_on(build_radiosity_mesh(fine, {}), sf);
  EXPECT_GT(f.grouped, 0u);
  // 36 × the triangles; patches and elements about as many as before.
  EXPECT_LE(f.patches, 2 * c.patches);
  EXPECT_LE(f.elements, 2 * c.elements);
  EXPECT_LT(f.elements, fine.surfaces[sf].triangles.size() / 10);
}

TEST(ModelMeshing, EveryTriangleBelongsToExactlyOneElement) {
  const Scene scene = make_sphere_box(64);
  const int sphere = surface_named(scene, "sphere");
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {});
  std::vector<glm::uvec3> triangles;
  double area = 0.0;
  for (const Element& e : mesh.elements) {
    if (e.surface != sphere) continue;
    element_triangles(mesh, e, &triangles);
    area += e.area;
  }
  // Small triangles are never cut: the display draws the model's own triangles, once each.
  EXPECT_EQ(triangles.size(), scene.surfaces[sphere].triangles.size());
  EXPECT_NEAR(area / surface_area(scene.surfaces[sphere]), 1.0, 1e-5);
}

TEST(ModelMeshing, GroupedElementsAreAboutTheElementSize) {
  const Scene scene = make_sphere_box(96);
  const MeshingParams params{0.2f, 2};
  const RadiosityMesh mesh = build_radiosity_mesh(scene, params);
  const float element_size = params.patch_size / params.elements_per_patch;
  std::size_t grouped = 0;
  for (const Element& e : mesh.elements) {
    if (!e.is_grouped()) continue;
    ++grouped;
    // Its triangles' centroids share one element-sized cell; the triangles reach a little out.
    float reach = 0.0f;
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      for (std::uint32_t k : v) reach = std::max(reach, glm::length(mesh.positions[k] - e.center));
    });
    EXPECT_LE(reach, 2.0f * element_size);
    EXPECT_GT(e.area, 0.0f);
    EXPECT_NEAR(glm::length(e.normal), 1.0f, 1e-5f);
  }
  EXPECT_GT(grouped, 0u);
}

// Gouraud values at the model's vertices: constant element values give that constant at every
// vertex, and a linear field is reproduced far better than by plateaus.
TEST(ModelMeshing, GroupedSurfacesShadeSmoothly) {
  const Scene scene = make_sphere_box(96);
  const int sphere = surface_named(scene, "sphere");
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.2f, 2});
  std::vector<glm::dvec3> constant(mesh.elements.size(), glm::dvec3(0.7));
  for (const glm::vec3& v : vertex_radiosity(mesh, constant)) {
    EXPECT_NEAR(v.x, 0.7f, 1e-5f);
  }
  // B = height above the floor, element by element; its slope is 1 per metre.
  std::vector<glm::dvec3> linear(mesh.elements.size());
  for (std::size_t i = 0; i < linear.size(); ++i) linear[i] = glm::dvec3(mesh.elements[i].center.y);
  const std::vector<glm::vec3> shown = vertex_radiosity(mesh, linear);
  double worst = 0.0, plateau = 0.0;
  for (const Element& e : mesh.elements) {
    if (e.surface != sphere || !e.is_grouped()) continue;
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      for (std::uint32_t k : v) {
        worst = std::max(worst, std::abs(double(shown[k].x) - mesh.positions[k].y));
        plateau = std::max(plateau, std::abs(double(e.center.y) - mesh.positions[k].y));
      }
    });
  }
  EXPECT_GT(plateau, 0.0);
  EXPECT_LT(worst, 0.5 * plateau);
}

// The model's normals reach the display mesh: on a UV sphere with radial normals, the normal
// interpolated at any point p of a model triangle is Σ bᵢ vᵢ / R = p − c, normalised: radial.
// A coarse sphere (12 segments) whose triangles are cut into elements has mesh vertices inside
// them, where the facet normals are off by up to about 15°.
TEST(ModelMeshing, DisplayNormalsAreTheModelsInterpolatedNormals) {
  Scene scene = make_sphere_box(12);
  const int sphere = surface_named(scene, "sphere");
  const glm::vec3 centre(0.0f, 0.25f, -0.55f);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.02f, 2});
  DisplayMesh display =
      radiosity_display_mesh(mesh, std::vector<glm::dvec3>(mesh.elements.size(), glm::dvec3(0.0)));
  const std::vector<glm::vec3> facet = display.normals;
  add_model_normals(scene, mesh, &display);
  double worst_facet = 0.0, worst_model = 0.0;
  std::vector<char> on_sphere(mesh.positions.size(), 0);
  for (const Element& e : mesh.elements) {
    if (e.surface != sphere) continue;
    for_each_corner(mesh, e,
                    [&](std::uint32_t k, float, glm::vec3, glm::vec3) { on_sphere[k] = 1; });
  }
  int checked = 0;
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    if (!on_sphere[k]) continue;
    const glm::vec3 radial = glm::normalize(mesh.positions[k] - centre);
    worst_facet = std::max(worst_facet, double(glm::length(facet[k] - radial)));
    worst_model = std::max(worst_model, double(glm::length(display.normals[k] - radial)));
    ++checked;
  }
  EXPECT_GT(checked, 500);
  EXPECT_GT(worst_facet, 0.1);  // what the mesh alone gives: the test can tell them apart
  EXPECT_LT(worst_model, 1e-4);
  // The box's flat walls keep their facet normals (the model's agree with them).
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    if (!on_sphere[k]) EXPECT_LT(glm::length(display.normals[k] - facet[k]), 1e-4) << k;
  }
}

// A file's normals that face away from the triangles they belong to are not trusted.
TEST(ModelMeshing, NormalsFacingAwayKeepTheFacetNormal) {
  Scene scene = make_sphere_box(12);
  const int sphere = surface_named(scene, "sphere");
  for (glm::vec3& n : scene.surfaces[sphere].normals) n = -n;
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.05f, 2});
  DisplayMesh display =
      radiosity_display_mesh(mesh, std::vector<glm::dvec3>(mesh.elements.size(), glm::dvec3(0.0)));
  const std::vector<glm::vec3> facet = display.normals;
  add_model_normals(scene, mesh, &display);
  for (std::size_t k = 0; k < facet.size(); ++k)
    ASSERT_LT(glm::length(display.normals[k] - facet[k]), 1e-4) << k;
}

}  // namespace
}  // namespace radlab
