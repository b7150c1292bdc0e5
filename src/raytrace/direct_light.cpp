#include "raytrace/direct_light.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "scene/light_falloff.h"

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
  for (const Light& light : scene.scene().lights) {
    glm::vec3 to_light;
    float distance, attenuation = 1.0f;
    if (light.type == Light::Type::directional) {
      to_light = -glm::normalize(light.direction);
      distance = std::numeric_limits<float>::infinity();
    } else {
      const glm::vec3 d = light.position - p.position;
      distance = glm::length(d);
      if (!(distance > 0.0f)) continue;
      to_light = d / distance;
      attenuation =
          static_cast<float>(spot_attenuation(light, -d) * range_window(light, distance)) /
          (distance * distance);
    }
    const float cos_r = glm::dot(p.normal, to_light);
    if (cos_r <= 0.0f || glm::dot(p.offset_normal, to_light) <= 0.0f || attenuation <= 0.0f)
      continue;
    ++out->shadow_rays;
    if (scene.occluded(spawn_origin(p, scene), to_light, distance * (1.0f - 1e-4f))) continue;
    const glm::vec3 e = light.color * (light.intensity * attenuation * cos_r);
    out->irradiance += e;
    if (response && response->phong_exponent > 0.0f)
      out->highlight += phong_brdf(*response, p, to_light) * e;
  }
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

DirectLight whitted_direct_light(const TraceScene& scene, const ShadingPoint& p,
                                 const SurfaceResponse& response, int light_samples,
                                 Sampler& sampler) {
  DirectLight out;
  add_punctual_lights(scene, p, &response, &out);
  const int k =
      std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<float>(light_samples)))));
  const bool highlights = response.phong_exponent > 0.0f;
  const glm::vec3 origin = spawn_origin(p, scene);
  for (const AreaLight& e : scene.area_lights()) {
    const glm::vec3 exact = area_light_irradiance(e, scene.emitters(), p.position, p.normal);
    if (max_component(exact) <= 0.0f && !highlights) continue;
    // Stratified over a k × k grid, one jittered point a cell.
    double weight = 0.0, visible = 0.0;
    glm::vec3 highlight(0.0f);
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        const float u1 = (i + sampler.uniform()) / k;  // named: argument order is unspecified
        const float u2 = (j + sampler.uniform()) / k;
        const glm::vec3 q = area_light_point(e, scene.emitters(), u1, u2);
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
    out.irradiance += exact * static_cast<float>(visible / weight);
    out.highlight += e.radiance * highlight * (e.area / static_cast<float>(k * k));
  }
  return out;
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
