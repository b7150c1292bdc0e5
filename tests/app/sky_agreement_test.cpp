// The sky and sun agree between radiosity (the pipeline's solve), the Whitted tracer (direct
// light sampled, the solution's indirect part from its field) and the path tracer: the mean
// radiance of an open-topped box's floor, seen from high above through the opening.

#include <chrono>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "radiosity/sky_scenes.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {
namespace {

// The floor's middle [0.25, 0.75]², as a near-orthographic camera 20 above it sees it.
constexpr float kLo = 0.25f, kHi = 0.75f, kHeight = 20.0f;

Camera from_above() {
  Camera c;
  c.name = "above";
  c.eye = {0.5f, kHeight, 0.5f};
  c.target = {0.5f, 0.0f, 0.5f};
  c.up = {0.0f, 0.0f, 1.0f};
  c.yfov = 2.0f * std::atan(0.5f * (kHi - kLo) / kHeight);
  return c;
}

double image_mean(const Image& image) {
  double sum = 0.0;
  for (const glm::vec3& p : image.pixels) sum += p.x + p.y + p.z;
  return sum / (3.0 * static_cast<double>(image.pixels.size()));
}

struct FloorMeans {
  double radiosity = 0.0, whitted = 0.0, path = 0.0;
};

FloorMeans floor_means(const Sky& sky, float wall_rho) {
  Scene scene = testing::open_box(0.5f, glm::vec3(0.5f), glm::vec3(wall_rho));
  scene.sky = sky;
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::analytic;  // the box's inside is convex: exact
  options.meshing = {0.125f, 2};                      // element edges on the region's borders
  options.stop.tolerance = 1e-4;
  options.ambient = false;
  const RadiosityOutcome solved = solve_radiosity(scene, options, std::chrono::steady_clock::now());

  FloorMeans out;
  double area = 0.0;
  for (std::size_t i = 0; i < solved.mesh.elements.size(); ++i) {
    const Element& e = solved.mesh.elements[i];
    if (e.surface != 0 || e.center.x < kLo || e.center.x > kHi || e.center.z < kLo ||
        e.center.z > kHi)
      continue;
    const glm::dvec3 b = solved.shown[i];
    out.radiosity += (b.x + b.y + b.z) / 3.0 * e.area;
    area += e.area;
  }
  out.radiosity /= area * std::numbers::pi;  // exitance → radiance

  const Camera camera = from_above();
  const TraceScene two_pass(scene,
                            radiosity_field(solved.mesh, element_indirect(scene, options, solved)));
  TraceParams whitted;
  whitted.diffuse = DiffuseMode::radiosity;
  whitted.light_samples = 16;
  out.whitted = image_mean(render_image(WhittedTracer(two_pass, whitted), camera, 16, 16, 16, 1));
  const TraceScene plain(scene);
  TraceParams path;
  path.max_depth = 1 << 16;
  out.path = image_mean(render_image(PathTracer(plain, path), camera, 16, 16, 256, 2));
  return out;
}

TEST(SkyAgreement, RadiosityWhittedAndPathTracerSeeTheSameSkyAndSun) {
  Sky sky;
  sky.model = SkyModel::uniform;
  sky.sun = Sun{true, 30.0f, 70.0f, 1.0f};  // its walls' shadows fall outside the region
  for (float wall_rho : {0.0f, 0.5f}) {
    const FloorMeans m = floor_means(sky, wall_rho);
    std::printf("walls rho %.1f: floor radiance: radiosity %.4f, Whitted %.4f, path %.4f\n",
                wall_rho, m.radiosity, m.whitted, m.path);
    EXPECT_NEAR(m.whitted / m.path, 1.0, 0.02) << wall_rho;
    EXPECT_NEAR(m.radiosity / m.path, 1.0, 0.02) << wall_rho;
  }
  // The overcast sky, no sun, grey walls.
  Sky overcast;
  overcast.model = SkyModel::overcast;
  const FloorMeans m = floor_means(overcast, 0.5f);
  std::printf("overcast: floor radiance: radiosity %.4f, Whitted %.4f, path %.4f\n", m.radiosity,
              m.whitted, m.path);
  EXPECT_NEAR(m.whitted / m.path, 1.0, 0.02);
  EXPECT_NEAR(m.radiosity / m.path, 1.0, 0.02);
}

}  // namespace
}  // namespace radlab
