// Diffuse transmission in the tracers: a Lambertian transmission lobe τ/π into the far
// hemisphere (KHR_materials_diffuse_transmission), checked against Howell's closed form, and
// the two-sided diffuse field of a translucent surface.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "radiosity/howell_view_factors.h"
#include "radiosity/translucent_test_scenes.h"
#include "raytrace/trace_scene.h"
#include "raytrace/trace_test_scenes.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;
using testing::add_translucent;

constexpr float kRho = 0.2f, kTau = 0.7f, kRadiance = 2.0f, kSize = 0.5f, kHeight = 0.5f;

// A wide translucent sheet in z = 0 (front up) under a square emitter kSize across, kHeight
// above its centre, facing down; nothing else. The centre of the sheet receives
// H = π L F, F = 4 · B-3(kSize/2, kSize/2, kHeight), on its front only: it shows ρ L F from
// above and τ L F from below.
Scene sheet_under_a_lamp() {
  Scene scene;
  const int paper = add_translucent(&scene, kRho, kTau);
  const int lamp = add_material(&scene, glm::vec3(0.0f), glm::vec3(kRadiance));
  add_quad(&scene, "sheet", paper, {-2, -2, 0}, {2, -2, 0}, {2, 2, 0}, {-2, 2, 0});
  const float h = kSize / 2;
  add_quad(&scene, "lamp", lamp, {-h, -h, kHeight}, {-h, h, kHeight}, {h, h, kHeight},
           {h, -h, kHeight});
  return scene;
}

double lamp_factor() { return 4.0 * testing::point_under_corner(kSize / 2, kSize / 2, kHeight); }

glm::vec3 mean_radiance(const Integrator& tracer, glm::vec3 origin, glm::vec3 direction,
                        int samples) {
  glm::vec3 sum(0.0f);
  RayCounts counts;
  for (int k = 0; k < samples; ++k) {
    Sampler sampler(3, 0, static_cast<std::uint32_t>(k));
    sum += tracer.radiance(origin, direction, sampler, &counts);
  }
  return sum / static_cast<float>(samples);
}

// A field over a square sheet's two sides (as the radiosity mesh's two layers): `front` on the
// side its normal faces, `back` on the other, each side's triangles wound its own way.
DiffuseField two_sided_field(const Surface& sheet, float front, float back) {
  DiffuseField field;
  for (int side = 0; side < 2; ++side) {
    for (const glm::vec3& p : sheet.positions) field.positions.push_back(p);
    field.vertex_radiance.resize(field.positions.size(), glm::vec3(side == 0 ? front : back));
  }
  field.triangles = {{0, 1, 2}, {0, 2, 3}, {4, 6, 5}, {4, 7, 6}};
  field.triangle_surface.assign(4, 0);
  field.triangle_back = {0, 0, 1, 1};
  return field;
}

TEST(DiffuseTransmissionTrace, WhittedLightsTheFarSideThroughTau) {
  const Scene scene = sheet_under_a_lamp();
  const TraceScene trace(scene);
  TraceParams params;
  params.diffuse = DiffuseMode::direct;  // no ambient: direct light alone, exact here
  const WhittedTracer tracer(trace, params);
  const double f = lamp_factor();
  const glm::vec3 below = mean_radiance(tracer, {0, 0, -1}, {0, 0, 1}, 16);
  const glm::vec3 above = mean_radiance(tracer, {0.001f, 0, 0.2f}, {0, 0, -1}, 16);
  EXPECT_NEAR(below.x / (kTau * kRadiance * f), 1.0, 1e-3);
  EXPECT_NEAR(above.x / (kRho * kRadiance * f), 1.0, 1e-3);
}

TEST(DiffuseTransmissionTrace, PathTracerTransmitsIntoTheFarHemisphere) {
  const Scene scene = sheet_under_a_lamp();
  const TraceScene trace(scene);
  TraceParams params;
  const PathTracer tracer(trace, params);
  const double f = lamp_factor();
  const glm::vec3 below = mean_radiance(tracer, {0, 0, -1}, {0, 0, 1}, 8192);
  EXPECT_NEAR(below.x / (kTau * kRadiance * f), 1.0, 0.03);
}

// A translucent surface's field has a value on each side; the tracers read the side they see.
TEST(DiffuseTransmissionTrace, TheFieldHasAValueOnEachSide) {
  Scene scene;
  const int paper = add_translucent(&scene, kRho, kTau);
  add_quad(&scene, "sheet", paper, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  const TraceScene trace(scene, two_sided_field(scene.surfaces[0], 1.0f, 3.0f));
  TraceParams params;
  params.diffuse = DiffuseMode::gouraud;
  const WhittedTracer tracer(trace, params);
  EXPECT_NEAR(mean_radiance(tracer, {0.1f, 0.2f, 1}, {0, 0, -1}, 1).x, 1.0f, 1e-5f);
  EXPECT_NEAR(mean_radiance(tracer, {0.1f, 0.2f, -1}, {0, 0, 1}, 1).x, 3.0f, 1e-5f);
}

// The two-pass view (DiffuseMode::radiosity): each side shows its own field value (the indirect
// light, its far side's τ share included) plus the direct light of its own side through ρ and
// of the far side through τ, by shadow rays.
TEST(DiffuseTransmissionTrace, TwoPassViewAddsEachSidesFieldToTheDirectLight) {
  const Scene scene = sheet_under_a_lamp();
  const TraceScene trace(scene, two_sided_field(scene.surfaces[0], 0.25f, 0.5f));
  TraceParams params;
  params.diffuse = DiffuseMode::radiosity;
  const WhittedTracer tracer(trace, params);
  const double f = lamp_factor();
  const glm::vec3 below = mean_radiance(tracer, {0, 0, -1}, {0, 0, 1}, 16);
  const glm::vec3 above = mean_radiance(tracer, {0.001f, 0, 0.2f}, {0, 0, -1}, 16);
  EXPECT_NEAR(below.x / (kTau * kRadiance * f + 0.5), 1.0, 1e-3);
  EXPECT_NEAR(above.x / (kRho * kRadiance * f + 0.25), 1.0, 1e-3);
}

}  // namespace
}  // namespace radlab
