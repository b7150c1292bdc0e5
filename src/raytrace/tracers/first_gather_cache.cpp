#include "raytrace/tracers/first_gather_cache.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"

namespace radlab {

namespace {

// Whether the view changes within `pixels` of `centre` (same_thing_seen: another surface,
// another facing, a jump in depth): where a wall meets a television hung on it, the wall's light
// changes within a few centimetres that a record a few pixels off, whose rays find the set far
// away, reaches over all the same.
bool near_an_edge(const TraceScene& scene, const PinholeCamera& camera, glm::vec2 centre,
                  const TraceHit& hit, float pixels) {
  const glm::vec2 offsets[4] = {{pixels, 0}, {-pixels, 0}, {0, pixels}, {0, -pixels}};
  for (const glm::vec2& o : offsets) {
    TraceHit other;
    const bool found =
        scene.intersect(camera.eye(), camera.direction(centre.x + o.x, centre.y + o.y),
                        std::numeric_limits<float>::infinity(), &other, true);
    if (!same_thing_seen(true, hit, found, other)) return true;
  }
  return false;
}

}  // namespace

std::vector<glm::ivec2> grid_quarter(const std::vector<glm::ivec2>& pixels, int spacing,
                                     int quarter) {
  const int qx = quarter == 1 || quarter == 2 ? 1 : 0, qy = quarter == 1 || quarter == 3 ? 1 : 0;
  std::vector<glm::ivec2> part;
  for (const glm::ivec2& p : pixels)
    if (((p.x / spacing) & 1) == qx && ((p.y / spacing) & 1) == qy) part.push_back(p);
  return part;
}

IrradianceCache build_irradiance_cache(const WhittedTracer& tracer, const PinholeCamera& camera,
                                       const IrradianceCacheParams& params, RayCounts* counts) {
  IrradianceCache cache(params.accuracy);
  const TraceScene& scene = tracer.scene();
  const int width = camera.width(), height = camera.height();
  std::mutex counts_mutex;
  std::uint32_t stream = 0;  // each record's own random numbers
  const int finest = std::max(1, params.finest_spacing);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  double last_grid = 0.0;  // seconds
  // Records at `pixels` of the grid `spacing` wide where none made so far reaches.
  auto make_records = [&](int spacing, const std::vector<glm::ivec2>& pixels) {
    std::vector<std::optional<IrradianceRecord>> made(pixels.size());
    tbb::parallel_for(std::size_t{0}, pixels.size(), [&](std::size_t i) {
      // A random point of the pixel, not its centre: in a view square to a room, pixel centres
      // fall on the corners' edges, where half a record's rays leave through the seam.
      Sampler jitter(0x1cacbe5u, static_cast<std::uint32_t>(pixels[i].y * width + pixels[i].x),
                     static_cast<std::uint32_t>(spacing));
      const float jx = jitter.uniform();
      const glm::vec2 centre = glm::vec2(pixels[i]) + glm::vec2(jx, jitter.uniform());
      const glm::vec3 direction = camera.direction(centre.x, centre.y);
      TraceHit hit;
      if (!scene.intersect(camera.eye(), direction, std::numeric_limits<float>::infinity(), &hit,
                           true) ||
          !tracer.gathers_at(hit.surface))
        return;
      ShadingPoint point;
      bool front = false;
      face_the_ray(hit, direction, &point, &front);
      glm::vec3 cached;
      const bool edge = spacing == finest && params.records_at_edges &&
                        near_an_edge(scene, camera, centre, hit, params.edge_pixels);
      if (!edge && cache.lookup(point.position, point.normal, hit.surface, &cached)) return;
      RayCounts local;
      ++local.camera;
      IrradianceRecord r;
      r.position = point.position;
      r.normal = point.normal;
      r.surface = hit.surface;
      std::vector<GatherSample> samples;
      r.radiance =
          tracer.record_radiance(point, params.rays, stream + static_cast<std::uint32_t>(i), &local,
                                 &r.radius, params.gradients ? &samples : nullptr);
      // The pixel's footprint where the point lies bounds the reach both ways.
      const float pixel =
          hit.t * glm::length(camera.direction(centre.x + 1.0f, centre.y) - direction);
      const float lo = params.min_reach_pixels * pixel / params.accuracy;
      const float hi = params.max_reach_pixels * pixel / params.accuracy;
      r.radius = std::clamp(r.radius, lo, std::max(lo, hi));
      if (params.gradients) {
        const int k = static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples.size()))));
        set_gradients(&r, samples, k);
      }
      made[i] = r;
      const std::lock_guard<std::mutex> lock(counts_mutex);
      if (counts) counts->add(local);
    });
    stream += static_cast<std::uint32_t>(pixels.size());
    for (const auto& r : made)
      if (r) cache.add(*r);
    cache.rebuild();
  };
  for (int spacing = std::max(finest, params.coarsest_spacing); spacing >= finest; spacing /= 2) {
    // Step 1: this grid's pixels.
    std::vector<glm::ivec2> pixels;
    for (int y = spacing / 2; y < height; y += spacing)
      for (int x = spacing / 2; x < width; x += spacing) pixels.emplace_back(x, y);
    // Step 2: at each, a record where the hit gathers and none made so far reaches. A finer
    // grid has four times the pixels (fewer of them need a record): it is let start only where
    // twice the last one's time still fits; where it does not, a quarter of it at a time (each
    // a grid twice as wide, offset, so that they spread over the view), while half the last
    // one's time still fits, and no finer grid after it. Whole grids only, the furnished room
    // had 210 or 822 records under --time-limit 0.5, as the clock fell.
    const double spent = std::chrono::duration<double>(Clock::now() - start).count();
    const Clock::time_point grid_start = Clock::now();
    if (params.budget_seconds > 0.0 && spent + 2.0 * last_grid > params.budget_seconds) {
      const double quarter = 0.5 * last_grid;
      for (int q = 0; q < 4; ++q) {
        const double now = std::chrono::duration<double>(Clock::now() - start).count();
        if (now + quarter > params.budget_seconds) break;
        make_records(spacing, grid_quarter(pixels, spacing, q));
      }
      break;
    }
    make_records(spacing, pixels);
    last_grid = std::chrono::duration<double>(Clock::now() - grid_start).count();
  }
  return cache;
}

}  // namespace radlab
