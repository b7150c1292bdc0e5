#pragma once

#include <vector>

#include <glm/vec2.hpp>

#include "raytrace/lights/direct_light.h"
#include "raytrace/trace_params.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/integrator.h"
#include "raytrace/tracers/irradiance_cache.h"

namespace radlab {

// Whitted's backward ray tracer (1980): at each hit, emission, the diffuse term (see
// DiffuseMode), Phong highlights, and recursive mirror reflection and Fresnel-split refraction
// (total internal reflection included), until params.max_depth or until a ray's weight falls
// below params.min_weight.
class WhittedTracer final : public Integrator {
 public:
  WhittedTracer(const TraceScene& scene, const TraceParams& params);
  glm::vec3 radiance(const glm::vec3& origin, const glm::vec3& direction, Sampler& sampler,
                     RayCounts* counts) const override;
  const TraceScene* packet_scene() const override { return &scene_; }
  glm::vec3 radiance_from_hit(const glm::vec3& origin, const glm::vec3& direction,
                              const TraceHit* hit, Sampler& sampler,
                              RayCounts* counts) const override;
  // The packet's direct light at its first hits goes to whitted_direct_light_packet(): the
  // shadow rays in packets, the same image as one ray at a time.
  void radiance_from_hits(const glm::vec3& origin, const glm::vec3* directions,
                          const TraceHit* hits, const bool* found, int count, Sampler* samplers,
                          RayCounts* counts, glm::vec3* out) const override;

  // DiffuseMode::gather: camera rays' first hits take their final gather from `cache` where
  // one of its records reaches (null: none; it must outlive the renders that use it).
  void use_irradiance_cache(const IrradianceCache* cache) { cache_ = cache; }
  // Whether a hit on this surface takes a final gather.
  bool gathers_at(int surface) const;
  // A record's gather at `point`: `rays` rays (rounded up to a square) of their own random
  // stream, the mean radiance they bring, and Ward's R (*radius).
  // With `rays_out`, the rays themselves too (for set_gradients()).
  glm::vec3 record_radiance(const ShadingPoint& point, int rays, std::uint32_t stream,
                            RayCounts* counts, float* radius,
                            std::vector<GatherSample>* rays_out) const;
  const TraceScene& scene() const { return scene_; }

 private:
  // `wavelength` (nm) is the one a ray carries after a dispersive split (spectrum.h); 0: white.
  glm::vec3 trace(const glm::vec3& origin, const glm::vec3& direction, float weight, int depth,
                  Sampler& sampler, RayCounts* counts, float wavelength = 0.0f) const;
  // DiffuseMode::gather: the mean radiance the field sends towards `point` (see TraceParams).
  glm::vec3 gathered_radiance(const ShadingPoint& point, Sampler& sampler, RayCounts* counts) const;
  // The camera's first hits from the irradiance cache where it reaches, else gathered_radiance().
  glm::vec3 first_gather(const TraceHit& hit, const ShadingPoint& point, int depth,
                         Sampler& sampler, RayCounts* counts) const;
  // k × k gather rays at Sobol points first_index … (see gathered_radiance); each ray's point,
  // radiance and length go to *samples where given.
  glm::vec3 gather(const ShadingPoint& point, int k, std::uint32_t first_index, Sampler& sampler,
                   RayCounts* counts, std::vector<GatherSample>* samples) const;
  // One gather ray from `origin` along the cosine-weighted direction of u; *distance: how far
  // it went (left as it is where it met nothing).
  glm::vec3 gather_ray(const ShadingPoint& point, const glm::vec3& origin, const glm::vec2& u,
                       Sampler& sampler, RayCounts* counts, float* distance) const;
  // What a translucent surface lets through to `point` from its far side, times τ.
  glm::vec3 transmitted_radiance(const ShadingPoint& point, const SurfaceResponse& response,
                                 Sampler& sampler, RayCounts* counts) const;
  // Whether shade() takes direct light at a surface of this response.
  bool wants_direct_light(const SurfaceResponse& response) const;
  glm::vec3 shade(const TraceHit& hit, const glm::vec3& direction, float weight, int depth,
                  Sampler& sampler, RayCounts* counts, float wavelength = 0.0f) const;
  // shade() at the hit turned towards the ray (`point`, `front`: face_the_ray()); `direct`,
  // when given, is its direct light, already computed (by the packet).
  glm::vec3 shade_point(const TraceHit& hit, const ShadingPoint& point, bool front,
                        const glm::vec3& direction, float weight, int depth, Sampler& sampler,
                        RayCounts* counts, const DirectLight* direct,
                        float wavelength = 0.0f) const;
  // shade_point()'s Step 4 at a dispersive dielectric (whitted_dispersion.cpp): white light
  // splits into kWhittedWavelengths refracted rays, one wavelength each; a ray that carries a
  // wavelength refracts at that wavelength's index.
  glm::vec3 dispersive_dielectric(const TraceHit& hit, const ShadingPoint& point, bool front,
                                  const glm::vec3& direction, const SurfaceResponse& response,
                                  float weight, int depth, Sampler& sampler, RayCounts* counts,
                                  float wavelength) const;

  const TraceScene& scene_;
  TraceParams params_;
  std::vector<SurfaceResponse> responses_;  // per surface: surface_response() of its material
  const IrradianceCache* cache_ = nullptr;
};

}  // namespace radlab
