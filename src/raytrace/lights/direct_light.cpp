#include "raytrace/lights/direct_light.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "raytrace/low_discrepancy.h"

namespace radlab {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The normalised Phong lobe ks·(n+2)/(2π)·cos^n α, α between the mirrored light direction and
// the viewer.
glm::vec3 phong_brdf(const SurfaceResponse& r, const ShadingPoint& p, const glm::vec3& to_light) {
  const float c = glm::dot(reflect_direction(-to_light, p.normal), p.to_viewer);
  if (c <= 0.0f) return glm::vec3(0.0f);
  return r.phong * ((r.phong_exponent + 2.0f) / (2.0f * kPi) * std::pow(c, r.phong_exponent));
}

glm::vec3 spawn_origin(const ShadingPoint& p, const TraceScene& scene) {
  return p.position + scene.epsilon() * p.offset_normal;
}

// A point on the triangle from (u1, u2) in the unit square, area-preserving.
glm::vec3 triangle_point(const EmitterTriangle& e, float u1, float u2) {
  const float s = std::sqrt(u1);
  return (1.0f - s) * e.a + (s * (1.0f - u2)) * e.b + (s * u2) * e.c;
}

// Every punctual light: one shadow ray each, none for lights behind the point or outside a
// spot's cone.
void add_punctual_lights(const TraceScene& scene, const ShadingPoint& p,
                         const SurfaceResponse* response, DirectLight* out) {
  for (const PunctualLight& light : scene.punctual_lights()) {
    glm::vec3 to_light;
    float distance, strength;
    if (!punctual_shadow_ray(light, p.position, p.normal, p.offset_normal, &to_light, &distance,
                             &strength))
      continue;
    ++out->shadow_rays;
    if (scene.occluded(spawn_origin(p, scene), to_light, distance * (1.0f - 1e-4f))) continue;
    const glm::vec3 e = light.color * strength;
    out->irradiance += e;
    if (response && response->phong_exponent > 0.0f)
      out->highlight += phong_brdf(*response, p, to_light) * e;
  }
}

// The stratified grid of whitted_direct_light's area-light samples: k × k cells.
int area_light_grid(int light_samples) {
  return std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<float>(light_samples)))));
}

// The sky (scene/sky.h) as one more area light, over the upper hemisphere: its exact
// unoccluded irradiance (in closed form) times the visible share of the sky radiance sampled
// in a k × k grid of jittered cosine-weighted directions, so that an open point is exact.
bool sky_lights(const TraceScene& scene, const ShadingPoint& p, double* exact) {
  if (!scene.sky().has_sky()) return false;
  *exact = scene.sky().unoccluded_irradiance(p.normal);
  return *exact > 0.0;
}

// One cell's direction, drawn from the sampler; false where it brings no sky (below the
// horizon or under a bent normal), with `radiance` the sky's there.
bool sky_direction(const TraceScene& scene, const ShadingPoint& p, int a, int b, int k,
                   Sampler& sampler, glm::vec3* w, float* radiance) {
  const float u1 = (a + sampler.uniform()) / k;  // named: argument order is unspecified
  const float u2 = (b + sampler.uniform()) / k;
  *w = cosine_direction(p.normal, u1, u2);
  if (glm::dot(*w, p.offset_normal) <= 0.0f) return false;
  *radiance = scene.sky().radiance(*w);
  return *radiance > 0.0f;
}

void add_sky(const TraceScene& scene, const ShadingPoint& p, int light_samples, Sampler& sampler,
             DirectLight* out) {
  double exact = 0.0;
  if (!sky_lights(scene, p, &exact)) return;
  const int k = area_light_grid(light_samples);
  const glm::vec3 origin = spawn_origin(p, scene);
  double weight = 0.0, visible = 0.0;
  for (int a = 0; a < k; ++a) {
    for (int b = 0; b < k; ++b) {
      glm::vec3 w;
      float l = 0.0f;
      if (!sky_direction(scene, p, a, b, k, sampler, &w, &l)) continue;
      weight += l;
      ++out->shadow_rays;
      if (!scene.occluded(origin, w, std::numeric_limits<float>::infinity())) visible += l;
    }
  }
  if (weight > 0.0) out->irradiance += glm::vec3(static_cast<float>(exact * visible / weight));
}

}  // namespace

glm::vec3 triangle_irradiance(const EmitterTriangle& emitter, const glm::vec3& point,
                              const glm::vec3& normal) {
  // Step 1: the emitter must face the point.
  if (glm::dot(point - emitter.a, emitter.normal) <= 0.0f) return glm::vec3(0.0f);
  // Step 2: clip the triangle to the half-space in front of the point (Sutherland–Hodgman),
  // as Lambert's formula assumes a polygon above the horizon.
  const std::array<glm::vec3, 3> in = {emitter.a - point, emitter.b - point, emitter.c - point};
  std::array<glm::vec3, 4> poly;
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    const glm::vec3& a = in[i];
    const glm::vec3& b = in[(i + 1) % 3];
    const float da = glm::dot(a, normal), db = glm::dot(b, normal);
    if (da > 0.0f) poly[n++] = a;
    if ((da > 0.0f) != (db > 0.0f)) poly[n++] = a + (da / (da - db)) * (b - a);
  }
  if (n < 3) return glm::vec3(0.0f);
  // Step 3: E = L · ½ Σ β_i (n · γ_i), γ_i the unit normal of the plane through the point and
  // edge i, β_i the angle the edge subtends. The sign only reflects the winding seen from the
  // point, and the clipped polygon lies wholly in front, so the magnitude is the answer.
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const glm::vec3 a = glm::normalize(poly[i]);
    const glm::vec3 b = glm::normalize(poly[(i + 1) % n]);
    const glm::vec3 c = glm::cross(a, b);
    const float len = glm::length(c);
    if (!(len > 0.0f)) continue;
    const double beta = std::atan2(static_cast<double>(len), static_cast<double>(glm::dot(a, b)));
    sum += beta * glm::dot(c / len, normal);
  }
  return emitter.radiance * static_cast<float>(0.5 * std::fabs(sum));
}

glm::vec3 visible_share(const glm::vec3& irradiance, const glm::vec3& unoccluded) {
  glm::vec3 share(1.0f);
  for (int c = 0; c < 3; ++c)
    if (unoccluded[c] > 0.0f) share[c] = std::min(irradiance[c] / unoccluded[c], 1.0f);
  return share;
}

namespace {

// Where point (a, b) of an area light's k × k grid falls in the unit square: jittered in its
// cell (two draws of the sampler), or across the passes (whitted_direct_light): the pixel's
// Sobol point of this pass, shifted per light.
glm::vec2 area_light_sample(int a, int b, int k, std::uint32_t light, bool across_passes,
                            Sampler& sampler) {
  if (across_passes) {
    const auto cells = static_cast<std::uint32_t>(k * k);
    const std::uint32_t index =
        sampler.sample_index() * cells + static_cast<std::uint32_t>(a * k + b);
    const std::uint32_t shift = light * 0x9e3779b9u;
    return sobol_2d(index, sampler.pixel_scramble(0) ^ shift,
                    sampler.pixel_scramble(1) ^ (shift * 0x85ebca6bu));
  }
  const float u1 = (a + sampler.uniform()) / k;  // named: argument order is unspecified
  const float u2 = (b + sampler.uniform()) / k;
  return glm::vec2(u1, u2);
}

}  // namespace

DirectLight whitted_direct_light(const TraceScene& scene, const ShadingPoint& p,
                                 const SurfaceResponse& response, int light_samples,
                                 Sampler& sampler, bool across_passes) {
  DirectLight out;
  add_punctual_lights(scene, p, &response, &out);
  const int k = area_light_grid(light_samples);
  const bool highlights = response.phong_exponent > 0.0f;
  const glm::vec3 origin = spawn_origin(p, scene);
  std::uint32_t light = 0;
  for (const AreaLight& e : scene.area_lights()) {
    ++light;
    const glm::vec3 exact = area_light_irradiance(e, scene.emitters(), p.position, p.normal);
    if (max_component(exact) <= 0.0f && !highlights) continue;
    // Stratified over a k × k grid: one jittered point a cell, or the pixel's Sobol points.
    double weight = 0.0, visible = 0.0;
    glm::vec3 highlight(0.0f);
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        const glm::vec2 u = area_light_sample(i, j, k, light, across_passes, sampler);
        const glm::vec3 q = area_light_point(e, scene.emitters(), u.x, u.y);
        // From the offset origin, so the shadow ray stops short of the emitter itself.
        const glm::vec3 d = q - origin;
        const float r2 = glm::dot(d, d);
        if (!(r2 > 0.0f)) continue;
        const glm::vec3 w = d / std::sqrt(r2);
        const float cos_r = glm::dot(p.normal, w), cos_e = -glm::dot(e.normal, w);
        if (cos_r <= 0.0f || cos_e <= 0.0f || glm::dot(p.offset_normal, w) <= 0.0f) continue;
        const float f = cos_r * cos_e / r2;
        weight += f;
        ++out.shadow_rays;
        if (scene.occluded(origin, w, std::sqrt(r2) * (1.0f - 1e-4f))) continue;
        visible += f;
        if (highlights) highlight += phong_brdf(response, p, w) * f;
      }
    }
    if (weight <= 0.0) continue;
    const glm::vec3 lit = exact * static_cast<float>(visible / weight);
    out.irradiance += lit;
    out.area_irradiance += lit;
    out.area_unoccluded += exact;
    out.highlight += e.radiance * highlight * (e.area / static_cast<float>(k * k));
  }
  add_sky(scene, p, light_samples, sampler, &out);
  return out;
}

namespace {

constexpr int kN = TraceScene::kPacketSize;

// One packet of shadow rays at a time, one ray a point at most.
struct ShadowPacket {
  std::array<glm::vec3, kN> origins, directions;
  std::array<float, kN> t_max;
  std::array<bool, kN> traced, occluded;
};

// whitted_direct_light_packet's step 1: each punctual light, its constants shared by the
// packet; in the lights' order, as add_punctual_lights() sums them.
void punctual_lights_packet(const TraceScene& scene, const ShadingPoint* points,
                            const SurfaceResponse* const* responses, const bool* active, int count,
                            ShadowPacket& rays, DirectLight* out) {
  std::array<float, kN> strength;
  for (const PunctualLight& light : scene.punctual_lights()) {
    bool any = false;
    for (int i = 0; i < count; ++i) {
      const ShadingPoint& p = points[i];
      float distance = 0.0f;
      rays.traced[i] =
          active[i] && punctual_shadow_ray(light, p.position, p.normal, p.offset_normal,
                                           &rays.directions[i], &distance, &strength[i]);
      if (!rays.traced[i]) continue;
      rays.t_max[i] = distance * (1.0f - 1e-4f);
      ++out[i].shadow_rays;
      any = true;
    }
    if (!any) continue;
    scene.occluded_packet(rays.origins.data(), rays.directions.data(), rays.t_max.data(),
                          rays.traced.data(), count, rays.occluded.data());
    for (int i = 0; i < count; ++i) {
      if (!rays.traced[i] || rays.occluded[i]) continue;
      const glm::vec3 e = light.color * strength[i];
      out[i].irradiance += e;
      if (responses[i]->phong_exponent > 0.0f)
        out[i].highlight += phong_brdf(*responses[i], points[i], rays.directions[i]) * e;
    }
  }
}

// Step 2: each area light, one packet per cell of the stratified grid; every point draws its
// jitter from its own sampler in the order whitted_direct_light() does.
void area_lights_packet(const TraceScene& scene, const ShadingPoint* points,
                        const SurfaceResponse* const* responses, const bool* active, int count,
                        int light_samples, Sampler* samplers, ShadowPacket& rays, DirectLight* out,
                        bool across_passes) {
  const int k = area_light_grid(light_samples);
  std::array<glm::vec3, kN> exact, highlight;
  std::array<double, kN> weight, visible;
  std::array<float, kN> f;
  std::array<bool, kN> on;
  std::uint32_t light = 0;
  for (const AreaLight& e : scene.area_lights()) {
    ++light;
    bool any_on = false;
    for (int i = 0; i < count; ++i) {
      on[i] = false;
      if (!active[i]) continue;
      exact[i] = area_light_irradiance(e, scene.emitters(), points[i].position, points[i].normal);
      on[i] = !(max_component(exact[i]) <= 0.0f) || responses[i]->phong_exponent > 0.0f;
      weight[i] = visible[i] = 0.0;
      highlight[i] = glm::vec3(0.0f);
      any_on = any_on || on[i];
    }
    if (!any_on) continue;
    for (int a = 0; a < k; ++a) {
      for (int b = 0; b < k; ++b) {
        bool any = false;
        for (int i = 0; i < count; ++i) {
          rays.traced[i] = false;
          if (!on[i]) continue;
          const ShadingPoint& p = points[i];
          const glm::vec2 u = area_light_sample(a, b, k, light, across_passes, samplers[i]);
          const glm::vec3 q = area_light_point(e, scene.emitters(), u.x, u.y);
          const glm::vec3 d = q - rays.origins[i];
          const float r2 = glm::dot(d, d);
          if (!(r2 > 0.0f)) continue;
          const glm::vec3 w = d / std::sqrt(r2);
          const float cos_r = glm::dot(p.normal, w), cos_e = -glm::dot(e.normal, w);
          if (cos_r <= 0.0f || cos_e <= 0.0f || glm::dot(p.offset_normal, w) <= 0.0f) continue;
          f[i] = cos_r * cos_e / r2;
          weight[i] += f[i];
          ++out[i].shadow_rays;
          rays.directions[i] = w;
          rays.t_max[i] = std::sqrt(r2) * (1.0f - 1e-4f);
          rays.traced[i] = any = true;
        }
        if (!any) continue;
        scene.occluded_packet(rays.origins.data(), rays.directions.data(), rays.t_max.data(),
                              rays.traced.data(), count, rays.occluded.data());
        for (int i = 0; i < count; ++i) {
          if (!rays.traced[i] || rays.occluded[i]) continue;
          visible[i] += f[i];
          if (responses[i]->phong_exponent > 0.0f)
            highlight[i] += phong_brdf(*responses[i], points[i], rays.directions[i]) * f[i];
        }
      }
    }
    for (int i = 0; i < count; ++i) {
      if (!on[i] || weight[i] <= 0.0) continue;
      const glm::vec3 lit = exact[i] * static_cast<float>(visible[i] / weight[i]);
      out[i].irradiance += lit;
      out[i].area_irradiance += lit;
      out[i].area_unoccluded += exact[i];
      out[i].highlight += e.radiance * highlight[i] * (e.area / static_cast<float>(k * k));
    }
  }
}

// Step 3: the sky, one packet per cell of its grid, as add_sky() draws and sums it.
void sky_packet(const TraceScene& scene, const ShadingPoint* points, const bool* active, int count,
                int light_samples, Sampler* samplers, ShadowPacket& rays, DirectLight* out) {
  if (!scene.sky().has_sky()) return;
  const int k = area_light_grid(light_samples);
  std::array<double, kN> sky_exact, weight, visible;
  std::array<float, kN> radiance;
  std::array<bool, kN> on;
  bool any_sky = false;
  for (int i = 0; i < count; ++i) {
    on[i] = active[i] && sky_lights(scene, points[i], &sky_exact[i]);
    weight[i] = visible[i] = 0.0;
    any_sky = any_sky || on[i];
  }
  if (!any_sky) return;
  for (int a = 0; a < k; ++a) {
    for (int b = 0; b < k; ++b) {
      bool any = false;
      for (int i = 0; i < count; ++i) {
        rays.traced[i] = on[i] && sky_direction(scene, points[i], a, b, k, samplers[i],
                                                &rays.directions[i], &radiance[i]);
        if (!rays.traced[i]) continue;
        weight[i] += radiance[i];
        ++out[i].shadow_rays;
        rays.t_max[i] = std::numeric_limits<float>::infinity();
        any = true;
      }
      if (!any) continue;
      scene.occluded_packet(rays.origins.data(), rays.directions.data(), rays.t_max.data(),
                            rays.traced.data(), count, rays.occluded.data());
      for (int i = 0; i < count; ++i) {
        if (rays.traced[i] && !rays.occluded[i]) visible[i] += radiance[i];
      }
    }
  }
  for (int i = 0; i < count; ++i) {
    if (on[i] && weight[i] > 0.0)
      out[i].irradiance += glm::vec3(static_cast<float>(sky_exact[i] * visible[i] / weight[i]));
  }
}

// The packet's direct light, zeroed first, with or without the punctual lights and the sky.
void direct_light_packet(const TraceScene& scene, const ShadingPoint* points,
                         const SurfaceResponse* const* responses, const bool* active, int count,
                         int light_samples, Sampler* samplers, bool area_lights_only,
                         bool across_passes, DirectLight* out) {
  assert(count >= 1 && count <= kN);
  ShadowPacket rays;
  for (int i = 0; i < count; ++i) {
    out[i] = DirectLight{};
    if (active[i]) rays.origins[i] = spawn_origin(points[i], scene);
  }
  if (!area_lights_only) punctual_lights_packet(scene, points, responses, active, count, rays, out);
  area_lights_packet(scene, points, responses, active, count, light_samples, samplers, rays, out,
                     across_passes);
  if (!area_lights_only)
    sky_packet(scene, points, active, count, light_samples, samplers, rays, out);
}

}  // namespace

void whitted_direct_light_packet(const TraceScene& scene, const ShadingPoint* points,
                                 const SurfaceResponse* const* responses, const bool* active,
                                 int count, int light_samples, Sampler* samplers, DirectLight* out,
                                 bool across_passes) {
  direct_light_packet(scene, points, responses, active, count, light_samples, samplers, false,
                      across_passes, out);
}

void area_light_packet(const TraceScene& scene, const ShadingPoint* points,
                       const SurfaceResponse* const* responses, const bool* active, int count,
                       int light_samples, Sampler* samplers, DirectLight* out) {
  direct_light_packet(scene, points, responses, active, count, light_samples, samplers, true, false,
                      out);
}

glm::vec3 sampled_irradiance(const TraceScene& scene, const ShadingPoint& p, Sampler& sampler,
                             int* shadow_rays) {
  DirectLight out;
  add_punctual_lights(scene, p, nullptr, &out);
  const std::vector<float>& cdf = scene.emitter_cdf();
  if (!cdf.empty()) {
    // Step 1: an emitter by power, a point on it uniformly: pdf = P(e) / area over its area.
    const float u = sampler.uniform();
    const std::size_t index = std::min<std::size_t>(
        std::upper_bound(cdf.begin(), cdf.end(), u) - cdf.begin(), cdf.size() - 1);
    const EmitterTriangle& e = scene.emitters()[index];
    const float p_emitter = cdf[index] - (index > 0 ? cdf[index - 1] : 0.0f);
    const float u1 = sampler.uniform();  // named: argument order is unspecified
    const float u2 = sampler.uniform();
    const glm::vec3 q = triangle_point(e, u1, u2);
    // Step 2: the area-measure estimate L·cos θ·cos θ'/r² / pdf, if visible.
    const glm::vec3 origin = spawn_origin(p, scene);
    const glm::vec3 d = q - origin;
    const float r2 = glm::dot(d, d);
    if (r2 > 0.0f && p_emitter > 0.0f) {
      const glm::vec3 w = d / std::sqrt(r2);
      const float cos_r = glm::dot(p.normal, w), cos_e = -glm::dot(e.normal, w);
      if (cos_r > 0.0f && cos_e > 0.0f && glm::dot(p.offset_normal, w) > 0.0f) {
        ++out.shadow_rays;
        if (!scene.occluded(origin, w, std::sqrt(r2) * (1.0f - 1e-4f))) {
          // In solid angle: the light's density p/A · r²/cos θ', the bounce's cos θ/π.
          const float pdf_light = p_emitter / e.area * r2 / cos_e;
          const float weight = power_heuristic(pdf_light, cos_r * std::numbers::inv_pi_v<float>);
          out.irradiance += e.radiance * (weight * cos_r / pdf_light);
        }
      }
    }
  }
  *shadow_rays += out.shadow_rays;
  return out.irradiance;
}

}  // namespace radlab
