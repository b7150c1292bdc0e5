#include "raytrace/vertex_gather.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "radiosity/howell_view_factors.h"
#include "raytrace/trace_scene.h"
#include "raytrace/trace_test_scenes.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;
using testing::add_solid_box;
using testing::looking;
using testing::unit_room;
using testing::wall_field;

// Four of Howell's B-3 make the centre of a unit cube's face to the opposite face.
const double kOpposite = 4 * testing::point_under_corner(0.5, 0.5, 1.0);  // ≈ 0.2395

GatherPoint floor_centre() {
  GatherPoint g;
  g.position = glm::vec3(0.5f, 0.5f, 0.0f);
  g.normal = glm::vec3(0.0f, 0.0f, 1.0f);
  g.surface = 0;
  return g;
}

TEST(VertexGather, DirectLightIsLambertsExactFormFactor) {
  // Nothing occludes the ceiling, so the stratified estimate is exact: ρ·L·F.
  const Scene scene = unit_room(2.0f);
  const TraceScene trace(scene);
  const std::vector<GatheredRadiance> g = gather_at_points(trace, {floor_centre()}, {64, 16, 0});
  ASSERT_EQ(g.size(), 1u);
  EXPECT_NEAR(g[0].direct.x, 0.5 * 2.0 * kOpposite, 1e-5);
  EXPECT_FALSE(g[0].enclosed);
}

TEST(VertexGather, IndirectLightIsCosineWeightedOverTheField) {
  // No lights; the walls send 0.3 and cover 1 − F(floor → ceiling) of the floor's hemisphere.
  // A uniform (not cosine) gather would see the walls over a larger share and read high.
  const Scene scene = unit_room(0.0f);
  const TraceScene trace(scene, wall_field(scene, 0.3f));
  const std::vector<GatheredRadiance> g = gather_at_points(trace, {floor_centre()}, {4096, 16, 0});
  EXPECT_NEAR(g[0].indirect.x, 0.5 * 0.3 * (1.0 - kOpposite), 1e-3);
  EXPECT_NEAR(g[0].direct.x, 0.0, 1e-9);
}

// The indirect light's standard error from the spread of its rays: each ray brings ρ·w from
// a wall or 0 from the ceiling, so n rays whose mean is m spread by m(ρw − m) n/(n − 1), and
// the mean's error is √(m(ρw − m)/(n − 1)); a field the same everywhere leaves no noise.
TEST(VertexGather, TheIndirectNoiseIsTheRaysSpreadOverTheirCount) {
  const Scene scene = unit_room(0.0f);
  const TraceScene trace(scene, wall_field(scene, 0.2f));
  const VertexGatherParams params{64, 1, 5};
  const GatheredRadiance g = gather_at_points(trace, {floor_centre()}, params)[0];
  const double rho_w = 0.5 * 0.2, m = g.indirect.x;
  ASSERT_GT(m, 0.1 * rho_w);
  ASSERT_LT(m, 0.9 * rho_w);
  EXPECT_NEAR(g.indirect_noise, std::sqrt(m * (rho_w - m) / 63.0), 1e-5);
  // Every face grey and at 0.2: every ray the same.
  Scene closed = unit_room(0.0f);
  closed.materials[closed.surfaces[1].material].reflectance = glm::vec3(0.5f);
  for (Surface& s : closed.surfaces) s.name = "wall_" + s.name;
  const TraceScene uniform(closed, wall_field(closed, 0.2f));
  const GatheredRadiance flat = gather_at_points(uniform, {floor_centre()}, params)[0];
  EXPECT_NEAR(flat.indirect.x, 0.1f, 1e-6f);
  EXPECT_NEAR(flat.indirect_noise, 0.0f, 1e-6f);
}

TEST(VertexGather, ThePointsOwnShadowRaysLightWhatTheGatherLandsOn) {
  // The ceiling lights the walls, and each gather ray adds the direct light where it lands:
  // the field is empty, yet the floor's indirect light is no longer 0 (and the ceiling, which
  // reflects nothing, adds none).
  const Scene scene = unit_room(1.0f);
  const TraceScene trace(scene, wall_field(scene, 0.0f));
  const std::vector<GatheredRadiance> g = gather_at_points(trace, {floor_centre()}, {256, 16, 0});
  // Each wall point gets between 0 and ρ·L/2 of direct light (half its hemisphere at most is
  // ceiling), so the floor's indirect lies between 0 and ρ · ρL/2 · (1 − F).
  EXPECT_GT(g[0].indirect.x, 0.01);
  EXPECT_LT(g[0].indirect.x, 0.5 * 0.25 * (1.0 - kOpposite));
}

TEST(VertexGather, APointInsideASolidIsEnclosed) {
  Scene scene = unit_room(1.0f);
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_solid_box(&scene, "block", grey, {0.3f, 0.3f, -0.1f}, {0.7f, 0.7f, 0.4f});
  const TraceScene trace(scene, wall_field(scene, 0.1f));
  const std::vector<GatheredRadiance> g = gather_at_points(trace, {floor_centre()}, {64, 4, 0});
  EXPECT_TRUE(g[0].enclosed);
}

TEST(VertexGather, AFurtherPassReadsTheFieldsVertexValuesWhereItsRaysLand) {
  // A field whose vertices say 0.3 but whose elements say 0 (a first pass's vertex values over
  // a solve that found no indirect light): a further pass reads the vertices.
  const Scene scene = unit_room(0.0f);
  DiffuseField field = wall_field(scene, 0.3f);
  for (glm::vec3& l : field.triangle_radiance) l = glm::vec3(0.0f);
  const TraceScene trace(scene, std::move(field));
  VertexGatherParams params{4096, 16, 0};
  EXPECT_NEAR(gather_at_points(trace, {floor_centre()}, params)[0].indirect.x, 0.0, 1e-9);
  params.hits_read_vertices = true;
  EXPECT_NEAR(gather_at_points(trace, {floor_centre()}, params)[0].indirect.x,
              0.5 * 0.3 * (1.0 - kOpposite), 1e-3);
}

// 32 × 32 points over the unit room's floor, facing up: enough for the budget's pilot to time.
std::vector<GatherPoint> floor_grid() {
  std::vector<GatherPoint> floor;
  for (int i = 0; i < 32; ++i) {
    for (int j = 0; j < 32; ++j) {
      GatherPoint g = floor_centre();
      g.position = glm::vec3((i + 0.5f) / 32, (j + 0.5f) / 32, 0.0f);
      floor.push_back(g);
    }
  }
  return floor;
}

// A time budget cuts rays and light samples together, to what the pilot says fits, and only
// where the whole would not fit; without a budget, or with few points, nothing changes.
TEST(VertexGather, ABudgetCutsTheRaysToWhatFits) {
  const Scene scene = unit_room(1.0f);
  const TraceScene trace(scene, wall_field(scene, 0.2f));
  const std::vector<GatherPoint> floor = floor_grid();
  VertexGatherParams asked{400, 16, 0};
  // No budget: as asked (and the budget is spent: fitted params carry none).
  EXPECT_EQ(fit_gather_to_budget(trace, floor, asked).gather_rays, 400);
  // A budget no pilot can meet: one ray and one light sample a point.
  asked.budget_seconds = 1e-9;
  VertexGatherParams fitted = fit_gather_to_budget(trace, floor, asked);
  EXPECT_EQ(fitted.gather_rays, 1);
  EXPECT_EQ(fitted.light_samples, 1);
  EXPECT_EQ(fitted.budget_seconds, 0.0);
  // An hour: as asked.
  asked.budget_seconds = 3600.0;
  fitted = fit_gather_to_budget(trace, floor, asked);
  EXPECT_EQ(fitted.gather_rays, 400);
  EXPECT_EQ(fitted.light_samples, 16);
  // A budget between: the cut keeps a grid's count (the stratified grid's) and fits.
  asked.budget_seconds = 1e-9;
  const std::vector<GatherPoint> few(floor.begin(), floor.begin() + 8);
  EXPECT_EQ(fit_gather_to_budget(trace, few, asked).gather_rays, 400);  // too few to time
  gather_at_points(trace, floor, {400, 16, 0});  // the thread pool warmed up first
  const auto start = std::chrono::steady_clock::now();
  gather_at_points(trace, floor, {400, 16, 0});
  const double whole =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  asked.budget_seconds = whole / 8;  // far from both ends: timing noise cannot reach them
  fitted = fit_gather_to_budget(trace, floor, asked);
  EXPECT_EQ(gather_grid_rays(fitted.gather_rays), fitted.gather_rays);
  EXPECT_LT(fitted.gather_rays, 400);
  EXPECT_LT(fitted.light_samples, 16);
}

// Where the rays asked for leave most of the budget, most_gather_rays lets the pilot raise them
// (a grid's count, in half of what is left), never past it; without it, or without a budget,
// they stay as asked.
TEST(VertexGather, ABudgetLeftOverRaisesTheRaysUpToTheMost) {
  const Scene scene = unit_room(1.0f);
  const TraceScene trace(scene, wall_field(scene, 0.2f));
  const std::vector<GatherPoint> floor = floor_grid();
  VertexGatherParams asked{16, 4, 0};
  asked.budget_seconds = 3600.0;
  EXPECT_EQ(fit_gather_to_budget(trace, floor, asked).gather_rays, 16);  // no most: as asked
  asked.most_gather_rays = 100;
  VertexGatherParams fitted = fit_gather_to_budget(trace, floor, asked);
  EXPECT_EQ(fitted.gather_rays, 100);  // an hour: all of them
  EXPECT_EQ(fitted.light_samples, 4);
  asked.most_gather_rays = 90;
  EXPECT_EQ(fit_gather_to_budget(trace, floor, asked).gather_rays, 90);  // 9 x 10
  asked.most_gather_rays = 89;
  EXPECT_EQ(fit_gather_to_budget(trace, floor, asked).gather_rays, 81);  // the grid below 89
  asked.budget_seconds = 0.0;
  EXPECT_EQ(fit_gather_to_budget(trace, floor, asked).gather_rays, 16);  // no budget
  // A budget 64 times what the pilot (every 32nd point, timed as fit_gather_to_budget times
  // it) says the 16 rays take: many more rays, far from both ends, so that timing noise cannot
  // reach them. The pilot's 32 points run on 2 threads at most, where the whole gather would
  // run on every core: its own time, not the whole's, sets the budget. The fastest of three
  // timings, so that a stall cannot inflate it; 64 times, because the fit's own pilot may stall
  // (8 times was too little once, in the sanitized build beside another test: 16 rays).
  std::vector<GatherPoint> pilot;
  for (std::size_t i = 0; i < floor.size(); i += 32) pilot.push_back(floor[i]);
  gather_at_points(trace, pilot, {16, 4, 0});  // the thread pool warmed up first
  double fastest = 1e30;
  for (int run = 0; run < 3; ++run) {
    const auto start = std::chrono::steady_clock::now();
    gather_at_points(trace, pilot, {16, 4, 0});
    fastest = std::min(
        fastest, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  const double estimate = fastest * static_cast<double>(floor.size() / pilot.size());
  asked.budget_seconds = 64.0 * estimate;
  asked.most_gather_rays = 4096;
  fitted = fit_gather_to_budget(trace, floor, asked);
  EXPECT_EQ(gather_grid_rays(fitted.gather_rays), fitted.gather_rays);
  EXPECT_GT(fitted.gather_rays, 16);
  EXPECT_LT(fitted.gather_rays, 4096);
}

// The grids: k x k and k x (k + 1), the smallest that holds the rays asked; within a count,
// the largest.
TEST(VertexGather, TheRaysStratifyASquareOrARectangleOneLonger) {
  const int grids[] = {1, 2, 4, 6, 9, 12, 16, 20, 25, 30, 36, 42, 49};
  for (int rays = 1; rays <= 49; ++rays) {
    const int* above = std::lower_bound(std::begin(grids), std::end(grids), rays);
    EXPECT_EQ(gather_grid_rays(rays), *above) << rays;
    const GatherGrid g = gather_grid(rays);
    EXPECT_TRUE(g.columns == g.rows || g.columns == g.rows + 1) << rays;
    const int* below = std::upper_bound(std::begin(grids), std::end(grids), rays) - 1;
    EXPECT_EQ(grid_rays_within(rays + 0.5), *below) << rays;
  }
  EXPECT_EQ(grid_rays_within(0.3), 1);
}

TEST(VertexGather, APassWithoutTheDirectLightGathersTheSameIndirectLight) {
  // A further pass keeps the first pass's direct light and casts none of its own: its indirect
  // light is the same, sample for sample (the two draw from streams of their own).
  const Scene scene = unit_room(1.0f);
  const TraceScene trace(scene, wall_field(scene, 0.2f));
  const std::vector<GatherPoint> floor = floor_grid();
  VertexGatherParams params{36, 16, 3};
  const std::vector<GatheredRadiance> with = gather_at_points(trace, floor, params);
  params.direct = false;
  const std::vector<GatheredRadiance> without = gather_at_points(trace, floor, params);
  for (std::size_t i = 0; i < floor.size(); ++i) {
    EXPECT_EQ(without[i].indirect, with[i].indirect) << i;
    EXPECT_EQ(without[i].direct, glm::vec3(0.0f));
    EXPECT_EQ(without[i].area_weight, glm::vec3(0.0f));
    EXPECT_EQ(without[i].enclosed, with[i].enclosed);
    EXPECT_GT(with[i].direct.x, 0.0f);
  }
}

TEST(VertexGather, AFurtherPassRefitsItsRaysToWhatThePassBeforeTook) {
  VertexGatherParams params{49, 16, 0};
  params.most_gather_rays = 1024;
  // The pass before: 49 rays in 0.1 s; one pass left with 0.4 s: 0.3 s spare, of which
  // after_most_seconds (what the frame could still use) is kept, all of it where it is more.
  params.after_most_seconds = 0.1;
  EXPECT_EQ(refit_gather_rays(params, 49, 49, 0.1, 0.4, 1), 144);  // 49 × 3 = 147: 12²
  params.after_most_seconds = 1.0;
  EXPECT_EQ(refit_gather_rays(params, 49, 49, 0.1, 0.4, 1), 49);  // all of the spare kept
  // Two passes left share it: 0.2 s each, 0.2 s spare in all.
  params.after_most_seconds = 0.0;
  EXPECT_EQ(refit_gather_rays(params, 49, 49, 0.1, 0.4, 2), 90);  // 49 × 2 = 98: 9 × 10
  // Short of time: fewer, in proportion, at least one.
  EXPECT_EQ(refit_gather_rays(params, 49, 49, 0.1, 0.05, 1), 20);  // 24.5: 4 × 5
  EXPECT_EQ(refit_gather_rays(params, 49, 49, 0.1, 0.0, 1), 1);
  // No more than the most, nor than asked where there is no most; nothing measured: as fitted.
  EXPECT_EQ(refit_gather_rays(params, 49, 49, 0.1, 100.0, 1), 1024);
  params.most_gather_rays = 0;
  EXPECT_EQ(refit_gather_rays(params, 49, 49, 0.1, 100.0, 1), 49);
  EXPECT_EQ(refit_gather_rays(params, 49, 49, 0.0, 0.4, 1), 49);
}

// --diffuse gather looking straight down at the unlit room's floor centre (its walls 0.3):
// 4 × 4 pixels, `passes` passes of one camera sample a pixel each.
Image gathered_floor_centre(int gather_rays, int passes, std::uint32_t seed) {
  const Scene scene = unit_room(0.0f);
  const TraceScene trace(scene, wall_field(scene, 0.3f));
  TraceParams params;
  params.diffuse = DiffuseMode::gather;
  params.gather_rays = gather_rays;
  const WhittedTracer tracer(trace, params);
  const Camera camera = looking({0.5f, 0.5f, 0.9f}, {0.5f, 0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.01f);
  return render_image(tracer, camera, 4, 4, passes, seed);
}

TEST(WhittedGather, APixelOnTheFloorSeesTheCosineWeightedWalls) {
  // No lights: the pixel is the floor's ρ times the walls' radiance times their share of its
  // hemisphere.
  const Image image = gathered_floor_centre(64, 16, 0);
  EXPECT_NEAR(image.at(2, 2).x, 0.5 * 0.3 * (1.0 - kOpposite), 2e-3);
}

TEST(WhittedGather, OneRayAPassIsStratifiedAcrossThePasses) {
  // One gather ray a camera sample, 256 passes: the pixel's rays are one (0, 2)-sequence, so
  // the walls' share of the hemisphere (a 0-or-0.3 integrand) comes out to about N^-3/4.
  // Independent rays would leave an RMS of 0.5 · 0.3 · √(p(1 − p)/N) ≈ 0.004 over the pixels.
  const Image image = gathered_floor_centre(1, 256, 3);
  const double expected = 0.5 * 0.3 * (1.0 - kOpposite);
  double sum_sq = 0.0;
  for (const glm::vec3& p : image.pixels) sum_sq += (p.x - expected) * (p.x - expected);
  EXPECT_LT(std::sqrt(sum_sq / image.pixels.size()), 0.0015);
}

TEST(WhittedGather, ReadingTotalsCastsNoShadowRayWhereTheRaysLand) {
  // With the lamp on, a gather that reads the field as totals adds the walls' 0.3 only; the
  // pixel's own direct light still comes by shadow rays.
  const Scene scene = unit_room(1.0f);
  const TraceScene trace(scene, wall_field(scene, 0.3f));
  TraceParams params;
  params.diffuse = DiffuseMode::gather;
  params.gather_rays = 16;
  params.light_samples = 64;
  params.gather_reads_field_total = true;
  const WhittedTracer tracer(trace, params);
  const Camera camera = looking({0.5f, 0.5f, 0.9f}, {0.5f, 0.5f, 0.0f}, {0.0f, 1.0f, 0.0f}, 0.01f);
  RayCounts counts;
  const Image image = render_image(tracer, camera, 4, 4, 16, 0, &counts);
  EXPECT_NEAR(image.at(2, 2).x, 0.5 * (kOpposite + 0.3 * (1.0 - kOpposite)), 2e-3);
  // Without: a shadow ray at every gather ray's wall hit, on top of the pixel's own.
  params.gather_reads_field_total = false;
  RayCounts plain;
  render_image(WhittedTracer(trace, params), camera, 4, 4, 16, 0, &plain);
  EXPECT_EQ(plain.secondary, counts.secondary);
  EXPECT_GT(plain.shadow, counts.shadow + counts.secondary / 2);
}

}  // namespace
}  // namespace radlab
