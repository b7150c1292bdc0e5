// The sky and sun (scene/sky.h) in the Whitted and path tracers: an escaping ray sees the sky,
// an open floor reflects ρ times the closed-form irradiance, the sun is a directional light,
// and the Whitted tracer's packets draw the sky's samples as one ray at a time does.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "raytrace/trace_scene.h"
#include "raytrace/trace_test_scenes.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;
using testing::add_solid_box;
using testing::looking;

TraceParams whitted_direct() {
  TraceParams p;
  p.diffuse = DiffuseMode::direct;
  p.ambient = glm::vec3(0.0f);
  p.light_samples = 16;
  return p;
}

TraceParams path() {
  TraceParams p;
  p.max_depth = 1 << 16;
  return p;
}

// A big floor y = 0, ρ = 0.5, facing up, under `sky`; the camera looks straight down at it.
Scene floor_under(const Sky& sky) {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "floor", grey, {-10, 0, -10}, {-10, 0, 10}, {10, 0, 10}, {10, 0, -10});
  scene.sky = sky;
  return scene;
}

const Camera kDown = looking({0, 3, 0}, {0, 0, 0}, {0, 0, 1}, 0.8f);

double image_mean(const Image& image) {
  double sum = 0.0;
  for (const glm::vec3& p : image.pixels) sum += p.x;
  return sum / static_cast<double>(image.pixels.size());
}

TEST(SkyTrace, AnEscapingRaySeesTheSky) {
  Sky sky;
  sky.model = SkyModel::overcast;
  sky.zenith_radiance = 3.0f;
  const Scene scene = floor_under(sky);
  const TraceScene trace(scene);
  const Camera up = looking({0, 1, 0}, {0, 2, 0}, {0, 0, 1}, 0.5f);
  const PinholeCamera cam(up, 8, 8);
  const Image whitted = render_image(WhittedTracer(trace, whitted_direct()), up, 8, 8, 1, 0);
  const Image traced = render_image(PathTracer(trace, path()), up, 8, 8, 1, 0);
  for (int y = 0; y < 8; ++y) {
    for (int x = 0; x < 8; ++x) {
      const float expected = sky.radiance(cam.direction(x + 0.5f, y + 0.5f));
      EXPECT_NEAR(whitted.at(x, y).x, expected, 1e-5f);
      EXPECT_NEAR(traced.at(x, y).x, expected, 1e-5f);
    }
  }
}

// Open to all of the sky: the Whitted estimate is exact (ρ/π × the closed form), and so is
// each path-traced sample under the uniform sky (its one bounce escapes with radiance L).
TEST(SkyTrace, AnOpenFloorReflectsRhoTimesTheSky) {
  for (SkyModel model : {SkyModel::uniform, SkyModel::overcast}) {
    Sky sky;
    sky.model = model;
    sky.zenith_radiance = 2.0f;
    const Scene scene = floor_under(sky);
    const TraceScene trace(scene);
    const float expected = 0.5f / std::numbers::pi_v<float> *
                           static_cast<float>(sky.unoccluded_irradiance(glm::vec3(0, 1, 0)));
    const Image whitted = render_image(WhittedTracer(trace, whitted_direct()), kDown, 8, 8, 2, 0);
    for (const glm::vec3& p : whitted.pixels) ASSERT_NEAR(p.x, expected, 1e-5f * expected);
    const Image traced = render_image(PathTracer(trace, path()), kDown, 8, 8, 256, 0);
    EXPECT_NEAR(image_mean(traced) / expected, 1.0, model == SkyModel::uniform ? 1e-5 : 0.01)
        << sky_model_name(model);
  }
}

TEST(SkyTrace, TheSunIsADirectionalLight) {
  Sky sky;
  sky.sun = Sun{true, 45.0f, 30.0f, 3.0f};
  const Scene scene = floor_under(sky);
  const TraceScene trace(scene);
  const float expected = 0.5f / std::numbers::pi_v<float> * 3.0f * 0.5f;  // ρ/π × E × cos 60°
  const Image whitted = render_image(WhittedTracer(trace, whitted_direct()), kDown, 8, 8, 1, 0);
  const Image traced = render_image(PathTracer(trace, path()), kDown, 8, 8, 4, 0);
  for (std::size_t i = 0; i < whitted.pixels.size(); ++i) {
    EXPECT_NEAR(whitted.pixels[i].x, expected, 1e-5f);
    EXPECT_NEAR(traced.pixels[i].x, expected, 1e-5f);  // the bounces escape into no sky
  }
}

// Under a sky, a sun, an emitter and a block, the packets' image is one ray at a time's.
TEST(SkyTrace, PacketsDrawTheSkyAsOneRayAtATimeDoes) {
  Scene scene;
  const int white = add_material(&scene, glm::vec3(0.7f));
  const int emitter = add_material(&scene, glm::vec3(0.0f), glm::vec3(2.0f));
  add_quad(&scene, "floor", white, {-1, 0, -1}, {-1, 0, 1}, {1, 0, 1}, {1, 0, -1});
  add_solid_box(&scene, "block", white, {-0.3f, 0.0f, -0.3f}, {0.2f, 0.6f, 0.2f});
  add_quad(&scene, "lamp", emitter, {0.5f, 0.8f, 0.5f}, {0.7f, 0.8f, 0.5f}, {0.7f, 0.8f, 0.7f},
           {0.5f, 0.8f, 0.7f});
  scene.sky.model = SkyModel::overcast;
  scene.sky.sun = Sun{true, 120.0f, 40.0f, 1.0f};
  const TraceScene trace(scene);
  TraceParams params = whitted_direct();
  params.light_samples = 5;  // a 3 × 3 grid of the sky and the lamp
  const WhittedTracer tracer(trace, params);
  const Camera camera = looking({1.5f, 1.8f, 2.2f}, {0, 0.2f, 0}, {0, 1, 0}, 0.9f);
  constexpr int kWidth = 29, kHeight = 21;
  constexpr std::uint32_t kSeed = 3;
  RayCounts packet_counts, single_counts;
  const Image packets = render_image(tracer, camera, kWidth, kHeight, 1, kSeed, &packet_counts);
  const PinholeCamera cam(camera, kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      Sampler sampler(kSeed, static_cast<std::uint32_t>(y * kWidth + x), 0);
      const glm::vec3 one =
          tracer.radiance(cam.eye(), cam.direction(x + 0.5f, y + 0.5f), sampler, &single_counts);
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(packets.at(x, y)[c], one[c], 1e-5f * std::fabs(one[c]) + 1e-9f)
            << x << "," << y;
    }
  }
  EXPECT_EQ(packet_counts.shadow, single_counts.shadow);
  EXPECT_GT(packet_counts.shadow, 2u * kWidth * kHeight);
}

}  // namespace
}  // namespace radlab
