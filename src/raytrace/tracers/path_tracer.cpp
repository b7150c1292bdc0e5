#include "raytrace/tracers/path_tracer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/optics.h"
#include "raytrace/spectrum.h"

namespace radlab {

PathTracer::PathTracer(const TraceScene& scene, const TraceParams& params)
    : scene_(scene), params_(params) {}

glm::vec3 PathTracer::radiance(const glm::vec3& camera_origin, const glm::vec3& camera_direction,
                               Sampler& sampler, RayCounts* counts) const {
  glm::vec3 l(0.0f), throughput(1.0f);
  glm::vec3 origin = camera_origin, direction = camera_direction;
  // The density of the last bounce's direction if it was diffuse (next-event estimation could
  // have found the same light: multiple importance sampling), 0 after a camera ray or a
  // specular bounce (it could not: all of it counts).
  float bounce_pdf = 0.0f;
  // The wavelength the path carries since it met a dispersive material (nm); 0: white light.
  float wavelength = 0.0f;
  ++counts->camera;
  for (int depth = 0; depth < params_.max_depth; ++depth) {
    TraceHit hit;
    if (!scene_.intersect(origin, direction, std::numeric_limits<float>::infinity(), &hit,
                          depth == 0)) {
      // Escaped: the sky, all of it (next-event estimation leaves the sky to the bounces).
      l += throughput * scene_.sky_radiance(direction);
      break;
    }
    const Material& material = scene_.material(hit.surface);
    bool front = false;
    const ShadingPoint point = shading_point(hit, direction, &front);

    // Step 1: emission, weighted against next-event estimation after a diffuse bounce.
    if (front && material.emits()) {
      float weight = 1.0f;
      if (bounce_pdf > 0.0f) {
        const float cos_e = -glm::dot(direction, hit.geometric_normal);
        const float pdf_light = scene_.emitter_area_pdf(hit) * hit.t * hit.t / cos_e;
        weight = power_heuristic(bounce_pdf, pdf_light);
      }
      l += throughput * scene_.emission_at(hit) * weight;
    }

    // Step 2: pick one lobe in proportion to its weight. A glossy lobe (Phong in the Whitted
    // view) is traced as diffuse here: glTF's roughness is not a reference BRDF.
    SurfaceResponse r = surface_response(material);
    r.diffuse = diffuse_beside_transmission(
        {.diffuse = scene_.diffuse_at(hit, r.diffuse), .translucent = r.translucent});
    const float w_diffuse = max_component(r.diffuse), w_metal = max_component(r.metal),
                w_glass = max_component(r.glass), w_translucent = max_component(r.translucent);
    const float w_lambert = w_diffuse + w_translucent;
    const float w_total = w_lambert + w_metal + w_glass;
    if (!(w_total > 0.0f)) break;
    float u = sampler.uniform() * w_total;
    if (u < w_lambert) {
      // Step 3a: diffuse reflection, or (with τ) diffuse transmission: next-event estimation
      // from that side, then a cosine-weighted bounce into its hemisphere (f·cos/pdf = ρ or τ).
      const bool through = u >= w_diffuse;
      const ShadingPoint side = through ? turned_over(point) : point;
      const glm::vec3 lobe = through ? r.translucent : r.diffuse;
      const float p = (through ? w_translucent : w_diffuse) / w_total;
      int shadow_rays = 0;
      const glm::vec3 e = sampled_irradiance(scene_, side, sampler, &shadow_rays);
      counts->shadow += static_cast<std::uint64_t>(shadow_rays);
      l += throughput * lobe * e * (std::numbers::inv_pi_v<float> / p);
      throughput *= lobe / p;
      const float u1 = sampler.uniform();  // named: argument order is unspecified
      const float u2 = sampler.uniform();
      direction = cosine_direction(side.normal, u1, u2);
      if (glm::dot(direction, side.offset_normal) <= 0.0f) break;  // under a bent normal
      origin = hit.position + scene_.epsilon() * side.offset_normal;
      bounce_pdf = glm::dot(direction, side.normal) * std::numbers::inv_pi_v<float>;
    } else if ((u -= w_lambert) < w_metal) {
      // Step 3b: mirror.
      const float p = w_metal / w_total;
      throughput *= schlick(r.metal, glm::dot(point.normal, point.to_viewer)) / p;
      direction = reflect_direction(direction, point.normal);
      origin = hit.position + scene_.epsilon() * point.offset_normal;
      bounce_pdf = 0.0f;
    } else {
      // Step 3c: glass: reflect with probability F, else refract (weights cancel to the tint).
      // A dispersive one makes a white path pick one wavelength, uniformly, its sRGB weight
      // (mean white) into the throughput; the index is that wavelength's from then on.
      const float p = w_glass / w_total;
      const bool dispersive = r.dispersion > 0.0f;
      if (dispersive && wavelength == 0.0f) {
        wavelength = sample_wavelength(sampler.uniform());
        throughput *= wavelength_rgb(wavelength);
      }
      const float ior = dispersive ? ior_at(r, wavelength) : r.ior;
      const float eta = front ? 1.0f / ior : ior;
      const float cos_i = glm::dot(point.normal, point.to_viewer);
      glm::vec3 t;
      const bool refracts = refract_direction(direction, point.normal, eta, &t);
      const float reflectance = refracts ? fresnel_dielectric(cos_i, eta) : 1.0f;
      throughput *= r.glass / p;
      if (sampler.uniform() < reflectance) {
        direction = reflect_direction(direction, point.normal);
        origin = hit.position + scene_.epsilon() * point.offset_normal;
      } else {
        direction = t;
        origin = hit.position - scene_.epsilon() * point.offset_normal;
      }
      if (dispersive)  // a drop's exact geometry (spectrum.h)
        origin = offset_along_ray(hit.position, direction, point.offset_normal, scene_.epsilon());
      bounce_pdf = 0.0f;
    }
    ++counts->secondary;

    // Step 4: Russian roulette once paths have a few bounces: unbiased, bounded cost.
    if (depth >= 3) {
      const float q = std::min(0.95f, max_component(throughput));
      if (sampler.uniform() >= q) break;
      throughput /= q;
    }
  }
  return l;
}

}  // namespace radlab
