// Emissive triangles grouped into planar area lights: one outline, the same exact irradiance
// as the triangles one by one, points spread over the whole light.

#include "raytrace/lights/area_lights.h"

#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"

namespace radlab {
namespace {

EmitterTriangle triangle(glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 radiance) {
  EmitterTriangle e{a, b, c};
  const glm::vec3 n = glm::cross(b - a, c - a);
  e.area = 0.5f * glm::length(n);
  e.normal = glm::normalize(n);
  e.radiance = radiance;
  return e;
}

// A unit quad facing −y at height 1 (a ceiling light) as two triangles, and an L-shaped light
// of three triangles beside it on another surface.
struct Lights {
  std::vector<EmitterTriangle> emitters;
  std::vector<int> surface_of;
  Lights() {
    const glm::vec3 L(2.0f);
    const glm::vec3 a(0, 1, 0), b(0, 1, 1), c(1, 1, 1), d(1, 1, 0);
    emitters = {triangle(a, d, c, L), triangle(a, c, b, L)};
    surface_of = {0, 0};
    // The L: unit squares at x in [2, 3] × z in [0, 2] and [3, 4] × [0, 1], facing −y.
    const glm::vec3 p0(2, 1, 0), p1(2, 1, 2), p2(3, 1, 2), p3(3, 1, 1), p4(4, 1, 1), p5(4, 1, 0),
        p6(3, 1, 0);
    for (const auto& [u, v, w] :
         {std::tuple{p0, p6, p3}, std::tuple{p0, p3, p2}, std::tuple{p0, p2, p1},
          std::tuple{p6, p5, p4}, std::tuple{p6, p4, p3}}) {
      emitters.push_back(triangle(u, v, w, L));
      surface_of.push_back(1);
    }
  }
};

TEST(AreaLights, CoplanarTrianglesOfASurfaceBecomeOneLightWithOneOutline) {
  const Lights l;
  for (const EmitterTriangle& e : l.emitters) ASSERT_GT(-e.normal.y, 0.99f);
  const std::vector<AreaLight> lights = group_area_lights(l.emitters, l.surface_of);
  ASSERT_EQ(lights.size(), 2u);
  EXPECT_EQ(lights[0].triangles.size(), 2u);
  EXPECT_EQ(lights[0].outline.size(), 4u) << "the diagonal cancels";
  EXPECT_FLOAT_EQ(lights[0].area, 1.0f);
  EXPECT_EQ(lights[1].triangles.size(), 5u);
  EXPECT_GE(lights[1].outline.size(), 6u);  // an L has six corners (collinear points may stay)
  EXPECT_FLOAT_EQ(lights[1].area, 3.0f);
}

TEST(AreaLights, IrradianceEqualsTheTrianglesOneByOneAboveAndAcrossTheHorizon) {
  const Lights l;
  const std::vector<AreaLight> lights = group_area_lights(l.emitters, l.surface_of);
  const struct {
    glm::vec3 point, normal;
  } cases[] = {
      {{0.5f, 0.0f, 0.5f}, {0, 1, 0}},                           // a floor under the light
      {{0.3f, 0.2f, 0.9f}, glm::normalize(glm::vec3(1, 1, 0))},  // tilted
      {{0.5f, 0.5f, 0.5f}, {1, 0, 0}},  // a wall through the light: half of it clipped
      {{3.2f, 0.3f, 0.4f}, {0, 0, 1}},  // under the L, the horizon cutting it
      {{-1.0f, 0.5f, 2.0f}, glm::normalize(glm::vec3(1, 1, -1))},
  };
  for (const auto& c : cases) {
    for (const AreaLight& light : lights) {
      glm::vec3 expected(0.0f);
      for (int t : light.triangles)
        expected += triangle_irradiance(l.emitters[t], c.point, c.normal);
      const glm::vec3 got = area_light_irradiance(light, l.emitters, c.point, c.normal);
      EXPECT_NEAR(got.x, expected.x, 1e-5f * std::max(1.0f, expected.x));
      EXPECT_GT(expected.x, 0.0f);
    }
  }
  // Behind the light: nothing.
  EXPECT_EQ(area_light_irradiance(lights[0], l.emitters, {0.5f, 2.0f, 0.5f}, {0, -1, 0}).x, 0.0f);
}

TEST(AreaLights, PointsCoverTheLightUniformlyByArea) {
  const Lights l;
  const std::vector<AreaLight> lights = group_area_lights(l.emitters, l.surface_of);
  const AreaLight& light = lights[1];  // the L: 2 of its 3 unit squares lie at x < 3
  int left = 0;
  const int n = 60;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const glm::vec3 p = area_light_point(light, l.emitters, (i + 0.5f) / n, (j + 0.5f) / n);
      EXPECT_NEAR(p.y, 1.0f, 1e-6f);
      EXPECT_GE(p.x, 2.0f - 1e-5f);
      EXPECT_LE(p.x, 4.0f + 1e-5f);
      left += p.x < 3.0f ? 1 : 0;
    }
  }
  EXPECT_NEAR(static_cast<double>(left) / (n * n), 2.0 / 3.0, 0.02);
}

}  // namespace
}  // namespace radlab
