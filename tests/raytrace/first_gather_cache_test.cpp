#include "raytrace/tracers/first_gather_cache.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "radiosity/howell_view_factors.h"
#include "raytrace/trace_scene.h"
#include "raytrace/trace_test_scenes.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;
using testing::looking;
using testing::unit_room;
using testing::wall_field;

TraceParams gather_params(int gather_rays) {
  TraceParams p;
  p.diffuse = DiffuseMode::gather;
  p.gather_rays = gather_rays;
  return p;
}

// The unit room's floor from just under the ceiling, straight down.
Camera floor_camera(float yfov = 1.2f) {
  return looking({0.5f, 0.5f, 0.95f}, {0.5f, 0.5f, 0.0f}, {0, 1, 0}, yfov);
}

TEST(FirstGatherCache, TheFloorsCachedGatherIsTheWallsLightTimesTheShareTheyCover) {
  // No lights; the walls send 0.3 and cover 1 − F(floor centre → ceiling) of the floor
  // centre's hemisphere, which reflects ρ = 0.5 of it.
  const Scene scene = unit_room(0.0f);
  const TraceScene trace(scene, wall_field(scene, 0.3f));
  WhittedTracer tracer(trace, gather_params(1));
  const int size = 32;
  const PinholeCamera camera(floor_camera(0.6f), size, size);
  RayCounts made;
  IrradianceCacheParams params;
  params.rays = 1024;
  const IrradianceCache cache = build_irradiance_cache(tracer, camera, params, &made);
  ASSERT_GT(cache.size(), 0u);
  EXPECT_GT(made.secondary, 0u);
  tracer.use_irradiance_cache(&cache);
  RayCounts counts;
  const Image image = render_image(tracer, floor_camera(0.6f), size, size, 1, 0, &counts);
  const double ceiling_share = 4 * testing::point_under_corner(0.5, 0.5, 1.0);
  EXPECT_NEAR(image.at(size / 2, size / 2).x, 0.5 * 0.3 * (1.0 - ceiling_share), 2e-3);
  // Every pixel sees the floor, and records reach nearly all of them: the passes gathered (one
  // ray a pixel) at few.
  EXPECT_LT(counts.secondary, static_cast<std::uint64_t>(size * size / 10));
}

TEST(FirstGatherCache, ItsImageIsTheSamplesOwnGatherWithoutTheirGrain) {
  // The lit room (its ceiling shines on the walls, which the gather's shadow rays find), the
  // floor seen a little off centre: the cached image against the camera samples' own gathers at
  // 4 096 rays a pixel, and against the same at 16 rays, whose grain it has not.
  const Scene scene = unit_room(1.0f);
  const TraceScene trace(scene, wall_field(scene, 0.05f));
  const int size = 24;
  const Camera view = looking({0.43f, 0.46f, 0.95f}, {0.43f, 0.46f, 0.0f}, {0, 1, 0}, 0.9f);
  WhittedTracer many(trace, gather_params(256)), few(trace, gather_params(16));
  const Image reference = render_image(many, view, size, size, 16, 0);
  const Image grainy = render_image(few, view, size, size, 4, 0);
  WhittedTracer cached(trace, gather_params(16));
  RayCounts made;
  const IrradianceCache cache = build_irradiance_cache(cached, PinholeCamera(view, size, size),
                                                       IrradianceCacheParams{}, &made);
  cached.use_irradiance_cache(&cache);
  const Image smooth = render_image(cached, view, size, size, 4, 0);
  // Over the floor (the middle of the view; its edges see the walls' feet).
  auto rms = [&](const Image& a) {
    double sum = 0.0, ref = 0.0;
    for (int y = 4; y < size - 4; ++y) {
      for (int x = 4; x < size - 4; ++x) {
        const double d = a.at(x, y).x - reference.at(x, y).x;
        sum += d * d;
        ref += static_cast<double>(reference.at(x, y).x) * reference.at(x, y).x;
      }
    }
    return std::sqrt(sum / ref);
  };
  EXPECT_LT(rms(smooth), 0.015);
  EXPECT_LT(rms(smooth), 0.5 * rms(grainy));
}

TEST(FirstGatherCache, WhereTheViewChangesWithinAFewPixelsTheFinestGridMakesRecordsAnyway) {
  // A low slab on the floor: a record a few pixels off its outline, whose rays find the walls
  // far away and the slab's foot in only a sliver of their hemisphere, reaches over the strip
  // along it; with records at the view's edges the finest grid makes its own there.
  Scene scene = unit_room(1.0f);
  const int grey = add_material(&scene, glm::vec3(0.5f));
  testing::add_solid_box(&scene, "slab", grey, {0.35f, 0.35f, 0.0f}, {0.65f, 0.65f, 0.05f});
  const TraceScene trace(scene, wall_field(scene, 0.05f));
  WhittedTracer tracer(trace, gather_params(4));
  const PinholeCamera camera(floor_camera(0.9f), 64, 64);
  auto along_the_slab = [&](bool at_edges) {
    IrradianceCacheParams params;
    params.records_at_edges = at_edges;
    RayCounts made;
    const IrradianceCache cache = build_irradiance_cache(tracer, camera, params, &made);
    int near = 0;
    for (const IrradianceRecord& r : cache.records()) {
      const glm::vec2 p(r.position.x - 0.5f, r.position.y - 0.5f);
      // Within three pixels (0.045) of the slab's outline, on the floor or on its top.
      const float off = std::fabs(std::max(std::fabs(p.x), std::fabs(p.y)) - 0.15f);
      if (off < 0.045f) ++near;
    }
    return near;
  };
  EXPECT_GT(along_the_slab(true), along_the_slab(false) + 4);
}

// A grid that does not fit whole is made a quarter at a time: the four quarters are the grid,
// each once, and each holds one pixel of every 2 x 2 block of it.
TEST(FirstGatherCache, AGridsQuartersEachSpreadOverTheWholeView) {
  const int spacing = 4;
  std::vector<glm::ivec2> pixels;
  for (int y = spacing / 2; y < 32; y += spacing)
    for (int x = spacing / 2; x < 32; x += spacing) pixels.emplace_back(x, y);
  std::vector<int> seen(pixels.size(), 0);
  for (int q = 0; q < 4; ++q) {
    const std::vector<glm::ivec2> part = grid_quarter(pixels, spacing, q);
    EXPECT_EQ(part.size(), pixels.size() / 4) << q;
    for (const glm::ivec2& p : part)
      ++seen[static_cast<std::size_t>((p.y / spacing) * 8 + p.x / spacing)];
    for (int by = 0; by < 8; by += 2) {
      for (int bx = 0; bx < 8; bx += 2) {
        int inside = 0;
        for (const glm::ivec2& p : part)
          inside += p.x / spacing / 2 == bx / 2 && p.y / spacing / 2 == by / 2 ? 1 : 0;
        EXPECT_EQ(inside, 1) << q << " " << bx << " " << by;
      }
    }
  }
  for (int n : seen) EXPECT_EQ(n, 1);
}

TEST(FirstGatherCache, NoRecordIsMadeWhereTheHitTakesNoGather) {
  // A view of nothing but a black emitter-less plane (ρ = 0): no hit gathers.
  Scene scene;
  const int black = add_material(&scene, glm::vec3(0.0f));
  add_quad(&scene, "plane", black, {-5, -5, 0}, {5, -5, 0}, {5, 5, 0}, {-5, 5, 0});
  const TraceScene trace(scene);
  WhittedTracer tracer(trace, gather_params(4));
  const Camera camera = looking({0, 0, 1}, {0, 0, 0}, {0, 1, 0}, 1.0f);
  RayCounts made;
  const IrradianceCache cache =
      build_irradiance_cache(tracer, PinholeCamera(camera, 16, 16), IrradianceCacheParams{}, &made);
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(made.secondary, 0u);
}

TEST(DecoupledVisibility, APixelOnAnEdgeTakesTheShareOfItsCameraRaysThatMeetEachSide) {
  // An emitter (radiance 1) over x < 0, nothing beyond; the camera looks straight down at it
  // with the edge through the centres of pixel column 3. One camera ray a pixel sees one side;
  // sixteen, shaded once for each side, give each pixel about half.
  Scene scene;
  const int lamp = add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));
  add_quad(&scene, "lamp", lamp, {-10, -10, 0}, {0, -10, 0}, {0, 10, 0}, {-10, 10, 0});
  const TraceScene trace(scene);
  TraceParams params;
  params.diffuse = DiffuseMode::direct;
  WhittedTracer tracer(trace, params);
  const int size = 8;
  const float yfov = 0.8f;
  const float pixel = 2.0f * std::tan(0.5f * yfov) / static_cast<float>(size);
  const Camera view = looking({0.5f * pixel, 0, 1}, {0.5f * pixel, 0, 0}, {0, 1, 0}, yfov);
  const PinholeCamera camera(view, size, size);
  for (int visibility : {1, 16}) {
    Image sum(size, size);
    RayCounts counts;
    render_pass(tracer, camera, 0, 0, &sum, &counts, visibility);
    EXPECT_EQ(counts.camera, static_cast<std::uint64_t>(size * size * visibility));
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const float l = sum.at(x, y).x;
        if (x < 3) EXPECT_FLOAT_EQ(l, 1.0f) << x << "," << y;
        if (x > 3) EXPECT_FLOAT_EQ(l, 0.0f) << x << "," << y;
        if (x != 3) continue;
        if (visibility == 1)
          EXPECT_TRUE(l == 0.0f || l == 1.0f) << y;  // one side or the other
        else
          EXPECT_NEAR(l, 0.5f, 0.13f) << y;
      }
    }
  }
}

}  // namespace
}  // namespace radlab
