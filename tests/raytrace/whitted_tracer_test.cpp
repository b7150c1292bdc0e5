#include "raytrace/tracers/whitted_tracer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/optics.h"
#include "raytrace/sampler.h"
#include "raytrace/trace_scene.h"
#include "raytrace/trace_test_scenes.h"
#include "raytrace/tracers/tile_renderer.h"
#include "scene/light_falloff.h"

namespace radlab {
namespace {

using testing::add_glass;
using testing::add_material;
using testing::add_mirror;
using testing::add_quad;
using testing::add_solid_box;
using testing::looking;

TraceParams direct_params() {
  TraceParams p;
  p.diffuse = DiffuseMode::direct;
  p.ambient = glm::vec3(0.0f);
  return p;
}

// A big diffuse floor z = 0 (ρ = 0.5), lit by a point light at height 1, seen from above.
Scene lit_plane() {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", grey, {-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0});
  Light light;
  light.position = {0.2f, 0.1f, 1.0f};
  light.intensity = 3.0f;
  scene.lights.push_back(light);
  return scene;
}

// Where pixel (x, y)'s centre ray meets the plane z = 0.
glm::vec3 floor_point(const PinholeCamera& cam, int x, int y) {
  const glm::vec3 d = cam.direction(x + 0.5f, y + 0.5f);
  return cam.eye() + (-cam.eye().z / d.z) * d;
}

TEST(Whitted, PointLightOverADiffusePlaneIsRhoICosOverPiD2) {
  const Scene scene = lit_plane();
  const TraceScene trace(scene);
  const WhittedTracer tracer(trace, direct_params());
  const Camera camera = looking({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 1.0f);
  const Image image = render_image(tracer, camera, 24, 24, 1, 0);
  const PinholeCamera cam(camera, 24, 24);
  const Light& light = scene.lights[0];
  for (int y = 0; y < 24; ++y) {
    for (int x = 0; x < 24; ++x) {
      const glm::vec3 to_light = light.position - floor_point(cam, x, y);
      const float d2 = glm::dot(to_light, to_light);
      const float cos_theta = to_light.z / std::sqrt(d2);
      const float expected = 0.5f * light.intensity * cos_theta / (std::numbers::pi_v<float> * d2);
      EXPECT_NEAR(image.at(x, y).x, expected, 1e-4f * expected) << x << "," << y;
    }
  }
}

TEST(Whitted, AnOccluderCastsAHardShadow) {
  Scene scene = lit_plane();
  const int grey = scene.surfaces[0].material;
  // A small square at height 0.5 under the light.
  add_quad(&scene, "occluder", grey, {0.0f, -0.1f, 0.5f}, {0.4f, -0.1f, 0.5f}, {0.4f, 0.3f, 0.5f},
           {0.0f, 0.3f, 0.5f});
  const TraceScene trace(scene);
  const WhittedTracer tracer(trace, direct_params());
  const Camera camera = looking({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 1.0f);
  const Image image = render_image(tracer, camera, 32, 32, 1, 0);
  const PinholeCamera cam(camera, 32, 32);
  const glm::vec3 l = scene.lights[0].position;
  int shadowed = 0, lit = 0;
  for (int y = 0; y < 32; ++y) {
    for (int x = 0; x < 32; ++x) {
      // Skip pixels that see the occluder itself.
      const glm::vec3 d = cam.direction(x + 0.5f, y + 0.5f);
      const glm::vec3 q = cam.eye() + ((0.5f - cam.eye().z) / d.z) * d;
      if (q.x > -0.01f && q.x < 0.41f && q.y > -0.11f && q.y < 0.31f) continue;
      // Where the segment from the floor point to the light crosses z = 0.5.
      const glm::vec3 p = floor_point(cam, x, y);
      const glm::vec3 c = p + 0.5f * (l - p) / (l.z - p.z) * 1.0f;
      const bool inside = c.x > 0.0f && c.x < 0.4f && c.y > -0.1f && c.y < 0.3f;
      const bool near_edge = std::fabs(c.x) < 0.01f || std::fabs(c.x - 0.4f) < 0.01f ||
                             std::fabs(c.y + 0.1f) < 0.01f || std::fabs(c.y - 0.3f) < 0.01f;
      if (near_edge) continue;
      if (inside) {
        ++shadowed;
        EXPECT_EQ(image.at(x, y).x, 0.0f) << x << "," << y;
      } else {
        ++lit;
        EXPECT_GT(image.at(x, y).x, 0.01f) << x << "," << y;
      }
    }
  }
  EXPECT_GT(shadowed, 10);
  EXPECT_GT(lit, 100);
}

// A mirror floor under a wide emitter that faces it; the camera between them looks down.
TEST(Whitted, AMirrorReflectsAnEmitterAsFresnelTimesItsRadiance) {
  Scene scene;
  const int mirror = add_mirror(&scene, glm::vec3(0.9f, 0.6f, 0.3f));
  const int emitter = add_material(&scene, glm::vec3(0.0f), glm::vec3(2.0f, 1.0f, 0.5f));
  add_quad(&scene, "mirror", mirror, {-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0});
  add_quad(&scene, "emitter", emitter, {-5, -5, 1}, {-5, 5, 1}, {5, 5, 1}, {5, -5, 1});
  const TraceScene trace(scene);
  const WhittedTracer tracer(trace, direct_params());
  const Camera camera = looking({0, 0, 0.5f}, {0.3f, 0, 0}, {0, 1, 0}, 1.2f);
  const Image image = render_image(tracer, camera, 16, 16, 1, 0);
  const PinholeCamera cam(camera, 16, 16);
  for (int y = 0; y < 16; ++y) {
    for (int x = 0; x < 16; ++x) {
      const float cos_i = -cam.direction(x + 0.5f, y + 0.5f).z;
      ASSERT_GT(cos_i, 0.1f);
      const glm::vec3 f = schlick(glm::vec3(0.9f, 0.6f, 0.3f), cos_i);
      const glm::vec3 expected = f * glm::vec3(2.0f, 1.0f, 0.5f);
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(image.at(x, y)[c], expected[c], 1e-5f);
    }
  }
}

TEST(Whitted, AGlassSlabAtNormalIncidenceTransmitsBetweenTheSingleAndTheSummedPasses) {
  Scene scene;
  const float n = 1.5f;
  const int glass = add_glass(&scene, n);
  const int emitter = add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));
  add_solid_box(&scene, "slab", glass, {-3, -3, 0.4f}, {3, 3, 0.6f});
  add_quad(&scene, "emitter", emitter, {-9, -9, 1}, {-9, 9, 1}, {9, 9, 1}, {9, -9, 1});
  const TraceScene trace(scene);
  TraceParams params = direct_params();
  params.min_weight = 0.0f;  // every internal bounce up to the depth
  const WhittedTracer tracer(trace, params);
  const Camera camera = looking({0, 0, 0}, {0, 0, 1}, {0, 1, 0}, 0.01f);
  const Image image = render_image(tracer, camera, 4, 4, 1, 0);
  const float r = ((n - 1) / (n + 1)) * ((n - 1) / (n + 1));
  for (const glm::vec3& p : image.pixels) {
    EXPECT_GE(p.x, (1 - r) * (1 - r) - 1e-5f);
    EXPECT_LE(p.x, (1 - r) / (1 + r) + 1e-5f);
    EXPECT_GT(p.x, (1 - r) * (1 - r) + 0.5f * ((1 - r) / (1 + r) - (1 - r) * (1 - r)))
        << "the internal reflections should be there at depth 8";
  }
  // With recursion cut to the first pass through, exactly (1 − R)².
  params.max_depth = 3;
  const WhittedTracer shallow(trace, params);
  const Image once = render_image(shallow, camera, 4, 4, 1, 0);
  for (const glm::vec3& p : once.pixels) EXPECT_NEAR(p.x, (1 - r) * (1 - r), 1e-5f);
}

TEST(Whitted, NonFiniteRadianceNeverReachesTheImage) {
  Scene scene = lit_plane();
  const float inf = std::numeric_limits<float>::infinity();
  scene.lights[0].intensity = inf;  // inf · 0 somewhere makes NaN
  scene.lights.push_back(scene.lights[0]);
  scene.lights[1].intensity = -inf;
  const TraceScene trace(scene);
  const WhittedTracer tracer(trace, direct_params());
  RayCounts counts;
  const Image image =
      render_image(tracer, looking({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 1.0f), 8, 8, 2, 0, &counts);
  for (const glm::vec3& p : image.pixels) EXPECT_TRUE(finite_rgb(p));
  EXPECT_GT(counts.non_finite, 0u);
}

// A grey floor z = 0 (material 0, ρ = 0.5) under a unit square emitter of radiance 1 at z = 1.
Scene floor_under_square_emitter() {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  const int emitter = add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));
  add_quad(&scene, "floor", grey, {-10, -10, 0}, {10, -10, 0}, {10, 10, 0}, {-10, 10, 0});
  add_quad(&scene, "emitter", emitter, {-0.5f, -0.5f, 1}, {-0.5f, 0.5f, 1}, {0.5f, 0.5f, 1},
           {0.5f, -0.5f, 1});
  return scene;
}

TEST(Whitted, AreaLightDirectLightMatchesLambertsFormulaWhereUnoccluded) {
  // Unoccluded, the ratio estimator is exact.
  const Scene scene = floor_under_square_emitter();
  const TraceScene trace(scene);
  const WhittedTracer tracer(trace, direct_params());
  // Straight under the centre, a narrow view down from below the emitter.
  const Camera camera = looking({0, 0, 0.5f}, {0, 0, 0}, {0, 1, 0}, 0.01f);
  const Image image = render_image(tracer, camera, 2, 2, 1, 0);
  // Under the corner of an a × b rectangle at height c, F = (1/2π)·Σ X/√(1+X²)·atan(Y/√(1+X²))
  // (X = a/c, Y = b/c, both orders); four 0.5 × 0.5 quadrants at c = 1, E = π·L·F.
  const double x = 0.5, s = x / std::sqrt(1 + x * x);
  const double e = 4.0 * s * std::atan(s);
  for (const glm::vec3& p : image.pixels) EXPECT_NEAR(p.x, 0.5 * e / std::numbers::pi, 1e-4);
}

// A point in a penumbra, its light's visible share estimated over 8 passes of 4 samples: with
// the samples across passes the 8 passes' 32 points are one (0, 2)-net over the light, where
// jittered anew each pass they are 8 independent grids of 2 × 2. Over 256 pixels (their own
// scrambles and jitter), the 8 passes' mean is off the exact share by far less.
TEST(Whitted, LightSamplesAcrossPassesConvergeAPenumbraFasterThanJitteredOnes) {
  Scene scene = floor_under_square_emitter();
  // An occluder halfway up whose edge, at x = 0.07, leaves the point about 40 % of the light.
  add_quad(&scene, "occluder", 0, {-3, -3, 0.5f}, {0.07f, -3, 0.5f}, {0.07f, 3, 0.5f},
           {-3, 3, 0.5f});
  const TraceScene trace(scene);
  ShadingPoint p;  // on the floor under the light's centre, facing up
  SurfaceResponse lambert;
  lambert.diffuse = glm::vec3(0.5f);
  Sampler reference_sampler(3, 0, 0);
  const float exact =
      whitted_direct_light(trace, p, lambert, 256 * 256, reference_sampler).irradiance.x;
  const float unoccluded =
      whitted_direct_light(trace, p, lambert, 4, reference_sampler).area_unoccluded.x;
  ASSERT_GT(exact, 0.3f * unoccluded);
  ASSERT_LT(exact, 0.7f * unoccluded);
  constexpr int kPixels = 256, kPasses = 8;
  double squared[2] = {0.0, 0.0}, mean[2] = {0.0, 0.0};
  for (int across = 0; across < 2; ++across) {
    for (std::uint32_t pixel = 0; pixel < kPixels; ++pixel) {
      double sum = 0.0;
      for (std::uint32_t pass = 0; pass < kPasses; ++pass) {
        Sampler sampler(1, pixel, pass);
        sum += whitted_direct_light(trace, p, lambert, 4, sampler, across == 1).irradiance.x;
      }
      const double error = sum / kPasses - exact;
      squared[across] += error * error / kPixels;
      mean[across] += error / kPixels;
    }
  }
  // (0.0006 against 0.0031 here.) Each pass's share is a ratio of 4 samples' sums, biased by
  // some 2 % either way (0.0049 and 0.0057 of 0.257): alike.
  EXPECT_LT(squared[1], 0.3 * squared[0]);
  EXPECT_LT(std::fabs(mean[1]), 0.03 * exact);
  EXPECT_LT(std::fabs(mean[0]), 0.03 * exact);
}

// The plane under a point light and under a spot light (with a range), closed form: the
// radiance is ρ/π · I · falloff · cos θ / r², the falloff scene/light_falloff.h's. The packet
// path (render_image traces the shadow rays 16 at a time) must give it to float precision.
TEST(Whitted, PunctualLightsOverADiffusePlaneMatchTheClosedFormThroughPackets) {
  for (const Light::Type type : {Light::Type::point, Light::Type::spot}) {
    Scene scene = lit_plane();
    Light& light = scene.lights[0];
    light.type = type;
    light.color = glm::vec3(1.0f, 0.5f, 0.25f);
    if (type == Light::Type::spot) {
      light.direction = glm::normalize(glm::vec3(0.2f, -0.1f, -1.0f));
      light.inner_cone = 0.3f;
      light.outer_cone = 0.7f;
      light.range = 2.5f;
    }
    const TraceScene trace(scene);
    const WhittedTracer tracer(trace, direct_params());
    const Camera camera = looking({0, 0, 3}, {0, 0, 0}, {0, 1, 0}, 1.2f);
    constexpr int kSize = 37;  // partial tiles at the edges: packets of fewer than 16 rays
    RayCounts counts;
    const Image image = render_image(tracer, camera, kSize, kSize, 1, 0, &counts);
    const PinholeCamera cam(camera, kSize, kSize);
    int lit = 0, dark = 0;
    for (int y = 0; y < kSize; ++y) {
      for (int x = 0; x < kSize; ++x) {
        const glm::dvec3 p(floor_point(cam, x, y));
        const glm::dvec3 to_light = glm::dvec3(light.position) - p;
        const double d = glm::length(to_light);
        const double falloff =
            spot_attenuation(light, glm::vec3(-to_light)) * range_window(light, d);
        const double e = light.intensity * falloff * (to_light.z / d) / (d * d);
        const double expected = 0.5 * e / std::numbers::pi;
        for (int c = 0; c < 3; ++c) {
          const double want = expected * light.color[c];
          // Relative 1e-5, and as much again of the peak where the spot's edge is steep.
          EXPECT_NEAR(image.at(x, y)[c], want, 1e-5 * want + 1e-6) << x << "," << y << " " << c;
        }
        (expected > 0.0 ? lit : dark) += 1;
      }
    }
    EXPECT_GT(lit, 100);
    if (type == Light::Type::spot) EXPECT_GT(dark, 100);
    EXPECT_EQ(counts.shadow, static_cast<std::uint64_t>(lit));
  }
}

// A room open to the sky under point, spot and directional lights and a square emitter, with
// occluders, a glossy block (highlights) and a mirror wall (secondary rays): the image the tile
// renderer makes from packets (camera rays and shadow rays 16 at a time) is the image one ray
// at a time gives, pixel by pixel, ray count for ray count.
TEST(Whitted, PacketShadowRaysGiveTheImageOfOneRayAtATime) {
  Scene scene;
  const int white = add_material(&scene, glm::vec3(0.7f));
  const int red = add_material(&scene, glm::vec3(0.6f, 0.1f, 0.1f));
  const int glossy = add_material(&scene, glm::vec3(0.3f, 0.5f, 0.7f));
  scene.materials[glossy].roughness = 0.3f;
  const int mirror = add_mirror(&scene, glm::vec3(0.9f));
  const int emitter = add_material(&scene, glm::vec3(0.0f), glm::vec3(4.0f, 3.0f, 2.0f));
  add_quad(&scene, "floor", white, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  add_quad(&scene, "back", red, {-1, 1, 0}, {1, 1, 0}, {1, 1, 1.5f}, {-1, 1, 1.5f});
  add_quad(&scene, "mirror", mirror, {1, -1, 0}, {1, -1, 1.5f}, {1, 1, 1.5f}, {1, 1, 0});
  add_solid_box(&scene, "block", white, {-0.6f, -0.2f, 0.0f}, {-0.2f, 0.2f, 0.6f});
  add_solid_box(&scene, "glossy", glossy, {0.2f, 0.1f, 0.0f}, {0.5f, 0.4f, 0.3f});
  add_quad(&scene, "emitter", emitter, {-0.2f, -0.2f, 1.4f}, {-0.2f, 0.2f, 1.4f},
           {0.2f, 0.2f, 1.4f}, {0.2f, -0.2f, 1.4f});
  Light point;
  point.position = {0.3f, -0.3f, 1.0f};
  point.intensity = 0.8f;
  Light spot;
  spot.type = Light::Type::spot;
  spot.position = {-0.5f, -0.6f, 1.2f};
  spot.direction = glm::normalize(glm::vec3(0.3f, 0.5f, -1.0f));
  spot.color = {0.4f, 0.6f, 1.0f};
  spot.intensity = 1.5f;
  spot.inner_cone = 0.2f;
  spot.outer_cone = 0.5f;
  spot.range = 2.0f;
  Light sun;
  sun.type = Light::Type::directional;
  sun.direction = glm::normalize(glm::vec3(-0.4f, 0.3f, -1.0f));
  sun.intensity = 0.5f;
  scene.lights = {point, spot, sun};

  const TraceScene trace(scene);
  TraceParams params = direct_params();
  params.light_samples = 4;  // each pixel's sampler draws for the emitter: the order must hold
  params.ambient = glm::vec3(0.01f);
  const WhittedTracer tracer(trace, params);
  const Camera camera = looking({0.1f, -2.2f, 1.6f}, {0, 0, 0.4f}, {0, 0, 1}, 1.0f);
  constexpr int kWidth = 43, kHeight = 37;  // partial tiles: packets of 16, 8, 3 ...
  constexpr std::uint32_t kSeed = 7;
  RayCounts packet_counts, single_counts;
  const Image packets = render_image(tracer, camera, kWidth, kHeight, 1, kSeed, &packet_counts);
  const PinholeCamera cam(camera, kWidth, kHeight);
  int lit = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      Sampler sampler(kSeed, static_cast<std::uint32_t>(y * kWidth + x), 0);
      const glm::vec3 one =
          tracer.radiance(cam.eye(), cam.direction(x + 0.5f, y + 0.5f), sampler, &single_counts);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(packets.at(x, y)[c], one[c], 1e-5f * std::fabs(one[c]) + 1e-9f)
            << x << "," << y << " " << c;
      }
      if (max_component(one) > 0.05f) ++lit;
    }
  }
  EXPECT_GT(lit, kWidth * kHeight / 2);
  EXPECT_EQ(packet_counts.camera, single_counts.camera);
  EXPECT_EQ(packet_counts.shadow, single_counts.shadow);
  EXPECT_EQ(packet_counts.secondary, single_counts.secondary);
  EXPECT_GT(packet_counts.secondary, 0u);
  EXPECT_GT(packet_counts.shadow, 3u * kWidth * kHeight);
}

}  // namespace
}  // namespace radlab
