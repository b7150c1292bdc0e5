#include "raytrace/vertex_gather.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/geometric.hpp>

#include "core/stopwatch.h"
#include "raytrace/lights/direct_light.h"
#include "raytrace/optics.h"
#include "raytrace/sampler.h"

namespace radlab {
namespace {

// The radiance arriving from direction w: what the surface it hits reflects, less emission.
// Returns false where the ray meets a back face.
bool incoming_radiance(const TraceScene& scene, const glm::vec3& origin, const glm::vec3& w,
                       bool read_vertices, Sampler& sampler, glm::vec3* radiance) {
  *radiance = glm::vec3(0.0f);
  TraceHit hit;
  if (!scene.intersect(origin, w, std::numeric_limits<float>::infinity(), &hit)) return true;
  bool front = false;
  const ShadingPoint y = shading_point(hit, w, &front);
  SurfaceResponse lambert = surface_response(scene.material(hit.surface));
  // A translucent surface sends light from both sides: its near side's field, and τ of the
  // direct light on its far side.
  const bool translucent = max_component(lambert.translucent) > 0.0f;
  if (!front && !translucent) return false;
  lambert.phong_exponent = 0.0f;
  if (!(max_component(lambert.diffuse) > 0.0f) && !translucent) return true;
  const DirectLight direct = whitted_direct_light(scene, y, lambert, 1, sampler);
  *radiance = lambert.diffuse * direct.irradiance * std::numbers::inv_pi_v<float> +
              scene.field_radiance(hit, !read_vertices, !front);
  if (translucent) {
    const DirectLight through = whitted_direct_light(scene, turned_over(y), lambert, 1, sampler);
    *radiance += lambert.translucent * through.irradiance * std::numbers::inv_pi_v<float>;
  }
  return true;
}

GatheredRadiance gather_one(const TraceScene& scene, const GatherPoint& g,
                            const VertexGatherParams& params, std::uint32_t index) {
  GatheredRadiance out;
  const SurfaceResponse response = surface_response(scene.material(g.surface));
  if (!(max_component(response.diffuse) > 0.0f)) return out;
  // Two streams, the direct light's and the gather's: a pass without the direct light
  // (params.direct) gathers exactly what it would have with it.
  Sampler light_sampler(params.seed, index, 0), sampler(params.seed, index, 1);
  ShadingPoint p;
  p.position = g.position;
  p.normal = p.offset_normal = p.to_viewer = g.normal;
  SurfaceResponse lambert = response;
  lambert.phong_exponent = 0.0f;

  // Step 1: the direct light, stratified over each area light.
  const glm::vec3 rho_over_pi = response.diffuse * std::numbers::inv_pi_v<float>;
  out.albedo = rho_over_pi;
  if (params.direct) {
    const DirectLight direct =
        whitted_direct_light(scene, p, lambert, params.light_samples, light_sampler);
    out.direct = rho_over_pi * direct.irradiance;
    out.area_direct = rho_over_pi * direct.area_irradiance;
    out.area_weight = rho_over_pi * visible_share(direct);
  }

  // Step 2: the gather, stratified over a k × k or k × (k + 1) grid of the cosine-weighted
  // hemisphere.
  const GatherGrid grid = gather_grid(params.gather_rays);
  const glm::vec3 origin = g.position + scene.epsilon() * g.normal;
  glm::vec3 sum(0.0f);
  double ray_sum = 0.0, ray_squares = 0.0;  // of what each ray adds, its channels' mean
  int back_faces = 0;
  for (int i = 0; i < grid.rows; ++i) {
    for (int j = 0; j < grid.columns; ++j) {
      const float u1 = (i + sampler.uniform()) / grid.rows;
      const float u2 = (j + sampler.uniform()) / grid.columns;
      glm::vec3 l;
      if (!incoming_radiance(scene, origin, cosine_direction(g.normal, u1, u2),
                             params.hits_read_vertices, sampler, &l))
        ++back_faces;
      sum += l;
      const glm::vec3 reflected = response.diffuse * l;
      const double y = (reflected.x + reflected.y + reflected.z) / 3.0;
      ray_sum += y;
      ray_squares += y * y;
    }
  }
  const int n = grid.rays();
  out.indirect = response.diffuse * sum / static_cast<float>(n);
  out.enclosed = 2 * back_faces > n;
  if (n > 1) {
    const double mean = ray_sum / n;
    const double variance = std::max(0.0, (ray_squares - n * mean * mean) / (n - 1));
    out.indirect_noise = static_cast<float>(std::sqrt(variance / n));
  }
  return out;
}

}  // namespace

GatherGrid gather_grid(int rays) {
  const int k = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<float>(rays)))));
  if (k > 1 && (k - 1) * k >= rays) return {k - 1, k};
  return {k, k};
}

int gather_grid_rays(int rays) { return gather_grid(rays).rays(); }

int grid_rays_within(double rays) {
  // (A hair over, so that rays that come out at exactly a grid's count, bar rounding, keep it.)
  const int k = std::max(1, static_cast<int>(std::floor(std::sqrt(rays) + 1e-9)));
  return static_cast<double>(k) * (k + 1) <= rays + 1e-9 ? k * (k + 1) : k * k;
}

VertexGatherParams fit_gather_to_budget(const TraceScene& scene,
                                        const std::vector<GatherPoint>& points,
                                        VertexGatherParams params) {
  constexpr std::size_t kPilotStride = 32;
  const double budget = params.budget_seconds;
  params.budget_seconds = 0.0;
  if (budget <= 0.0 || points.size() < 4 * kPilotStride) return params;
  std::vector<GatherPoint> pilot;
  for (std::size_t i = 0; i < points.size(); i += kPilotStride) pilot.push_back(points[i]);
  const Clock::time_point start = Clock::now();
  gather_at_points(scene, pilot, params);
  const double spent = seconds_since(start);
  const double whole =
      spent * static_cast<double>(points.size()) / static_cast<double>(pilot.size());
  const double left = budget - spent;
  if (whole <= left) {
    // The time is about proportional to the rays (a light's samples a point are a fixed part
    // besides, so this overestimates): rays for the time left over but what follows may still
    // use, and at most half of it kept for that.
    const double spare = left - whole;
    const double kept = std::min(0.5 * spare, params.after_most_seconds);
    const double grown = gather_grid_rays(params.gather_rays) * (whole + spare - kept) / whole;
    const int rays = grid_rays_within(std::min<double>(params.most_gather_rays, grown));
    if (rays > params.gather_rays) params.gather_rays = rays;
    return params;
  }
  const double f = std::max(left, 0.0) / whole;
  params.gather_rays = grid_rays_within(gather_grid_rays(params.gather_rays) * f);
  params.light_samples = std::max(1, static_cast<int>(std::floor(params.light_samples * f)));
  return params;
}

int refit_gather_rays(const VertexGatherParams& params, int fitted_rays, int last_rays,
                      double last_seconds, double left, int passes) {
  if (!(last_seconds > 0.0) || last_rays <= 0 || passes <= 0) return fitted_rays;
  left = std::max(left, 0.0);
  const double spare = left - passes * last_seconds;
  const double kept = spare > 0.0 ? std::min(spare, params.after_most_seconds) : 0.0;
  double rays =
      static_cast<double>(gather_grid_rays(last_rays)) * (left - kept) / passes / last_seconds;
  rays = std::min(rays, static_cast<double>(std::max(params.most_gather_rays, fitted_rays)));
  return grid_rays_within(rays);
}

std::vector<GatheredRadiance> gather_at_points(const TraceScene& scene,
                                               const std::vector<GatherPoint>& points,
                                               const VertexGatherParams& params) {
  std::vector<GatheredRadiance> out(points.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 16), [&](const auto& r) {
    for (std::size_t i = r.begin(); i != r.end(); ++i)
      out[i] = gather_one(scene, points[i], params, static_cast<std::uint32_t>(i));
  });
  return out;
}

}  // namespace radlab
