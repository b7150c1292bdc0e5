#include "raytrace/trace_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/lights/punctual_lights.h"
#include "raytrace/sampler.h"
#include "raytrace/trace_test_scenes.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/light_falloff.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;

// A coarse octahedron "sphere" of radius 1 at c: as a mesh it is far from round, traced as a
// sphere it must be exact.
void add_octahedron(Scene* scene, int material, glm::vec3 c, bool sphere) {
  Surface s;
  s.name = "ball";
  s.material = material;
  s.sphere = sphere;
  s.positions = {c + glm::vec3(1, 0, 0),  c + glm::vec3(-1, 0, 0), c + glm::vec3(0, 1, 0),
                 c + glm::vec3(0, -1, 0), c + glm::vec3(0, 0, 1),  c + glm::vec3(0, 0, -1)};
  for (const glm::vec3& p : s.positions) s.normals.push_back(p - c);
  const unsigned f[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                            {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (const auto& t : f) s.triangles.emplace_back(t[0], t[1], t[2]);
  scene->surfaces.push_back(s);
}

TEST(TraceScene, MarkedSurfacesAreTracedAsExactSpheres) {
  for (bool sphere : {false, true}) {
    Scene scene;
    add_octahedron(&scene, add_material(&scene, glm::vec3(0.5f)), glm::vec3(2, 0, 0), sphere);
    const TraceScene trace(scene);
    // A ray aimed at a point between the octahedron's vertices: the sphere is hit at distance
    // |o − c| − 1, the flat face later.
    const glm::vec3 o(2, 0, -5);
    const glm::vec3 d = glm::normalize(glm::vec3(0.3f, 0.3f, 5.0f));
    TraceHit hit;
    ASSERT_TRUE(trace.intersect(o, d, 100.0f, &hit));
    const glm::vec3 oc = o - glm::vec3(2, 0, 0);
    const float b = glm::dot(oc, d);
    const float t_sphere = -b - std::sqrt(b * b - (glm::dot(oc, oc) - 1.0f));
    if (sphere) {
      EXPECT_NEAR(hit.t, t_sphere, 1e-4f);
      EXPECT_EQ(hit.triangle, -1);
      EXPECT_NEAR(glm::length(hit.position - glm::vec3(2, 0, 0)), 1.0f, 1e-4f);
      EXPECT_NEAR(glm::dot(hit.geometric_normal, glm::normalize(hit.position - glm::vec3(2, 0, 0))),
                  1.0f, 1e-5f);
    } else {
      EXPECT_GT(hit.t, t_sphere + 0.05f);
      EXPECT_GE(hit.triangle, 0);
    }
  }
}

TEST(TraceScene, DiffuseFieldIsInterpolatedOnTheHitsOwnSurface) {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", grey, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "wall", grey, {0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1});
  // A field on the floor only, radiance x + 2y (linear: exactly interpolated).
  DiffuseField field;
  field.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  field.triangles = {{0, 1, 2}, {0, 2, 3}};
  field.triangle_surface = {0, 0};
  for (const glm::vec3& p : field.positions) field.vertex_radiance.emplace_back(p.x + 2 * p.y);
  const TraceScene trace(scene, field);
  ASSERT_TRUE(trace.has_field());
  TraceHit hit;
  ASSERT_TRUE(trace.intersect({0.3f, 0.6f, 1.0f}, {0, 0, -1}, 10.0f, &hit));
  EXPECT_EQ(hit.surface, 0);
  EXPECT_NEAR(trace.field_radiance(hit).x, 0.3f + 1.2f, 1e-5f);
  ASSERT_TRUE(trace.intersect({1.0f, 0.5f, 0.5f}, {-1, 0, 0}, 10.0f, &hit));
  EXPECT_EQ(hit.surface, 1);
  EXPECT_EQ(trace.field_radiance(hit), glm::vec3(0.0f));  // the wall has no field
}

// New values on the same field triangles (a further gather pass): the look-ups read them, as a
// ray scene built with them does, and a flat triangle its own value.
TEST(TraceScene, FieldValuesSetAnewAreWhatTheLookUpsRead) {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", grey, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  DiffuseField field;
  field.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  field.triangles = {{0, 1, 2}, {0, 2, 3}};
  field.triangle_surface = {0, 0};
  field.vertex_radiance.assign(4, glm::vec3(1.0f));
  field.triangle_radiance = {glm::vec3(5.0f), glm::vec3(7.0f)};
  TraceScene trace(scene, field);
  // Radiance 3x + y now (linear, so interpolated exactly), and the second triangle flat.
  DiffuseField again = field;
  again.vertex_radiance.clear();
  for (const glm::vec3& p : again.positions) again.vertex_radiance.emplace_back(3 * p.x + p.y);
  again.triangle_flat = {0, 1};
  trace.set_field_values(again);
  const TraceScene fresh(scene, again);
  TraceHit hit;
  ASSERT_TRUE(trace.intersect({0.7f, 0.2f, 1.0f}, {0, 0, -1}, 10.0f, &hit));  // triangle 0
  EXPECT_NEAR(trace.field_radiance(hit).x, 2.1f + 0.2f, 1e-5f);
  EXPECT_EQ(trace.field_radiance(hit), fresh.field_radiance(hit));
  EXPECT_EQ(trace.field_radiance(hit, true), glm::vec3(5.0f));
  ASSERT_TRUE(trace.intersect({0.2f, 0.7f, 1.0f}, {0, 0, -1}, 10.0f, &hit));  // triangle 1
  EXPECT_EQ(trace.field_radiance(hit), glm::vec3(7.0f));
  EXPECT_EQ(fresh.field_radiance(hit), glm::vec3(7.0f));
}

// Shadow rays 16 at a time, some lanes off: each answer is occluded()'s for the same ray, and
// the lanes that are off say false.
TEST(TraceScene, OccludedPacketAnswersAsOneRayAtATime) {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", grey, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  add_quad(&scene, "card", grey, {-0.3f, -0.3f, 0.5f}, {0.3f, -0.3f, 0.5f}, {0.3f, 0.3f, 0.5f},
           {-0.3f, 0.3f, 0.5f});
  const TraceScene trace(scene);
  Sampler sampler(1, 2, 3);
  const glm::vec3 light(0.1f, 0.0f, 1.0f);
  int blocked = 0, clear = 0;
  for (int round = 0; round < 200; ++round) {
    const int count = 1 + round % TraceScene::kPacketSize;
    glm::vec3 origins[TraceScene::kPacketSize], directions[TraceScene::kPacketSize];
    float t_max[TraceScene::kPacketSize];
    bool active[TraceScene::kPacketSize], occluded[TraceScene::kPacketSize];
    for (int i = 0; i < count; ++i) {
      // Points on the floor towards the light, a few aimed past the floor's edge.
      origins[i] = {2.4f * sampler.uniform() - 1.2f, 2.4f * sampler.uniform() - 1.2f, 1e-4f};
      const glm::vec3 d = light - origins[i];
      directions[i] = glm::normalize(d);
      t_max[i] = glm::length(d) * (1.0f - 1e-4f);
      active[i] = sampler.uniform() < 0.8f;
      occluded[i] = true;
    }
    trace.occluded_packet(origins, directions, t_max, active, count, occluded);
    for (int i = 0; i < count; ++i) {
      const bool one = trace.occluded(origins[i], directions[i], t_max[i]);
      EXPECT_EQ(occluded[i], active[i] && one) << round << " " << i;
      if (active[i]) (one ? blocked : clear) += 1;
    }
  }
  EXPECT_GT(blocked, 100);
  EXPECT_GT(clear, 100);
}

// The tracer's falloff, its constants worked out once a light, is scene/light_falloff.h's
// (which the radiosity solver shoots with) to the last bit.
TEST(TraceScene, PunctualLightFalloffIsLightFalloffsExactly) {
  Light spot;
  spot.type = Light::Type::spot;
  spot.direction = glm::normalize(glm::vec3(0.2f, -0.3f, -1.0f));
  spot.inner_cone = 0.25f;
  spot.outer_cone = 0.6f;
  spot.range = 3.0f;
  Light point;
  point.range = 2.0f;
  Light narrow = spot;  // inner and outer cones equal: the 0.001 floor of the divisor
  narrow.inner_cone = narrow.outer_cone = 0.4f;
  narrow.range = 0.0f;
  Sampler sampler(4, 5, 6);
  for (const Light& light : {spot, point, narrow}) {
    const PunctualLight p = make_punctual_light(light);
    for (int i = 0; i < 2000; ++i) {
      const glm::vec3 from(2.0f * sampler.uniform() - 1.0f, 2.0f * sampler.uniform() - 1.0f,
                           -2.0f * sampler.uniform());
      const float distance = glm::length(from) * 2.0f;
      if (!(distance > 0.0f)) continue;
      const glm::vec3 offset = from * 2.0f;
      EXPECT_EQ(punctual_falloff(p, offset, distance),
                spot_attenuation(light, offset) * range_window(light, distance));
    }
  }
}

TEST(DirectLight, TriangleIrradianceIsClippedToTheHorizonAndOneSided) {
  EmitterTriangle e;
  e.a = {-1, -1, 1};
  e.b = {-1, 1, 1};
  e.c = {1, -1, 1};
  e.normal = {0, 0, -1};
  e.area = 2.0f;
  e.radiance = glm::vec3(1.0f);
  const glm::vec3 up(0, 0, 1);
  // Below: positive; far away ≈ L·A·cos·cos/r².
  const glm::vec3 far = triangle_irradiance(e, {0, 0, -99}, up);
  EXPECT_NEAR(far.x, 2.0f / (100.0f * 100.0f), 1e-7f);
  // Behind the emitter: nothing.
  EXPECT_EQ(triangle_irradiance(e, {0, 0, 2}, -up).x, 0.0f);
  // A vertical receiver below the emitter sees part of it: clipped, positive, under π·L.
  const glm::vec3 side = triangle_irradiance(e, {0, 0, 0.5f}, glm::vec3(1, 0, 0));
  EXPECT_GT(side.x, 0.0f);
  EXPECT_LT(side.x, std::numbers::pi_v<float>);
  // Tilted away entirely: 0.
  EXPECT_EQ(triangle_irradiance(e, {0, 0, 0}, -up).x, 0.0f);
}

}  // namespace
}  // namespace radlab

namespace radlab {
namespace {

TEST(TraceScene, TheLoaderReadsTheSphereFlagFromNodeExtras) {
  std::vector<std::string> warnings;
  const Scene scene =
      load_gltf(std::string(RADLAB_ASSETS_DIR) + "/cornell_mirror_sphere.gltf", &warnings);
  int spheres = 0;
  for (const Surface& s : scene.surfaces) {
    spheres += s.sphere;
    EXPECT_EQ(s.sphere, s.name == "glass_sphere") << s.name;
  }
  EXPECT_EQ(spheres, 1);
  const Scene plain =
      load_gltf(std::string(RADLAB_ASSETS_DIR) + "/cornell_mirror_glass.gltf", &warnings);
  for (const Surface& s : plain.surfaces) EXPECT_FALSE(s.sphere) << s.name;
}

}  // namespace
}  // namespace radlab
