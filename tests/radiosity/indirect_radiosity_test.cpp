// The indirect part of a solution (indirect_radiosity), which the ray tracer and the vertex
// gather read where their rays land.
#include <gtest/gtest.h>

#include "radiosity/indirect_radiosity.h"
#include "radiosity_test_scenes.h"
#include "radiosity_test_support.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {
namespace {

TEST(IndirectRadiosity, ACoveredElementTakesItsPatchsIndirectIrradianceTimesItsReflectance) {
  // A closed box lit by its ceiling, a crate on the floor covering some of the floor's
  // elements. The solve lights no covered element; their indirect part is what their patch's
  // uncovered elements receive (area-weighted), times their own ρ, so that a ray landing on the
  // part of one that shows does not read black.
  Scene scene;
  const int grey = testing::add_material(&scene, glm::vec3(0.6f));
  const int lamp = testing::add_material(&scene, glm::vec3(0.6f), glm::vec3(1.0f));
  testing::add_closed_box(&scene, grey, 1.0f, lamp);
  scene.surfaces.push_back(make_box("crate", grey, {0.3f, 0.0f, 0.3f}, {0.62f, 0.3f, 0.62f}));
  const testing::Solved solved = testing::solve_scene(scene, {0.25f, 2}, SolverMethod::southwell,
                                                      testing::Backend::raycast, 1e-4);
  const auto rays = build_embree_ray_queries(scene);
  auto form_factors = make_raycast_form_factors(solved.mesh, *rays, {16, 1.0f});
  const std::vector<glm::dvec3> indirect =
      indirect_radiosity(solved.mesh, solved.state, solved.state.radiosity, *form_factors);
  int checked = 0;
  for (std::size_t i = 0; i < solved.mesh.elements.size(); ++i) {
    const Element& e = solved.mesh.elements[i];
    if (!e.covered) continue;
    const Patch& p = solved.mesh.patches[e.patch];
    glm::dvec3 sum(0.0);
    double area = 0.0;
    for (std::uint32_t k = p.first_element; k < p.first_element + p.element_count; ++k) {
      const Element& m = solved.mesh.elements[k];
      if (m.covered) continue;
      sum += indirect[k] / glm::dvec3(solved.mesh.reflectance(m)) * static_cast<double>(m.area);
      area += m.area;
    }
    if (!(area > 0.0)) continue;  // the scene-wide fallback
    ++checked;
    const double expected = solved.mesh.reflectance(e).x * sum.x / area;
    ASSERT_GT(expected, 0.0);
    EXPECT_NEAR(indirect[i].x, expected, 1e-9 * expected) << i;
  }
  EXPECT_GT(checked, 0);
}

TEST(IndirectRadiosity, TheAmbientTermLightsADarkRoomLessThanALitOne) {
  // testing::partitioned_box: a lit room and a dark one that no light reaches, the solve
  // stopped at 5 % unshot. Cohen et al.'s ambient term is uniform: it lights the dark room's
  // elements as much as the lit room's. Half of it follows the light the solve carried, none
  // of which reached the dark room: there, the indirect part is half the uniform term. Either
  // way the ambient term carries the same power.
  const Scene scene = testing::partitioned_box();
  const testing::Solved solved = testing::solve_scene(scene, {0.25f, 1}, SolverMethod::southwell,
                                                      testing::Backend::raycast, 0.05);
  const RadiosityMesh& mesh = solved.mesh;
  const std::vector<glm::dvec3> shown = shown_radiosity(mesh, solved.state, true);
  const auto rays = build_embree_ray_queries(scene);
  auto form_factors = make_raycast_form_factors(mesh, *rays, {16, 1.0f});
  const std::vector<glm::dvec3> with = indirect_radiosity(mesh, solved.state, shown, *form_factors);
  const std::vector<glm::dvec3> without =
      indirect_radiosity(mesh, solved.state, solved.state.radiosity, *form_factors);
  double ambient_power = 0.0, added_power = 0.0;
  int dark = 0;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (e.covered) continue;
    const double uniform = shown[i].x - solved.state.radiosity[i].x;  // ρ × the ambient term
    ambient_power += uniform * e.area;
    added_power += (with[i].x - without[i].x) * e.area;
    if (e.center.x < 0.5f) continue;
    ++dark;
    ASSERT_EQ(solved.state.radiosity[i].x, 0.0) << "light reached the dark room";
    ASSERT_GT(uniform, 0.0);
    EXPECT_NEAR(with[i].x, 0.5 * uniform, 1e-9 * uniform) << i;
  }
  EXPECT_GT(dark, 0);
  ASSERT_GT(ambient_power, 0.0);
  EXPECT_NEAR(added_power / ambient_power, 1.0, 1e-3);
}

}  // namespace
}  // namespace radlab
