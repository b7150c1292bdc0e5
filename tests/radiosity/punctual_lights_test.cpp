// Point and spot lights (KHR_lights_punctual) as radiosity sources, against closed forms:
// B = ρ I cos θ / r² under a point light, the glTF spot falloff, energy in a closed room.

#include "radiosity/lights/punctual_lights.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "radiosity_test_scenes.h"
#include "radiosity_test_support.h"

namespace radlab {
namespace {

using testing::add_closed_box;
using testing::add_material;
using testing::add_quad;
using testing::Backend;
using testing::solve_scene;

Light point_light(glm::vec3 position, float intensity) {
  Light light;
  light.name = "bulb";
  light.type = Light::Type::point;
  light.position = position;
  light.intensity = intensity;
  return light;
}

// A floor [−1, 1]² facing up, ρ = 0.5, nothing else.
Scene floor_under(const Light& light) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", m, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  scene.lights.push_back(light);
  return scene;
}

TEST(PunctualLights, EmittingSolidAngles) {
  EXPECT_NEAR(emitting_solid_angle(point_light({0, 0, 0}, 1)), 4 * std::numbers::pi, 1e-12);
  Light spot = point_light({0, 0, 0}, 1);
  spot.type = Light::Type::spot;
  // Equal cones: the falloff ramps t² over Δcos = 0.001 (glTF's guard against dividing by 0),
  // so the cap is 2π(1 − cos θ − 0.001 · 2/3).
  spot.inner_cone = spot.outer_cone = 0.5f;
  EXPECT_NEAR(emitting_solid_angle(spot) / (2 * std::numbers::pi * (1 - std::cos(0.5) - 0.002 / 3)),
              1.0, 1e-5);
  // The falloff: 1 inside the inner cone, 0 outside the outer one.
  spot.inner_cone = 0.3f;
  spot.outer_cone = 0.6f;
  spot.direction = glm::vec3(0, 0, -1);
  EXPECT_EQ(spot_attenuation(spot, glm::vec3(0, 0.2f, -1)), 1.0);
  EXPECT_EQ(spot_attenuation(spot, glm::vec3(0, 1, -1)), 0.0);
  // The closed form of the solid angle against brute-force quadrature of the falloff.
  double sum = 0.0;
  const int steps = 1 << 20;
  for (int i = 0; i < steps; ++i) {
    const double c = -1.0 + (i + 0.5) * 2.0 / steps;
    sum += spot_attenuation(spot, glm::vec3(0.0, std::sqrt(1 - c * c), -c));
  }
  EXPECT_NEAR(emitting_solid_angle(spot), 2 * std::numbers::pi * sum * 2.0 / steps, 1e-6);
  const double mid = spot_attenuation(spot, glm::vec3(0, std::tan(0.45f), -1));
  EXPECT_GT(mid, 0.0);
  EXPECT_LT(mid, 1.0);
}

TEST(PunctualLights, PointLightGivesRhoICosOverRSquaredEverywhere) {
  const float h = 0.7f, intensity = 2.0f;
  const Scene scene = floor_under(point_light({0.1f, -0.2f, h}, intensity));
  for (Backend backend : {Backend::analytic, Backend::raycast}) {
    for (SolverMethod method : {SolverMethod::southwell, SolverMethod::gauss_seidel,
                                SolverMethod::jacobi, SolverMethod::direct}) {
      const auto s = solve_scene(scene, {0.25f, 2}, method, backend, 1e-9);
      for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
        const glm::vec3 to_light = scene.lights[0].position - s.mesh.elements[i].center;
        const double r = glm::length(to_light);
        const double expected = 0.5 * intensity * (to_light.z / r) / (r * r);
        ASSERT_NEAR(s.state.radiosity[i].x / expected, 1.0, 1e-5) << solver_method_name(method);
      }
      // Energy: what does not fall on the floor escapes.
      const glm::dvec3 sum = s.power.absorbed + s.power.escaped + s.power.unshot;
      EXPECT_NEAR(sum.x / s.power.emitted.x, 1.0, 1e-9) << solver_method_name(method);
      EXPECT_NEAR(s.power.emitted.x, 4 * std::numbers::pi * intensity, 1e-9);
    }
  }
}

TEST(PunctualLights, SpotLightsFollowTheirConeAndRange) {
  Light spot = point_light({0, 0, 1}, 3.0f);
  spot.type = Light::Type::spot;
  spot.direction = glm::vec3(0, 0, -1);
  spot.inner_cone = 0.2f;
  spot.outer_cone = 0.4f;
  const auto s =
      solve_scene(floor_under(spot), {0.1f, 1}, SolverMethod::southwell, Backend::raycast);
  int lit = 0, dark = 0;
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    const glm::vec3 offset = s.mesh.elements[i].center - spot.position;
    const double r = glm::length(offset);
    const double expected = 0.5 * 3.0 * spot_attenuation(spot, offset) * (-offset.z / r) / (r * r);
    EXPECT_NEAR(s.state.radiosity[i].x, expected, 1e-5 * (1 + expected));
    (expected > 0 ? lit : dark) += 1;
  }
  EXPECT_GT(lit, 10);
  EXPECT_GT(dark, 100);

  Light ranged = point_light({0, 0, 1}, 3.0f);
  ranged.range = 1.2f;  // beyond √(1 + 0.66²) the floor is out of reach
  const auto r =
      solve_scene(floor_under(ranged), {0.1f, 1}, SolverMethod::southwell, Backend::raycast);
  for (std::size_t i = 0; i < r.mesh.elements.size(); ++i) {
    const double d = glm::length(r.mesh.elements[i].center - ranged.position);
    if (d >= 1.2)
      EXPECT_EQ(r.state.radiosity[i].x, 0.0);
    else
      EXPECT_GT(r.state.radiosity[i].x, 0.0);
  }
}

TEST(PunctualLights, ClosedRoomReflectsRhoOverOneMinusRhoOfThePower) {
  Scene scene;
  const float rho = 0.5f;
  const int m = add_material(&scene, glm::vec3(rho));
  add_closed_box(&scene, m, 1.0f);
  scene.lights.push_back(point_light({0.3f, 0.6f, 0.45f}, 1.5f));
  const auto s = solve_scene(scene, {0.25f, 2}, SolverMethod::southwell, Backend::raycast, 1e-8);
  const double power = 4 * std::numbers::pi * 1.5;
  double total = 0.0;
  for (const auto& surface : s.surfaces) total += surface.radiosity.x * surface.area;
  EXPECT_NEAR(total / (power * rho / (1 - rho)), 1.0, 0.01);
  EXPECT_NEAR(s.power.absorbed.x / power, 1.0, 0.01);
}

TEST(PunctualLights, ShadowsArePointSharp) {
  // A small opaque panel between the light and the floor: no direct light reaches the floor
  // under it (what does is light the floor threw at the panel's underside and back).
  Scene scene = floor_under(point_light({0, 0, 1}, 1.0f));
  add_quad(&scene, "panel", 0, {-0.2f, -0.2f, 0.5f}, {-0.2f, 0.2f, 0.5f}, {0.2f, 0.2f, 0.5f},
           {0.2f, -0.2f, 0.5f});
  const auto s = solve_scene(scene, {0.1f, 1}, SolverMethod::southwell, Backend::raycast, 1e-6);
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    const Element& e = s.mesh.elements[i];
    if (e.surface != 0) continue;
    // The panel's shadow on the floor spans |x|, |y| < 0.4.
    if (std::fabs(e.center.x) < 0.35f && std::fabs(e.center.y) < 0.35f) {
      EXPECT_EQ(s.state.direct_irradiance[i].x, 0.0) << e.center.x << " " << e.center.y;
      EXPECT_LT(s.state.radiosity[i].x, 0.01);
    } else if (std::fabs(e.center.x) > 0.45f || std::fabs(e.center.y) > 0.45f) {
      EXPECT_GT(s.state.direct_irradiance[i].x, 0.0);
    }
  }
}

}  // namespace
}  // namespace radlab
