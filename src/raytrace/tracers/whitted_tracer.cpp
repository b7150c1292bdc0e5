#include "raytrace/tracers/whitted_tracer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include <glm/geometric.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/low_discrepancy.h"
#include "raytrace/optics.h"

namespace radlab {

WhittedTracer::WhittedTracer(const TraceScene& scene, const TraceParams& params)
    : scene_(scene), params_(params) {
  const std::size_t surfaces = scene.scene().surfaces.size();
  responses_.reserve(surfaces);
  for (std::size_t s = 0; s < surfaces; ++s)
    responses_.push_back(surface_response(scene.material(static_cast<int>(s))));
}

glm::vec3 WhittedTracer::radiance(const glm::vec3& origin, const glm::vec3& direction,
                                  Sampler& sampler, RayCounts* counts) const {
  ++counts->camera;
  return trace(origin, direction, 1.0f, 0, sampler, counts);
}

glm::vec3 WhittedTracer::trace(const glm::vec3& origin, const glm::vec3& direction, float weight,
                               int depth, Sampler& sampler, RayCounts* counts,
                               float wavelength) const {
  TraceHit hit;
  if (!scene_.intersect(origin, direction, std::numeric_limits<float>::infinity(), &hit,
                        depth == 0)) {
    return scene_.sky_radiance(direction);  // nothing out there but the sky, if any
  }
  return shade(hit, direction, weight, depth, sampler, counts, wavelength);
}

glm::vec3 WhittedTracer::radiance_from_hit(const glm::vec3& origin, const glm::vec3& direction,
                                           const TraceHit* hit, Sampler& sampler,
                                           RayCounts* counts) const {
  (void)origin;
  ++counts->camera;
  return hit ? shade(*hit, direction, 1.0f, 0, sampler, counts) : scene_.sky_radiance(direction);
}

void WhittedTracer::radiance_from_hits(const glm::vec3& origin, const glm::vec3* directions,
                                       const TraceHit* hits, const bool* found, int count,
                                       Sampler* samplers, RayCounts* counts, glm::vec3* out) const {
  (void)origin;
  constexpr int kN = TraceScene::kPacketSize;
  // Step 1: the points the packet lights, as shade() sees them.
  std::array<ShadingPoint, kN> points;
  std::array<const SurfaceResponse*, kN> responses;
  std::array<bool, kN> front, lit;
  bool any = false;
  for (int i = 0; i < count; ++i) {
    lit[i] = false;
    if (!found[i]) continue;
    face_the_ray(hits[i], directions[i], &points[i], &front[i]);
    responses[i] = &responses_[hits[i].surface];
    lit[i] = wants_direct_light(*responses[i]);
    any = any || lit[i];
  }
  // Step 2: their direct light, the shadow rays in packets; each sampler draws for it first,
  // as in shade().
  std::array<DirectLight, kN> direct;
  if (any) {
    whitted_direct_light_packet(scene_, points.data(), responses.data(), lit.data(), count,
                                params_.light_samples, samplers, direct.data(),
                                params_.light_samples_across_passes);
  }
  // Step 3: the rest of each one's shading (gathers, reflections) one by one.
  for (int i = 0; i < count; ++i) {
    ++counts->camera;
    out[i] = found[i] ? shade_point(hits[i], points[i], front[i], directions[i], 1.0f, 0,
                                    samplers[i], counts, lit[i] ? &direct[i] : nullptr)
                      : scene_.sky_radiance(directions[i]);
  }
}

bool WhittedTracer::wants_direct_light(const SurfaceResponse& response) const {
  return params_.diffuse != DiffuseMode::gouraud &&
         (max_component(response.diffuse) > 0.0f || response.phong_exponent > 0.0f ||
          max_component(response.translucent) > 0.0f);
}

glm::vec3 WhittedTracer::transmitted_radiance(const ShadingPoint& point,
                                              const SurfaceResponse& response, Sampler& sampler,
                                              RayCounts* counts) const {
  // τ/π ∫ L cos θ dω over the far hemisphere: its direct light by shadow rays from that side,
  // plus (gather) its indirect light by a final gather there, or (direct) the ambient. In the
  // two-pass view the indirect part needs no rays: the near side's field value is
  // ρH_near + τH_far of the radiosity solution (radiosity/meshing/translucent_mesh.h), the far
  // side's transmitted light included.
  const ShadingPoint far = turned_over(point);
  SurfaceResponse lambert;
  lambert.diffuse = response.translucent;
  const DirectLight direct =
      whitted_direct_light(scene_, far, lambert, params_.light_samples, sampler);
  counts->shadow += static_cast<std::uint64_t>(direct.shadow_rays);
  glm::vec3 l = response.translucent * direct.irradiance * std::numbers::inv_pi_v<float>;
  if (params_.diffuse == DiffuseMode::gather)
    l += response.translucent * gathered_radiance(far, sampler, counts);
  else if (params_.diffuse == DiffuseMode::direct)
    l += response.translucent * params_.ambient;
  return l;
}

glm::vec3 WhittedTracer::gathered_radiance(const ShadingPoint& point, Sampler& sampler,
                                           RayCounts* counts) const {
  const int k =
      std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<float>(params_.gather_rays)))));
  return gather(point, k, sampler.sample_index() * static_cast<std::uint32_t>(k * k), sampler,
                counts, nullptr);
}

glm::vec3 WhittedTracer::gather(const ShadingPoint& point, int k, std::uint32_t first_index,
                                Sampler& sampler, RayCounts* counts,
                                std::vector<GatherSample>* samples) const {
  // With cosine-weighted directions, ρ/π ∫ L cos θ dω is ρ times the mean incoming radiance;
  // the caller multiplies by ρ. What arrives from a point y is what y reflects: its direct
  // light, computed here with a shadow ray so that shadows are exact wherever the gather
  // lands, plus the field's indirect radiance, which the mesh resolves well because indirect
  // light varies slowly. Emission is left out: the shadow rays at `point` counted it.
  const glm::vec3 origin = point.position + scene_.epsilon() * point.offset_normal;
  glm::vec3 sum(0.0f);
  for (int i = 0; i < k; ++i) {
    for (int j = 0; j < k; ++j) {
      const auto index = first_index + static_cast<std::uint32_t>(i * k + j);
      const glm::vec2 u = sobol_2d(index, sampler.pixel_scramble(0), sampler.pixel_scramble(1));
      float distance = std::numeric_limits<float>::infinity();
      const glm::vec3 l = gather_ray(point, origin, u, sampler, counts, &distance);
      sum += l;
      if (samples) samples->push_back({u.x, u.y, l, distance});
    }
  }
  return sum / static_cast<float>(k * k);
}

glm::vec3 WhittedTracer::gather_ray(const ShadingPoint& point, const glm::vec3& origin,
                                    const glm::vec2& u, Sampler& sampler, RayCounts* counts,
                                    float* distance) const {
  const glm::vec3 w = cosine_direction(point.normal, u.x, u.y);
  if (glm::dot(w, point.offset_normal) <= 0.0f) return glm::vec3(0.0f);  // under a bent normal
  ++counts->secondary;
  TraceHit hit;
  if (!scene_.intersect(origin, w, std::numeric_limits<float>::infinity(), &hit))
    return glm::vec3(0.0f);
  *distance = hit.t;
  SurfaceResponse response = responses_[hit.surface];
  response.diffuse = scene_.diffuse_at(hit, response.diffuse);
  const bool translucent = max_component(response.translucent) > 0.0f;
  if (!(max_component(response.diffuse) > 0.0f) && !translucent) return glm::vec3(0.0f);
  bool front = false;
  const ShadingPoint y = shading_point(hit, w, &front);
  // Inside a solid, or behind a one-sided wall: no light comes out (a translucent surface has
  // light on both sides).
  if (!front && !translucent) return glm::vec3(0.0f);
  if (params_.gather_reads_field_total) return scene_.field_radiance(hit, false, !front);
  SurfaceResponse lambert = response;
  lambert.phong_exponent = 0.0f;  // the diffuse part only: glossy paths are the tracer's
  const DirectLight direct = whitted_direct_light(scene_, y, lambert, 1, sampler);
  counts->shadow += static_cast<std::uint64_t>(direct.shadow_rays);
  glm::vec3 l = response.diffuse * direct.irradiance * std::numbers::inv_pi_v<float> +
                scene_.field_radiance(hit, false, !front);
  if (translucent) {
    // What y lets through from its far side's direct light, one more shadow ray.
    const DirectLight through = whitted_direct_light(scene_, turned_over(y), lambert, 1, sampler);
    counts->shadow += static_cast<std::uint64_t>(through.shadow_rays);
    l += response.translucent * through.irradiance * std::numbers::inv_pi_v<float>;
  }
  return l;
}

glm::vec3 WhittedTracer::first_gather(const TraceHit& hit, const ShadingPoint& point, int depth,
                                      Sampler& sampler, RayCounts* counts) const {
  glm::vec3 cached;
  if (depth == 0 && cache_ && cache_->lookup(point.position, point.normal, hit.surface, &cached))
    return cached;
  return gathered_radiance(point, sampler, counts);
}

bool WhittedTracer::gathers_at(int surface) const {
  return params_.diffuse == DiffuseMode::gather &&
         max_component(responses_[surface].diffuse) > 0.0f;
}

glm::vec3 WhittedTracer::record_radiance(const ShadingPoint& point, int rays, std::uint32_t stream,
                                         RayCounts* counts, float* radius,
                                         std::vector<GatherSample>* rays_out) const {
  const int k = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<float>(rays)))));
  Sampler sampler(params_.seed, stream, 0);
  std::vector<GatherSample> samples;
  samples.reserve(static_cast<std::size_t>(k * k));
  const glm::vec3 l = gather(point, k, 0, sampler, counts, &samples);
  // Ward's R, the harmonic mean of the rays' lengths (a ray that meets nothing counts as
  // infinitely long).
  double inverse = 0.0;
  for (const GatherSample& s : samples)
    if (std::isfinite(s.distance) && s.distance > 0.0f) inverse += 1.0 / s.distance;
  *radius = inverse > 0.0 ? static_cast<float>(static_cast<double>(k * k) / inverse)
                          : std::numeric_limits<float>::infinity();
  if (rays_out) *rays_out = std::move(samples);
  return l;
}

glm::vec3 WhittedTracer::shade(const TraceHit& hit, const glm::vec3& direction, float weight,
                               int depth, Sampler& sampler, RayCounts* counts,
                               float wavelength) const {
  bool front = false;
  ShadingPoint point;
  face_the_ray(hit, direction, &point, &front);
  return shade_point(hit, point, front, direction, weight, depth, sampler, counts, nullptr,
                     wavelength);
}

glm::vec3 WhittedTracer::shade_point(const TraceHit& hit, const ShadingPoint& point, bool front,
                                     const glm::vec3& direction, float weight, int depth,
                                     Sampler& sampler, RayCounts* counts,
                                     const DirectLight* precomputed, float wavelength) const {
  // A textured surface's ρ is its texture's at the hit.
  SurfaceResponse textured_response;
  const SurfaceResponse* base = &responses_[hit.surface];
  if (scene_.textured(hit.surface)) {
    textured_response = *base;
    textured_response.diffuse = scene_.diffuse_at(hit, base->diffuse);
    base = &textured_response;
  }
  const SurfaceResponse& response = *base;
  glm::vec3 l(0.0f);

  // Step 1: emission, seen from the emitting side (the Gouraud field already holds it).
  if (front && params_.diffuse != DiffuseMode::gouraud) l += scene_.emission_at(hit);

  // Step 2: the diffuse term and the highlights.
  // A translucent surface's field differs by side: the side the ray sees.
  if (params_.diffuse == DiffuseMode::gouraud) {
    l += scene_.field_radiance(hit, false, !front);
  } else if (wants_direct_light(response)) {
    const DirectLight direct =
        precomputed ? *precomputed
                    : whitted_direct_light(scene_, point, response, params_.light_samples, sampler,
                                           depth == 0 && params_.light_samples_across_passes);
    counts->shadow += static_cast<std::uint64_t>(direct.shadow_rays);
    l += response.diffuse * direct.irradiance * std::numbers::inv_pi_v<float> + direct.highlight;
    if (params_.diffuse == DiffuseMode::radiosity)
      l += scene_.field_radiance(hit, false, !front);
    else if (params_.diffuse == DiffuseMode::gather)
      l += response.diffuse * first_gather(hit, point, depth, sampler, counts);
    else
      l += response.diffuse * params_.ambient;
    // Step 2b: diffuse transmission: light arriving on the far side, scattered evenly.
    if (max_component(response.translucent) > 0.0f)
      l += transmitted_radiance(point, response, sampler, counts);
  }
  if (depth + 1 >= params_.max_depth) return l;

  // Step 3: mirror reflection, Schlick's Fresnel on the metal's colour.
  const float cos_i = glm::dot(point.normal, point.to_viewer);
  if (max_component(response.metal) > 0.0f) {
    const glm::vec3 f = schlick(response.metal, cos_i);
    if (weight * max_component(f) >= params_.min_weight) {
      ++counts->secondary;
      const glm::vec3 r = reflect_direction(direction, point.normal);
      l += f * trace(hit.position + scene_.epsilon() * point.offset_normal, r,
                     weight * max_component(f), depth + 1, sampler, counts, wavelength);
    }
  }

  // Step 4: a dielectric: Fresnel splits the weight between the reflected and the refracted
  // ray; closed meshes are solid, so leaving through a back face goes from glass to air. A
  // dispersive one bends each wavelength its own way (whitted_dispersion.cpp).
  if (max_component(response.glass) > 0.0f && response.dispersion > 0.0f) {
    l += dispersive_dielectric(hit, point, front, direction, response, weight, depth, sampler,
                               counts, wavelength);
  } else if (max_component(response.glass) > 0.0f) {
    const float eta = front ? 1.0f / response.ior : response.ior;
    glm::vec3 t;
    const bool refracts = refract_direction(direction, point.normal, eta, &t);
    const float reflectance = refracts ? fresnel_dielectric(cos_i, eta) : 1.0f;
    const float w_reflect = weight * reflectance * max_component(response.glass);
    if (w_reflect >= params_.min_weight) {
      ++counts->secondary;
      const glm::vec3 r = reflect_direction(direction, point.normal);
      l += response.glass * reflectance *
           trace(hit.position + scene_.epsilon() * point.offset_normal, r, w_reflect, depth + 1,
                 sampler, counts, wavelength);
    }
    const float w_refract = weight * (1.0f - reflectance) * max_component(response.glass);
    if (refracts && w_refract >= params_.min_weight) {
      ++counts->secondary;
      l += response.glass * (1.0f - reflectance) *
           trace(hit.position - scene_.epsilon() * point.offset_normal, t, w_refract, depth + 1,
                 sampler, counts, wavelength);
    }
  }
  return l;
}

}  // namespace radlab
