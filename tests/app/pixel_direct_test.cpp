// The vertex gather's split for the per-pixel direct light (DisplayMesh::light_weight): at
// every vertex the area lights' part of the total is ρ/π × their visible share × their exact
// unoccluded irradiance, the share exact where a light is wholly seen or wholly hidden; the
// correction it would make is probed where interpolation errs, and shrinks with the mesh.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numbers>

#include "app/pipeline/pixel_light_choice.h"
#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "app/pipeline/time_budget.h"
#include "gl/pixel_lights.h"
#include "radiosity/radiosity_result.h"
#include "radiosity/radiosity_test_scenes.h"
#include "raytrace/lights/direct_light.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;

constexpr float kRho = 0.5f;
constexpr float kRadiance = 10.0f;

// A 2 m × 2 m floor at z = 0 (ρ = 1/2) under a 0.5 m square light at z = 0.5 facing down;
// with `occluder`, a black 0.3 m plate at z = 0.25 under the light's centre.
Scene lit_floor(bool occluder) {
  Scene scene;
  const int floor = add_material(&scene, glm::vec3(kRho));
  const int light = add_material(&scene, glm::vec3(0.0f), glm::vec3(kRadiance));
  add_quad(&scene, "floor", floor, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  add_quad(&scene, "light", light, {-0.25f, -0.25f, 0.5f}, {-0.25f, 0.25f, 0.5f},
           {0.25f, 0.25f, 0.5f}, {0.25f, -0.25f, 0.5f});
  if (occluder) {
    const int black = add_material(&scene, glm::vec3(0.0f));
    // Facing down, seen from the floor; its top faces the light.
    add_quad(&scene, "plate", black, {-0.15f, -0.15f, 0.25f}, {-0.15f, 0.15f, 0.25f},
             {0.15f, 0.15f, 0.25f}, {0.15f, -0.15f, 0.25f});
  }
  return scene;
}

// The light's exact irradiance at a floor point, facing up.
float exact_irradiance(glm::vec3 p) {
  EmitterTriangle a, b;
  a.a = {-0.25f, -0.25f, 0.5f}, a.b = {-0.25f, 0.25f, 0.5f}, a.c = {0.25f, 0.25f, 0.5f};
  b.a = a.a, b.b = a.c, b.c = {0.25f, -0.25f, 0.5f};
  for (EmitterTriangle* t : {&a, &b}) {
    t->normal = {0.0f, 0.0f, -1.0f};
    t->radiance = glm::vec3(kRadiance);
  }
  const glm::vec3 up(0.0f, 0.0f, 1.0f);
  return (triangle_irradiance(a, p, up) + triangle_irradiance(b, p, up)).x;
}

struct Gathered {
  RadiosityOutcome solved;
  GatheredVertices vertices;
};

Gathered gather(const Scene& scene, float patch_size) {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.meshing.patch_size = patch_size;
  options.meshing.elements_per_patch = 1;
  Gathered g{solve_radiosity(scene, options, std::chrono::steady_clock::now()), {}};
  VertexGatherParams params;
  params.gather_rays = 16;
  params.light_samples = 16;
  g.vertices = gather_vertices(scene, g.solved.mesh, g.solved.shown,
                               element_indirect(scene, options, g.solved), params);
  return g;
}

bool on_floor(const RadiosityMesh& mesh, std::size_t i) { return mesh.positions[i].z == 0.0f; }

TEST(PixelDirect, AnUnoccludedFloorsVerticesCarryTheExactDirectLightAndAShareOfOne) {
  const Gathered g = gather(lit_floor(false), 0.5f);
  const GatheredVertices& v = g.vertices;
  ASSERT_EQ(v.lights.size(), 1u);  // the light's outline, one convex quad
  EXPECT_EQ(v.lights[0].polygon.size(), 4u);
  EXPECT_FLOAT_EQ(v.lights[0].normal.z, -1.0f);
  EXPECT_FLOAT_EQ(v.lights[0].radiance.x, kRadiance);
  int floor_vertices = 0;
  for (std::size_t i = 0; i < v.total.size(); ++i) {
    if (!on_floor(g.solved.mesh, i)) continue;
    ++floor_vertices;
    // Wholly seen: the share is 1 exactly, and the direct part Lambert's formula at the gather
    // point (1 % of the way into its elements: within 1 % of the vertex's value).
    EXPECT_FLOAT_EQ(v.area_weight[i].x, kRho * std::numbers::inv_pi_v<float>);
    const float expected =
        kRho * std::numbers::inv_pi_v<float> * exact_irradiance(g.solved.mesh.positions[i]);
    EXPECT_NEAR(v.area_direct[i].x, expected, 0.02f * expected + 1e-6f) << i;
    // The total holds it, and the little the black light and floor send back besides.
    EXPECT_GE(v.total[i].x + 1e-6f, v.area_direct[i].x);
  }
  EXPECT_EQ(floor_vertices, 25);  // a 5 × 5 grid of 0.5 m patches
}

TEST(PixelDirect, AShadowedVertexHasAShareOfZeroAndAPenumbraOneBetween) {
  const Gathered g = gather(lit_floor(true), 0.25f);
  const GatheredVertices& v = g.vertices;
  const float full = kRho * std::numbers::inv_pi_v<float>;
  bool umbra = false, penumbra = false;
  for (std::size_t i = 0; i < v.total.size(); ++i) {
    if (!on_floor(g.solved.mesh, i)) continue;
    const glm::vec3 p = g.solved.mesh.positions[i];
    const float share = v.area_weight[i].x / full;
    EXPECT_GE(share, 0.0f);
    EXPECT_LE(share, 1.0f);
    // The floor's centre sees none of the light past the plate (the plate's 0.3 m at half
    // the height hides the light's 0.5 m from a point under it up to 0.05 m off centre).
    if (std::abs(p.x) < 1e-4f && std::abs(p.y) < 1e-4f) {
      umbra = true;
      EXPECT_EQ(share, 0.0f);
      EXPECT_EQ(v.area_direct[i].x, 0.0f);
    }
    if (share > 0.05f && share < 0.95f) penumbra = true;
    // Out past the plate's shadow the light is wholly seen again.
    if (std::abs(p.x) >= 0.75f || std::abs(p.y) >= 0.75f) EXPECT_FLOAT_EQ(share, 1.0f) << i;
  }
  EXPECT_TRUE(umbra);
  EXPECT_TRUE(penumbra);
}

TEST(PixelDirect, TheCorrectionProbedShrinksAsTheMeshResolvesTheFalloff) {
  // On 1 m elements the light's falloff (10× from the centre to the corners) is far from
  // linear across each; on 0.125 m elements nearly so.
  const double coarse = gather(lit_floor(false), 1.0f).vertices.light_correction;
  const double fine = gather(lit_floor(false), 0.125f).vertices.light_correction;
  EXPECT_GT(coarse, 0.05) << "coarse " << coarse;
  EXPECT_LT(fine, 0.25 * coarse) << "fine " << fine << ", coarse " << coarse;
  EXPECT_GT(fine, 0.0);
}

TEST(PixelDirect, WithNothingInTheWayTracedSharesChangeNothingInTheProbe) {
  // Every share is 1 at the vertices and at the centres alike: the same correction.
  const Gathered g = gather(lit_floor(false), 0.5f);
  for (std::size_t i = 0; i < g.vertices.total.size(); ++i) {
    if (on_floor(g.solved.mesh, i))
      EXPECT_EQ(g.vertices.area_albedo[i].x, kRho * std::numbers::inv_pi_v<float>);
  }
  EXPECT_GT(g.vertices.light_correction, 0.0);
  EXPECT_EQ(g.vertices.light_correction_shadows, g.vertices.light_correction);
}

TEST(PixelDirect, TheProbeTracesTheShadowThatTheVerticesMiss) {
  // One 2 m element: its four corners see all of the light, its centre none of it (under the
  // plate). With the share traced there the correction takes away all of the corners'
  // interpolated direct light: |mean direct| / |mean shown|, the floor being the only element
  // with light (the plate is black, the light's own left out).
  const Gathered g = gather(lit_floor(true), 2.0f);
  const GatheredVertices& v = g.vertices;
  glm::vec3 direct(0.0f), shown(0.0f);
  int corners = 0;
  for (std::size_t i = 0; i < v.total.size(); ++i) {
    if (!on_floor(g.solved.mesh, i)) continue;
    EXPECT_EQ(v.area_weight[i].x, kRho * std::numbers::inv_pi_v<float>);  // wholly seen
    direct += v.area_direct[i];
    shown += v.total[i] - v.emission[i];
    ++corners;
  }
  ASSERT_EQ(corners, 4);
  EXPECT_NEAR(v.light_correction_shadows, glm::length(direct) / glm::length(shown),
              1e-5 * v.light_correction_shadows);
  // Without the traced share the centre keeps the corners' share of 1: the correction is the
  // falloff's alone, the light's exact irradiance under its centre against the corners' mean.
  const float centre = kRho * std::numbers::inv_pi_v<float> * exact_irradiance(glm::vec3(0.0f));
  EXPECT_NEAR(v.light_correction,
              glm::length(glm::vec3(centre) - direct / 4.0f) / glm::length(shown / 4.0f),
              1e-5 * v.light_correction);
}

TEST(PixelDirect, ShadowsPerPixelTakeTheirSamplesAndTimeOnlyWhereTheyFit) {
  // Without a time limit the samples asked for; with one, 256 where those take 5 % of S.
  EXPECT_EQ(pixel_shadow_samples_within(64, 0.0, 10.0), 64);
  EXPECT_EQ(pixel_shadow_samples_within(64, 4.0, 0.2), 256);
  EXPECT_EQ(pixel_shadow_samples_within(64, 1.0, 0.2), 64);
  EXPECT_EQ(pixel_shadow_samples_within(512, 4.0, 0.2), 512);
  // Their time: 15 % of S at most.
  EXPECT_TRUE(pixel_shadows_pay(0.15, 1.0));
  EXPECT_FALSE(pixel_shadows_pay(0.16, 1.0));
  EXPECT_TRUE(pixel_shadows_pay(10.0, 0.0));
  // Their predicted time grows with the triangles (the BVH), the pixels, lights and samples.
  const double base = predicted_pixel_shadow_seconds(36, 128 * 128, 1, 64);
  EXPECT_LT(base, predicted_pixel_shadow_seconds(1e6, 128 * 128, 1, 64));
  EXPECT_LT(base, predicted_pixel_shadow_seconds(36, 256 * 256, 1, 64));
  EXPECT_LT(base, predicted_pixel_shadow_seconds(36, 128 * 128, 2, 64));
  EXPECT_LT(base, predicted_pixel_shadow_seconds(36, 128 * 128, 1, 256));
  // The gain: what a correction takes away less what its time costs; with no limit, all of it.
  EXPECT_GT(light_correction_gain(0.02, 0.01, 1.0), light_correction_gain(0.01, 0.01, 1.0));
  EXPECT_GT(light_correction_gain(0.02, 0.01, 1.0), light_correction_gain(0.02, 0.05, 1.0));
  EXPECT_DOUBLE_EQ(light_correction_gain(0.02, 10.0, 0.0), 0.02 * 0.02 / (2 * 0.05));
  // Its sign is light_correction_pays'.
  EXPECT_EQ(light_correction_gain(0.011, 0.010, 0.25) > 0.0,
            light_correction_pays(0.011, 0.010, 0.25));
  EXPECT_EQ(light_correction_gain(0.009, 0.010, 0.25) > 0.0,
            light_correction_pays(0.009, 0.010, 0.25));
}

// Under a time limit the shadows' cost comes from a pilot of them on the scene and view (the
// occluded box's rays cost a third of the Cornell box's): its time scaled by the pixels and by
// the rays a pixel, a camera ray counted as kCameraRayInShadowRays shadow rays.
TEST(PixelDirect, ThePilotsTimeScalesByThePixelsAndTheRaysAPixel) {
  const long long quarter = 64 * 64, pixels = 128 * 128;
  const double c = kCameraRayInShadowRays;
  EXPECT_DOUBLE_EQ(pixel_shadow_seconds_from_pilot(0.001, quarter, 16, pixels, 1, 16), 0.004);
  EXPECT_DOUBLE_EQ(pixel_shadow_seconds_from_pilot(0.001, quarter, 16, pixels, 1, 64),
                   0.004 * (c + 64) / (c + 16));
  EXPECT_DOUBLE_EQ(pixel_shadow_seconds_from_pilot(0.001, quarter, 16, pixels, 2, 64),
                   0.004 * (c + 128) / (c + 32));
  EXPECT_DOUBLE_EQ(pixel_shadow_seconds_from_pilot(0.0, quarter, 16, pixels, 1, 64), 0.0);
}

PixelLightInputs choice_inputs(double time_limit) {
  PixelLightInputs in;
  in.falloff = 0.01;
  in.with_shadows = 0.03;
  in.time_limit = time_limit;
  in.correction_seconds = 0.010;
  in.shadow_seconds = [](int samples) { return 0.002 + 0.0005 * samples; };  // 34 ms at 64
  return in;
}

TEST(PixelDirect, TheChoiceTakesTheShadowsOnlyWhereTheyGainAndLeaveTheFrameItsSamples) {
  // No time limit: what was asked for.
  PixelLightChoice c = choose_pixel_light(choice_inputs(0.0));
  EXPECT_TRUE(c.direct && c.shadows);
  EXPECT_EQ(c.shadow_samples, 64);
  PixelLightInputs in = choice_inputs(0.0);
  in.shadows = false;
  c = choose_pixel_light(in);
  EXPECT_TRUE(c.direct && !c.shadows);
  in.direct = false;
  EXPECT_FALSE(choose_pixel_light(in).direct);
  // S = 1: 34 ms of shadows gain more than they cost (3 % corrected against 1 %).
  c = choose_pixel_light(choice_inputs(1.0));
  EXPECT_TRUE(c.direct && c.shadows);
  EXPECT_EQ(c.shadow_samples, 64);  // 256 would take 13 % of S
  EXPECT_DOUBLE_EQ(c.shadow_seconds, 0.034);
  // S = 4: 256 samples take 3 % of it.
  EXPECT_EQ(choose_pixel_light(choice_inputs(4.0)).shadow_samples, 256);
  // S = 0.2: 34 ms is 17 % of it, over 15 %; 32 samples take 18 ms, 9 %.
  in = choice_inputs(0.2);
  in.falloff = 0.02;
  c = choose_pixel_light(in);
  EXPECT_TRUE(c.direct && c.shadows);
  EXPECT_EQ(c.shadow_samples, 32);
  // S = 0.1: 18 % even so: the falloff's correction alone, which pays.
  in.time_limit = 0.1;
  in.falloff = 0.03;
  c = choose_pixel_light(in);
  EXPECT_TRUE(c.direct && !c.shadows);
  EXPECT_EQ(c.shadow_samples, 0);
  // Where the shadows correct no more than the falloff alone, they are left out.
  in = choice_inputs(1.0);
  in.with_shadows = in.falloff;
  EXPECT_FALSE(choose_pixel_light(in).shadows);
  // Where their time would cost the frame its samples a pixel: left out.
  in = choice_inputs(1.0);
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.02 ? 3 : 4, 32); };
  c = choose_pixel_light(in);
  EXPECT_TRUE(c.direct && !c.shadows);
  // ... or the emitters' edges theirs.
  in.frame_samples = [](double reserve) { return std::pair(4, reserve > 0.02 ? 0 : 32); };
  EXPECT_FALSE(choose_pixel_light(in).shadows);
  in.frame_samples = [](double) { return std::pair(4, 32); };
  EXPECT_TRUE(choose_pixel_light(in).shadows);
  // ... but not where the frame keeps enough of them (kEnoughFrameSamples, 4 × 4): down to
  // there the shadows gain more than the frame loses; below, less.
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.02 ? 8 : 12, 32); };
  EXPECT_TRUE(choose_pixel_light(in).shadows);
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.02 ? 4 : 8, 32); };
  EXPECT_TRUE(choose_pixel_light(in).shadows);
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.02 ? 3 : 8, 32); };
  EXPECT_FALSE(choose_pixel_light(in).shadows);
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.02 ? 8 : 12, 0); };
  EXPECT_TRUE(choose_pixel_light(in).shadows);
  in.frame_samples = [](double reserve) {
    return std::pair(reserve > 0.02 ? 8 : 12, reserve > 0.02 ? 16 : 32);
  };
  EXPECT_FALSE(choose_pixel_light(in).shadows);  // the edges' samples stay theirs
  // Where neither pays, no pass at all.
  in = choice_inputs(0.25);
  in.falloff = in.with_shadows = 0.001;
  EXPECT_FALSE(choose_pixel_light(in).direct);
}

// Where the shadows correct far more than the falloff alone (kShadowsOutweighTheirNoise), they
// may take the frame down to 2 x 2 (kFramesSamplesForOutweighingShadows), and take fewer samples
// than kFewestPixelShadowSamples rather than none.
TEST(PixelDirect, ShadowsThatOutweighTheirNoiseTakeFewerSamplesAndFrameSamplesRatherThanNone) {
  PixelLightInputs in = choice_inputs(1.0);
  in.falloff = 0.01;
  in.with_shadows = 0.01 + kShadowsOutweighTheirNoise;
  // 64 samples (34 ms) take a 3 x 3 frame to 2 x 2: that much they may.
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.02 ? 2 : 3, 32); };
  PixelLightChoice c = choose_pixel_light(in);
  EXPECT_TRUE(c.direct && c.shadows);
  EXPECT_EQ(c.shadow_samples, 64);
  // Not to 1 x 1: 32 (18 ms) and 16 (10 ms) would, 8 (6 ms) keep 2 x 2.
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.017 ? 1 : 2, 32); };
  c = choose_pixel_light(in);
  EXPECT_TRUE(c.direct && c.shadows);
  EXPECT_EQ(c.shadow_samples, 8);
  EXPECT_DOUBLE_EQ(c.shadow_seconds, 0.006);
  // Not below kFewestOutweighingShadowSamples: 4 samples (4 ms) would fit, 2 are never tried.
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.0141 ? 1 : 2, 32); };
  EXPECT_EQ(choose_pixel_light(in).shadow_samples, 4);
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.0135 ? 1 : 2, 32); };
  EXPECT_FALSE(choose_pixel_light(in).shadows);
  // Less than that much more: neither, as before (the frame not under 4 x 4, no fewer than 32).
  in.with_shadows = 0.01 + 0.9 * kShadowsOutweighTheirNoise;
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.02 ? 2 : 3, 32); };
  EXPECT_FALSE(choose_pixel_light(in).shadows);
  in.frame_samples = [](double reserve) { return std::pair(reserve > 0.017 ? 3 : 4, 32); };
  c = choose_pixel_light(in);
  EXPECT_TRUE(c.direct && !c.shadows);
}

TEST(PixelDirect, TheMeshCarriesTheSplitOnlyWhereAskedAndTheRendererCanDrawIt) {
  const Gathered g = gather(lit_floor(false), 0.5f);
  DisplayMesh mesh = radiosity_display_mesh(g.solved.mesh, g.solved.shown);
  EXPECT_TRUE(show_gathered_vertices(g.vertices, true, &mesh));
  EXPECT_EQ(mesh.colors, g.vertices.total);  // the colours keep the direct light
  EXPECT_EQ(mesh.light_weight, g.vertices.area_weight);
  EXPECT_EQ(mesh.light_direct, g.vertices.area_direct);
  EXPECT_EQ(mesh.light_albedo, g.vertices.area_albedo);  // what shares per pixel multiply
  EXPECT_EQ(mesh.lights.size(), 1u);
  EXPECT_TRUE(PixelLights::fits(mesh));

  EXPECT_FALSE(show_gathered_vertices(g.vertices, false, &mesh));
  EXPECT_EQ(mesh.colors, g.vertices.total);
  EXPECT_TRUE(mesh.lights.empty() && mesh.light_weight.empty() && mesh.light_direct.empty() &&
              mesh.light_albedo.empty());

  // More lights than scene.frag takes: the direct light stays at the vertices.
  GatheredVertices many = g.vertices;
  many.lights.assign(PixelLights::kMostLights + 1, many.lights[0]);
  EXPECT_FALSE(show_gathered_vertices(many, true, &mesh));
  EXPECT_TRUE(mesh.lights.empty());
}

TEST(PixelDirect, ThePassPaysWhereItCorrectsMoreThanItsTimeCosts) {
  // c > 5 % × √(seconds / S): at S = 0.25 a 10 ms pass needs 1 %, at S = 4 a quarter of that.
  EXPECT_TRUE(light_correction_pays(0.011, 0.010, 0.25));
  EXPECT_FALSE(light_correction_pays(0.009, 0.010, 0.25));
  EXPECT_TRUE(light_correction_pays(0.003, 0.010, 4.0));
  EXPECT_FALSE(light_correction_pays(0.002, 0.010, 4.0));
  EXPECT_TRUE(light_correction_pays(0.0001, 0.010, 0.0));  // no time limit: always
  EXPECT_FALSE(light_correction_pays(0.0, 0.010, 1.0));
  // Its predicted time grows with the triangles drawn.
  EXPECT_LT(predicted_light_correction_seconds(2000), predicted_light_correction_seconds(40000));
}

}  // namespace
}  // namespace radlab
