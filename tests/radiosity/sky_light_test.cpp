// The sky and the sun as radiosity sources (radiosity/lights/sky_light.h), against closed forms: a
// floor under the open sky, an open-topped box through its opening (Howell's view factors),
// the sun's cosine and a wall's shadow; every solver bounces them and balances its energy.

#include "radiosity/lights/sky_light.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/trigonometric.hpp>

#include "howell_view_factors.h"
#include "physical_bound.h"
#include "radiosity_test_scenes.h"
#include "sky_scenes.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;
using testing::add_sky_floor;
using testing::mean_direct;
using testing::open_box;
using testing::solve_under_sky;

Sky uniform_sky(float radiance) {
  Sky sky;
  sky.model = SkyModel::uniform;
  sky.zenith_radiance = radiance;
  return sky;
}

// A floor alone: every element sees all of the sky, E = π L exactly (and the overcast sky's
// (7/9) π L_z); B = ρ E, nothing to bounce.
TEST(SkyLight, AnOpenFloorReceivesPiLAndTheOvercastSevenNinths) {
  for (SkyModel model : {SkyModel::uniform, SkyModel::overcast}) {
    Scene scene;
    add_sky_floor(&scene, add_material(&scene, glm::vec3(0.5f)));
    scene.sky.model = model;
    scene.sky.zenith_radiance = 2.0f;
    const double expected =
        model == SkyModel::uniform ? std::numbers::pi * 2.0 : 7.0 / 9.0 * std::numbers::pi * 2.0;
    const auto s = solve_under_sky(scene, {0.25f, 2}, SolverMethod::southwell, false, 16);
    for (std::size_t i = 0; i < s.mesh.elements.size(); ++i)
      ASSERT_NEAR(s.state.direct_irradiance[i].x / expected, 1.0, 1e-6) << i;
    EXPECT_NEAR(s.surfaces[0].radiosity.x / (0.5 * expected), 1.0, 1e-6);
    EXPECT_NEAR(s.state.sky_power.x / expected, 1.0, 1e-6);  // the unit floor's area is 1
  }
}

// An open-topped box with black walls (no bounces): the floor's mean irradiance is π L times
// its view factor to the opening, a directly opposed square (Howell C-11), and a wall's is
// π L times its factor to the opening, a perpendicular rectangle sharing an edge (C-14).
TEST(SkyLight, AnOpenBoxSeesTheSkyThroughItsOpening) {
  const float h = 0.5f;
  Scene scene = open_box(h, glm::vec3(0.5f), glm::vec3(0.0f));
  scene.sky = uniform_sky(1.0f);
  const auto s = solve_under_sky(scene, {0.1f, 2}, SolverMethod::southwell, true, 256);
  const double floor_f = testing::parallel_rectangles(1.0, 1.0, h);
  const double wall_f = testing::perpendicular_rectangles(1.0, h, 1.0);
  const double floor_e = mean_direct(s, 0), wall_e = mean_direct(s, 1);
  std::printf("floor E %.5f (exact %.5f), wall E %.5f (exact %.5f)\n", floor_e,
              std::numbers::pi * floor_f, wall_e, std::numbers::pi * wall_f);
  EXPECT_NEAR(floor_e / (std::numbers::pi * floor_f), 1.0, 0.01);
  EXPECT_NEAR(wall_e / (std::numbers::pi * wall_f), 1.0, 0.01);
  EXPECT_NEAR(s.surfaces[0].radiosity.x / (0.5 * std::numbers::pi * floor_f), 1.0,
              0.01);  // black walls
  EXPECT_EQ(s.surfaces[1].radiosity.x, 0.0);
  // What the sky delivers, and nothing more, is what the scene has to account for.
  EXPECT_NEAR(s.power.emitted.x, s.state.sky_power.x, 1e-12);
}

// The sun: E cos θ on open planes; in the open box with the sun low in the +X direction, the
// wall at x = 1 shades the floor's half x > 1 − h / tan(elevation).
TEST(SkyLight, TheSunGivesItsIrradianceTimesTheCosineAndCastsShadows) {
  Scene plane;
  add_sky_floor(&plane, add_material(&plane, glm::vec3(0.5f)));
  plane.sky.sun = Sun{true, 20.0f, 30.0f, 2.0f};
  const auto open = solve_under_sky(plane, {0.5f, 2}, SolverMethod::southwell, false);
  for (std::size_t i = 0; i < open.mesh.elements.size(); ++i)
    ASSERT_NEAR(open.state.direct_irradiance[i].x, 2.0 * 0.5, 1e-6);  // cos 60° = sin 30°

  Scene box = open_box(0.5f, glm::vec3(0.5f), glm::vec3(0.0f));
  box.sky.sun = Sun{true, 90.0f, 45.0f, 1.0f};  // towards +X
  const auto s = solve_under_sky(box, {0.1f, 2}, SolverMethod::southwell, true);
  const double cos_theta = std::sin(glm::radians(45.0));
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    const Element& e = s.mesh.elements[i];
    if (e.surface != 0) continue;
    ASSERT_NEAR(s.state.direct_irradiance[i].x, e.center.x < 0.5f ? cos_theta : 0.0, 1e-6)
        << e.center.x;
  }
  EXPECT_NEAR(mean_direct(s, 0), 0.5 * cos_theta, 1e-6);
  // The wall at x = 0 faces the sun fully lit: cos 45°; the one at x = 1 faces away.
  EXPECT_NEAR(mean_direct(s, 1), std::cos(glm::radians(45.0)), 1e-6);
  EXPECT_EQ(mean_direct(s, 2), 0.0);
}

// Every solver bounces the sky and sun, balances its energy (absorbed + escaped + unshot =
// emitted, the emitted power being what the sky and sun deliver) and keeps under the
// physical bound; the solvers of one system agree.
TEST(SkyLight, EverySolverBouncesTheSkyAndBalancesItsEnergy) {
  Scene scene = open_box(0.5f, glm::vec3(0.6f, 0.5f, 0.4f), glm::vec3(0.8f));
  scene.sky = uniform_sky(0.5f);
  scene.sky.sun = Sun{true, 60.0f, 50.0f, 1.5f};
  double reference = 0.0;
  for (SolverMethod method :
       {SolverMethod::southwell, SolverMethod::gauss_seidel, SolverMethod::jacobi,
        SolverMethod::direct, SolverMethod::hierarchical}) {
    const auto s = solve_under_sky(scene, {0.25f, 2}, method, false, 64, 1e-6);
    const char* name = solver_method_name(method);
    ASSERT_TRUE(s.run.converged) << name;
    const glm::dvec3 total = s.power.absorbed + s.power.escaped + s.power.unshot;
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(total[c] / s.power.emitted[c], 1.0, 1e-9) << name << " channel " << c;
      EXPECT_NEAR(s.power.emitted[c], s.state.sky_power[c], 1e-9 * s.power.emitted[c]) << name;
    }
    EXPECT_GT(s.power.escaped.x, 0.1 * s.power.emitted.x) << name;  // out through the top
    // Bounced: the floor gets more than the sky and sun give it directly.
    const double floor_b = s.surfaces[0].radiosity.x;
    EXPECT_GT(floor_b, 0.6 * mean_direct(s, 0) * 1.05) << name;
    if (method == SolverMethod::southwell) reference = floor_b;
    EXPECT_NEAR(floor_b / reference, 1.0, method == SolverMethod::hierarchical ? 0.02 : 1e-4)
        << name;
    testing::expect_physical_bound(s.mesh, s.state, name, 1e-3, scene.sky);
  }
}

// Covered elements receive nothing; with no rays nothing occludes and the estimate is the
// closed form; without sky or sun nothing arrives at all.
TEST(SkyLight, CoveredElementsAndNoRays) {
  Scene scene = open_box(0.5f, glm::vec3(0.5f), glm::vec3(0.5f));
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 1});
  mesh.elements[0].covered = true;
  const std::vector<double> none = sky_irradiance(mesh, Sky{}, SkyLightParams{});
  for (double e : none) EXPECT_EQ(e, 0.0);
  const std::vector<double> open = sky_irradiance(mesh, uniform_sky(1.0f), SkyLightParams{});
  EXPECT_EQ(open[0], 0.0);
  for (std::size_t i = 1; i < mesh.elements.size(); ++i) {
    const double expected =
        mesh.elements[i].normal.y > 0.5f ? std::numbers::pi : std::numbers::pi / 2;  // floor, walls
    EXPECT_NEAR(open[i], expected, 1e-6) << i;
  }
}

}  // namespace
}  // namespace radlab
