// time_budget's chooser looks at the scene: what it picks for a scene of a few large polygons
// and for a model of thousands of small triangles at the same budget.

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "app/pipeline/pixel_light_choice.h"
#include "app/pipeline/time_budget.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/scene_loader.h"

namespace radlab {
namespace {

std::string choice_for(const std::string& asset, double seconds, RadiosityOptions* radiosity) {
  const Scene scene = load_scene(std::string(RADLAB_ASSETS_DIR) + "/" + asset, nullptr);
  TraceParams trace;
  return choose_for_time_limit(scene, RenderMode::radiosity, seconds, radiosity, &trace);
}

// Between S = 1.2 and 2.5 the Cornell box (32 triangles) converges at 4x4 elements and wins
// there (2.26 % at S = 1.6 against 2.75 % with 6x6); the teapot box (6 332) wants 6x6 (1.98 %
// against 5.0 %). Below and above that range both get the same rows.
TEST(TimeBudget, GivesAFewLargePolygonsCoarserElementsThanAModel) {
  RadiosityOptions cornell, teapot;
  EXPECT_EQ(choice_for("cornell_box.gltf", 1.6, &cornell).rfind("4x4 elements, 4 shadow rays", 0),
            0u);
  EXPECT_EQ(cornell.meshing.elements_per_patch, 4);
  EXPECT_EQ(cornell.shadow_rays, 4);
  EXPECT_EQ(choice_for("teapot_box.glb", 1.6, &teapot).rfind("6x6 elements, 4 shadow rays", 0), 0u);
  EXPECT_EQ(teapot.meshing.elements_per_patch, 6);
  for (double seconds : {1.0, 3.0}) {
    RadiosityOptions a, b;
    choice_for("cornell_box.gltf", seconds, &a);
    choice_for("teapot_box.glb", seconds, &b);
    EXPECT_EQ(a.meshing.elements_per_patch, b.meshing.elements_per_patch) << seconds;
    EXPECT_EQ(a.shadow_rays, b.shadow_rays) << seconds;
  }
}

// The rows were measured on the Cornell box, whose few vertices always leave the gather rays
// to spare: where a model's would be left fewer than 24 a vertex and pass, its Gouraud view
// takes the row one coarser (the sphere box at S = 0.75: 16-20 rays at 4x4, 28 at 3x3; 2.8-2.9
// -> 1.9-2.2 %). The Cornell box keeps its row, and the traced view (whose gather a sample
// wants fewer rays a vertex) its own.
TEST(TimeBudget, AModelsGouraudViewTakesACoarserRowWhereItsGatherWouldStarve) {
  RadiosityOptions cornell, sphere, traced;
  choice_for("cornell_box.gltf", 0.75, &cornell);
  const std::string chosen = choice_for("sphere_box.glb", 0.75, &sphere);
  EXPECT_EQ(cornell.meshing.elements_per_patch, 4);
  EXPECT_EQ(sphere.meshing.elements_per_patch, 3) << chosen;
  EXPECT_GE(sphere.vertex_gather_rays, 24) << chosen;
  EXPECT_EQ(sphere.vertex_gather_passes, 2) << chosen;
  const Scene scene = load_scene(std::string(RADLAB_ASSETS_DIR) + "/sphere_box.glb", nullptr);
  TraceParams trace;
  choose_for_time_limit(scene, RenderMode::raytrace, 2.25, &traced, &trace);
  EXPECT_EQ(traced.meshing.elements_per_patch, 4);  // the 0.75 s solve's own row
  // Where the row's gather has its rays, nothing moves: S = 1's 4x4 on the sphere box.
  RadiosityOptions at_one;
  choice_for("sphere_box.glb", 1.0, &at_one);
  EXPECT_EQ(at_one.meshing.elements_per_patch, 4);
}

// Before the default patches' first row (3x3) steps to the coarse patches for want of rays,
// it gives up its second pass where one keeps 24: the occluded box at S = 0.4 had gone to
// the coarse row (14.8 %) past S = 0.35's 3x3 row (9.4 %). At S = 0.25 one pass would not
// have them either, and the coarse row it takes.
TEST(TimeBudget, TheFirstDefaultRowGivesUpItsSecondPassBeforeTheCoarsePatches) {
  for (double seconds : {0.35, 0.4}) {
    RadiosityOptions occluded;
    const std::string chosen = choice_for("occluded_box.glb", seconds, &occluded);
    EXPECT_EQ(chosen.rfind("3x3 elements", 0), 0u) << seconds << ": " << chosen;
    EXPECT_EQ(occluded.vertex_gather_passes, 1) << chosen;
    EXPECT_GE(occluded.vertex_gather_rays, 24) << chosen;
  }
  RadiosityOptions lowest;
  const std::string chosen = choice_for("occluded_box.glb", 0.25, &lowest);
  EXPECT_EQ(chosen.rfind("coarse patches", 0), 0u) << chosen;
}

// The Gouraud view's vertices keep 16 light samples a light however many the time would buy
// (their direct light is drawn per pixel instead; the time goes to the gather's rays), where
// the traced view, whose field their direct light is, keeps the plan's: the Cornell box's
// 1 300 vertices at S = 1 are planned 64.
TEST(TimeBudget, TheGouraudViewsVerticesKeepSixteenLightSamplesTheTracedViewsThePlans) {
  RadiosityOptions gouraud, traced;
  const std::string chosen = choice_for("cornell_box.gltf", 1.0, &gouraud);
  EXPECT_EQ(gouraud.vertex_gather_light_samples, 16) << chosen;
  const Scene scene = load_scene(std::string(RADLAB_ASSETS_DIR) + "/cornell_box.gltf", nullptr);
  TraceParams trace;
  const std::string traced_choice =
      choose_for_time_limit(scene, RenderMode::raytrace, 3.0, &traced, &trace);
  EXPECT_GT(traced.vertex_gather_light_samples, 16) << traced_choice;
}

// Two gather passes from the lowest budgets, but only where each keeps 16 rays a vertex: the
// Cornell box's 1 300 vertices at S = 0.25 get two passes of about 70, the sphere box's 4 900
// one pass of all its rays (two of 7-9 had lost to one of 14-17 by 5.8 against 15.5 %).
TEST(TimeBudget, SplitsTheGatherInTwoPassesOnlyWhereEachKeepsSixteenRays) {
  for (double seconds : {0.25, 0.5}) {
    RadiosityOptions cornell, sphere;
    choice_for("cornell_box.gltf", seconds, &cornell);
    const std::string chosen = choice_for("sphere_box.glb", seconds, &sphere);
    EXPECT_EQ(cornell.vertex_gather_passes, 2) << seconds;
    EXPECT_GE(cornell.vertex_gather_rays, 16) << seconds;
    EXPECT_EQ(sphere.vertex_gather_passes, 1) << seconds;
    EXPECT_GE(sphere.vertex_gather_rays, 4) << seconds;
    EXPECT_LT(sphere.vertex_gather_rays, 32) << seconds;  // two passes of 16 would not fit
    EXPECT_NE(chosen.find("1 pass)"), std::string::npos) << chosen;
  }
}

TEST(TimeBudget, TheCoarseRowsSecondPassMayComeBackAndItsCutPatchesShootByElement) {
  // The sphere box's coarse row plans one pass (too few rays for two): its gather may still
  // take the second. The Cornell box plans both; the next row (default patches) keeps one;
  // the traced view plans its own.
  RadiosityOptions sphere, cornell, next, traced;
  choice_for("sphere_box.glb", 0.25, &sphere);
  EXPECT_EQ(sphere.vertex_gather_passes, 1);
  EXPECT_EQ(sphere.vertex_gather_most_passes, 2);
  choice_for("cornell_box.gltf", 0.25, &cornell);
  EXPECT_EQ(cornell.vertex_gather_passes, 2);
  EXPECT_EQ(cornell.vertex_gather_most_passes, 0);
  EXPECT_EQ(choice_for("sphere_box.glb", 0.5, &next).rfind("3x3 elements", 0), 0u);
  EXPECT_EQ(next.vertex_gather_most_passes, 0);
  // The coarse row's patches that other geometry cuts shoot from each element; the default
  // patches' do not.
  EXPECT_TRUE(sphere.crossed_patches_by_element);
  EXPECT_TRUE(cornell.crossed_patches_by_element);
  EXPECT_FALSE(next.crossed_patches_by_element);
  const Scene sphere_box = load_scene(std::string(RADLAB_ASSETS_DIR) + "/sphere_box.glb", nullptr);
  TraceParams trace;
  choose_for_time_limit(sphere_box, RenderMode::raytrace, 0.25, &traced, &trace, true, true);
  EXPECT_EQ(traced.vertex_gather_most_passes, 0);
}

TEST(TimeBudget, TheGouraudViewOvershootsOnTheDefaultPatchesRowsToFivePercentWhereAllowed) {
  const Scene teapot = load_scene(std::string(RADLAB_ASSETS_DIR) + "/teapot_box.glb", nullptr);
  auto overshoots = [&](double seconds, RenderMode mode, bool allowed, std::string* choice) {
    RadiosityOptions radiosity;
    TraceParams trace;
    *choice =
        choose_for_time_limit(teapot, mode, seconds, &radiosity, &trace, false, false, allowed);
    return radiosity.solver.overshooting;
  };
  std::string choice;
  for (double seconds : {0.75, 1.0}) {
    EXPECT_TRUE(overshoots(seconds, RenderMode::radiosity, true, &choice)) << seconds;
    EXPECT_NE(choice.find("to 5 %"), std::string::npos) << choice;
    EXPECT_NE(choice.find(", overshooting"), std::string::npos) << choice;
    // Not where --overshooting was given (off), nor in the traced view.
    EXPECT_FALSE(overshoots(seconds, RenderMode::radiosity, false, &choice)) << seconds;
    EXPECT_EQ(choice.find("overshooting"), std::string::npos) << choice;
    EXPECT_FALSE(overshoots(seconds, RenderMode::raytrace, true, &choice)) << seconds;
  }
  // Nor on the coarse patches' row, nor on the rows to 1 %.
  EXPECT_FALSE(overshoots(0.25, RenderMode::radiosity, true, &choice));
  EXPECT_NE(choice.find("coarse patches"), std::string::npos) << choice;
  EXPECT_FALSE(overshoots(2.0, RenderMode::radiosity, true, &choice));
  EXPECT_NE(choice.find("to 1 %"), std::string::npos) << choice;
}

// After the gather: the frame's samples and the emitters' edges, over budgets from 10 ms to 2 s
// (the Cornell box's 2 000 triangles drawn, and a model's 30 000; a light's 208 pixels). The
// edges always come finer than the frame, never at the price of a frame of 3 × 3 or more taken
// to one sample a pixel, and always where they fit beside a frame that has 2 × 2 or more left
// (4 × 4 without them lost to 3 × 3 with them on every scene, 3 × 3 without them to 2 × 2 with
// them on the Cornell box by 38 against 5 %) or that had fewer than 3 × 3 anyway (2 × 2 puts a
// light's edge at half coverage).
// Both renderers' frames (GL's, and the camera rays' with their own prices) are planned alike.
class TimeBudgetFrame : public ::testing::TestWithParam<FrameRenderer> {};

TEST_P(TimeBudgetFrame, PlansTheEdgesBeforeAFrameOfThreeByThreeButNotAtThePriceOfOneSample) {
  const FrameRenderer r = GetParam();
  const long long pixels = 208;
  int two_by_two_gave_way = 0, four_by_four_gave_way = 0, three_by_three_gave_way = 0,
      three_by_three_kept = 0;
  for (double drawn : {2000.0, 30000.0}) {
    // Nothing kept for the edges before the gather, or their 32 × 32 kept.
    for (double reserved : {0.0, predicted_refine_seconds(drawn, 32, pixels, r)}) {
      for (double left = 0.01; left < 2.0; left *= 1.02) {
        const FramePlan none = plan_frame_within(drawn, left, 1, 0, 0.0, 128, 128, r);
        EXPECT_EQ(none.edge_supersample, 0);
        EXPECT_EQ(none.supersample,
                  std::max(supersample_within(drawn, 0.75 * left, 128, 128, 16, r),
                           supersample_within(drawn, left, 128, 128, 1, r)));
        const FramePlan plan = plan_frame_within(drawn, left, 1, pixels, reserved, 128, 128, r);
        if (plan.edge_supersample == 0) {
          EXPECT_EQ(plan.supersample, none.supersample) << left;
          const double for_edges = std::max(0.25 * left, std::min(left, reserved));
          const bool fit =
              light_edge_supersample_within(drawn, for_edges, pixels, 1, r) > none.supersample;
          if (fit && none.supersample >= 3) ++three_by_three_kept;
          continue;
        }
        EXPECT_GT(plan.edge_supersample, plan.supersample) << left;
        EXPECT_LE(plan.supersample, none.supersample) << left;
        EXPECT_FALSE(none.supersample >= 3 && plan.supersample < 2) << left;
        EXPECT_LE(predicted_refine_seconds(drawn, plan.edge_supersample, pixels, r), left) << left;
        if (none.supersample == 2 && plan.supersample < 2) ++two_by_two_gave_way;
        if (none.supersample == 3 && plan.supersample == 2) ++three_by_three_gave_way;
        if (none.supersample == 4 && plan.supersample == 3) ++four_by_four_gave_way;
      }
    }
  }
  EXPECT_GT(two_by_two_gave_way, 0);
  EXPECT_GT(three_by_three_gave_way, 0);
  EXPECT_GT(four_by_four_gave_way, 0);
  EXPECT_GT(three_by_three_kept, 0);
  const double drawn = 2000.0;
  // Kept back before the gather, the reserve stays the edges' even where a quarter of what is
  // left would not hold them.
  const double s32 = predicted_refine_seconds(drawn, 32, pixels, r);
  int reserve_kept_them = 0;
  for (double left = s32; left < 4.0 * s32; left *= 1.05) {
    const int with = plan_frame_within(drawn, left, 1, pixels, s32, 128, 128, r).edge_supersample;
    const int without =
        plan_frame_within(drawn, left, 1, pixels, 0.0, 128, 128, r).edge_supersample;
    if (with == 32 && without < 32) ++reserve_kept_them;
  }
  EXPECT_GT(reserve_kept_them, 0);
}

INSTANTIATE_TEST_SUITE_P(BothRenderers, TimeBudgetFrame,
                         ::testing::Values(FrameRenderer::opengl, FrameRenderer::embree));

// The camera rays' frame: one ray a sample, the edges' as the frame's, no draws (GL's c2 and
// c5 terms), no teardown of a context at the exit.
TEST(TimeBudget, PricesTheRaysFrameBySamplesAndItsBvh) {
  const double drawn = 2000.0;
  const long long pixels = 208;
  const RenderCostTerms t =
      render_cost_terms(drawn, 4, 128, 128, 32, pixels, FrameRenderer::embree);
  const double samples = 128.0 * 128.0 * 16.0 + 208.0 * 32.0 * 32.0;
  EXPECT_EQ(t[0], 1.0);
  EXPECT_EQ(t[1], drawn);
  EXPECT_EQ(t[2], 0.0);
  EXPECT_EQ(t[3], samples);
  EXPECT_EQ(t[5], 0.0);
  const RenderCostTerms& c = render_cost_coefficients(FrameRenderer::embree);
  EXPECT_NEAR(
      predicted_render_seconds(drawn, 4, 128, 128, FrameRenderer::embree),
      c[0] + c[1] * drawn + c[3] * 128.0 * 128.0 * 16.0 + c[4] * 128.0 * 128.0 * 16.0 * drawn,
      1e-12);
  // The edges' cost is their samples' alone, at the frame's price: GL's windows cost a third.
  const double edges = predicted_refine_seconds(drawn, 32, pixels, FrameRenderer::embree);
  EXPECT_NEAR(edges, (c[3] + c[4] * drawn) * 208.0 * 32.0 * 32.0, 1e-12);
  const RenderCostTerms gl = render_cost_terms(drawn, 4, 128, 128, 32, pixels);
  EXPECT_LT(gl[3], t[3]);
  EXPECT_LT(exit_margin_seconds(0.25, FrameRenderer::embree), exit_margin_seconds(0.25));
}

// The view under --time-limit alone: the Gouraud view while a light shows and S is short
// (its light's edge drawn again at 32 × 32 samples wins there), the ray-traced one from 8 s,
// where the mesh's error is what is left, or wherever no light shows.
TEST(TimeBudget, TracesFromEightSecondsOrWhereNoLightShows) {
  for (double s : {0.25, 1.0, 4.0, 7.9})
    EXPECT_EQ(view_for_time_limit(true, s), RenderMode::radiosity) << s;
  for (double s : {8.0, 16.0, 60.0}) EXPECT_EQ(view_for_time_limit(true, s), RenderMode::raytrace);
  for (double s : {0.25, 1.0, 16.0}) EXPECT_EQ(view_for_time_limit(false, s), RenderMode::raytrace);
}

// A model (over 1 000 triangles) traces from 1.2 s, where its mesh's elements, each over many
// small triangles, blur more than a few samples a pixel do; and its traced view gathers a ray
// a sample at every S, where the Cornell box's (32 triangles) waits for 3 s.
TEST(TimeBudget, AModelTracesFromOnePointTwoSecondsWithAFinalGatherOfFourRaysASample) {
  for (double s : {0.25, 1.0, 1.1})
    EXPECT_EQ(view_for_time_limit(true, s, true), RenderMode::radiosity) << s;
  for (double s : {1.2, 4.0, 16.0})
    EXPECT_EQ(view_for_time_limit(true, s, true), RenderMode::raytrace) << s;
  EXPECT_EQ(view_for_time_limit(true, 4.0, false), RenderMode::radiosity);
  const Scene cornell = load_scene(std::string(RADLAB_ASSETS_DIR) + "/cornell_box.gltf", nullptr);
  const Scene teapot = load_scene(std::string(RADLAB_ASSETS_DIR) + "/teapot_box.glb", nullptr);
  EXPECT_FALSE(is_model(cornell));
  EXPECT_TRUE(is_model(teapot));
  for (double s : {0.5, 2.0}) {
    RadiosityOptions radiosity;
    TraceParams few, model;
    choose_for_time_limit(cornell, RenderMode::raytrace, s, &radiosity, &few, true);
    const std::string choice =
        choose_for_time_limit(teapot, RenderMode::raytrace, s, &radiosity, &model, true);
    EXPECT_EQ(few.diffuse, DiffuseMode::radiosity) << s;
    EXPECT_EQ(model.diffuse, DiffuseMode::gather) << s;
    EXPECT_EQ(few.gather_rays, 1) << s;
    EXPECT_EQ(model.gather_rays, 1) << s;  // --gather-rays given (choose_gather_rays false)
    EXPECT_NE(choice.find("with a final gather a sample"), std::string::npos) << choice;
    TraceParams chosen;
    const std::string rays =
        choose_for_time_limit(teapot, RenderMode::raytrace, s, &radiosity, &chosen, true, true);
    EXPECT_EQ(chosen.diffuse, DiffuseMode::gather) << s;
    EXPECT_EQ(chosen.gather_rays, kModelGatherRays) << s;
    EXPECT_NE(rays.find("with a final gather of 4 rays a sample"), std::string::npos) << rays;
    // --diffuse given: what it asked for.
    TraceParams asked;
    asked.diffuse = DiffuseMode::radiosity;
    choose_for_time_limit(teapot, RenderMode::raytrace, s, &radiosity, &asked, false);
    EXPECT_EQ(asked.diffuse, DiffuseMode::radiosity) << s;
  }
  RadiosityOptions radiosity;
  TraceParams later;
  choose_for_time_limit(cornell, RenderMode::raytrace, 3.0, &radiosity, &later, true, true);
  EXPECT_EQ(later.diffuse, DiffuseMode::gather);
  EXPECT_EQ(later.gather_rays, 1);  // the Cornell box's light's edge wants camera samples
}

// The traced view reads the solve only where its gathers land: its coarsest row shoots from
// patches of the default size, one element each, where a coarse patch's mean went to what
// surrounds its dark part (the furnished room 2.5 % too dark at any samples); the Gouraud view
// keeps the coarse patches' 4x4 elements. Below 1.2 s the traced view's gathers come from an
// irradiance cache, and a vertex gather of fewer than 8 rays a vertex under it only adds noise.
TEST(TimeBudget, TheTracedViewsCoarsestRowShootsFromDefaultPatchesOfOneElement) {
  const Scene room = load_scene(std::string(RADLAB_ASSETS_DIR) + "/furnished_room.glb", nullptr);
  RadiosityOptions gouraud;
  TraceParams trace;
  for (double s : {0.5, 1.0}) {
    RadiosityOptions traced;
    const std::string choice =
        choose_for_time_limit(room, RenderMode::raytrace, s, &traced, &trace, true, true);
    EXPECT_EQ(traced.meshing.elements_per_patch, 1) << choice;
    EXPECT_FLOAT_EQ(traced.meshing.patch_size, default_patch_size(room)) << choice;
    EXPECT_EQ(traced.vertex_gather_rays, 0) << choice;
  }
  choose_for_time_limit(room, RenderMode::radiosity, 0.25, &gouraud, &trace);
  EXPECT_EQ(gouraud.meshing.elements_per_patch, 4);
  EXPECT_FLOAT_EQ(gouraud.meshing.patch_size, 2.0f * default_patch_size(room));
  // Where a vertex gather fits on it (the occluded box's 2 038 triangles), the gathered field
  // would have only the one element a patch: the coarse row's 4x4 instead.
  const Scene box = load_scene(std::string(RADLAB_ASSETS_DIR) + "/occluded_box.glb", nullptr);
  RadiosityOptions gathered;
  const std::string c =
      choose_for_time_limit(box, RenderMode::raytrace, 0.75, &gathered, &trace, true, true);
  EXPECT_GT(gathered.vertex_gather_rays, 0) << c;
  EXPECT_EQ(gathered.meshing.elements_per_patch, 4) << c;
  for (double s : {0.75, 1.0}) {
    RadiosityOptions cached;
    const std::string c =
        choose_for_time_limit(room, RenderMode::raytrace, s, &cached, &trace, true, true);
    EXPECT_TRUE(cached.vertex_gather_rays == 0 || cached.vertex_gather_rays >= 8) << c;
  }
}

// The traced view's first pass decides on an irradiance cache: the gather rays a pixel that the
// passes the time leaves would come to (gather rays a sample rounded up to a square), under 128.
TEST(TimeBudget, AnIrradianceCachePaysWhereThePassesWouldLeaveAPixelFewGatherRays) {
  // 0.03 s a pass, 0.27 s left: 10 passes of 4 rays.
  EXPECT_DOUBLE_EQ(predicted_gather_rays_a_pixel(0.03, 0.27, 4), 40.0);
  EXPECT_DOUBLE_EQ(predicted_gather_rays_a_pixel(0.03, 0.27, 3), 40.0);  // 3 rays are 2 x 2
  EXPECT_TRUE(irradiance_cache_pays(0.03, 0.27, 4));
  EXPECT_FALSE(irradiance_cache_pays(0.003, 0.27, 4));  // 364 rays a pixel
  EXPECT_FALSE(irradiance_cache_pays(0.03, 0.0, 4));    // the first pass is the image
  EXPECT_FALSE(irradiance_cache_pays(0.03, -0.1, 4));
}

// A model of `n` small triangles scattered over a room-sized square, each its own patch.
Scene many_small_triangles(int n) {
  Scene scene;
  scene.materials.push_back(Material{});
  Surface s;
  s.name = "grid";
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n))));
  for (int i = 0; i < n; ++i) {
    const float x = static_cast<float>(i % side) / side, y = static_cast<float>(i / side) / side;
    const auto v = static_cast<unsigned>(s.positions.size());
    s.positions.insert(s.positions.end(),
                       {{x, y, 0.0f}, {x + 0.2f / side, y, 0.0f}, {x, y + 0.2f / side, 0.0f}});
    s.triangles.emplace_back(v, v + 1, v + 2);
  }
  s.normals.assign(s.positions.size(), glm::vec3(0.0f, 0.0f, 1.0f));
  scene.surfaces.push_back(s);
  return scene;
}

// Meshing a model of a million small triangles took longer than S itself (an object grid at
// S = 1: 1.13 s of a 2.6 s run): where even the coarsest mesh takes over a third of S, no
// radiosity is chosen; a model a tenth as large keeps it from a third of the time.
TEST(TimeBudget, LeavesOutTheRadiosityWhereEvenItsCoarsestMeshTakesOverAThirdOfS) {
  const Scene model = many_small_triangles(100000);
  const double mesh = predicted_coarsest_mesh_seconds(model);
  EXPECT_GT(mesh, 0.1);  // at least a µs an element, one element a triangle
  EXPECT_FALSE(radiosity_fits_time_limit(model, 0.25));
  EXPECT_FALSE(radiosity_fits_time_limit(model, 2.9 * mesh));
  EXPECT_TRUE(radiosity_fits_time_limit(model, 3.1 * mesh));
  const Scene smaller = many_small_triangles(10000);
  EXPECT_NEAR(predicted_coarsest_mesh_seconds(smaller), mesh / 10.0, 0.01 * mesh);
  EXPECT_TRUE(radiosity_fits_time_limit(smaller, 0.25));
  const Scene cornell = load_scene(std::string(RADLAB_ASSETS_DIR) + "/cornell_box.gltf", nullptr);
  EXPECT_TRUE(radiosity_fits_time_limit(cornell, 0.05));
  // --mode raytrace under that S: the exact direct light and an ambient term, no field; with
  // --diffuse given, what it asked for.
  RadiosityOptions radiosity;
  TraceParams trace;
  const std::string choice =
      choose_for_time_limit(model, RenderMode::raytrace, 0.25, &radiosity, &trace, true);
  EXPECT_EQ(choice.rfind("direct light and an ambient term", 0), 0u) << choice;
  EXPECT_EQ(trace.diffuse, DiffuseMode::direct);
  EXPECT_EQ(radiosity.vertex_gather_rays, 0);
  TraceParams asked;
  asked.diffuse = DiffuseMode::radiosity;
  choose_for_time_limit(model, RenderMode::raytrace, 0.25, &radiosity, &asked, false);
  EXPECT_EQ(asked.diffuse, DiffuseMode::radiosity);
  // With time for the mesh, the field again.
  TraceParams later;
  choose_for_time_limit(model, RenderMode::raytrace, 4.0 * mesh, &radiosity, &later, true);
  // (a model's traced view gathers a ray a sample over it, or reads it where the rays land)
  EXPECT_TRUE(later.diffuse == DiffuseMode::gather || later.diffuse == DiffuseMode::radiosity);
}

// What follows the Gouraud view's gather could still use beyond its plan: the frame from its
// planned samples to 16 × 16, the edges from their reserve to 32 × 32, and the per-pixel light
// (its pass, and its shadows at 64 samples but no more than their share of S).
TEST(TimeBudget, WhatFollowsTheGatherCouldUseIsTheFramesRoomToItsCapAndThePixelLights) {
  const Scene cornell = load_scene(std::string(RADLAB_ASSETS_DIR) + "/cornell_box.gltf", nullptr);
  const double drawn = 2000.0;
  const long long pixels = 128 * 128, edges = 208;
  for (const FrameRenderer r : {FrameRenderer::embree, FrameRenderer::opengl}) {
    const double reserved = predicted_refine_seconds(drawn, 16, edges, r);
    const double frame = predicted_render_seconds(drawn, 16, 128, 128, r) -
                         predicted_render_seconds(drawn, 8, 128, 128, r);
    const double edge = predicted_refine_seconds(drawn, 32, edges, r) - reserved;
    const double pass = r == FrameRenderer::embree
                            ? predicted_ray_light_correction_seconds(pixels, 1)
                            : predicted_light_correction_seconds(drawn);
    const double shadows =
        predicted_pixel_shadow_seconds(static_cast<double>(triangle_count(cornell)), pixels, 1, 64);
    EXPECT_GT(frame, 0.0);
    EXPECT_GT(edge, 0.0);
    EXPECT_NEAR(after_gather_most_seconds(cornell, drawn, 8, edges, reserved, 1.0, 128, 128, r),
                frame + edge + pass + shadows, 1e-12);
    // At a short S the shadows' share of it caps them.
    EXPECT_NEAR(after_gather_most_seconds(cornell, drawn, 8, edges, reserved, 0.1, 128, 128, r),
                frame + edge + pass + std::min(shadows, kLargestPixelShadowsShare * 0.1), 1e-12);
    // Planned at the cap, the edges at theirs: the per-pixel light alone.
    EXPECT_NEAR(
        after_gather_most_seconds(cornell, drawn, 16, edges,
                                  predicted_refine_seconds(drawn, 32, edges, r), 1.0, 128, 128, r),
        pass + shadows, 1e-12);
  }
  // No emitter: no per-pixel light to keep time for.
  Scene unlit = cornell;
  for (Material& m : unlit.materials) m.emission = glm::vec3(0.0f);
  EXPECT_EQ(after_gather_most_seconds(unlit, drawn, 16, 0, 0.0, 1.0, 128, 128), 0.0);
}

}  // namespace
}  // namespace radlab
