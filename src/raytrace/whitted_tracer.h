#pragma once

#include "raytrace/direct_light.h"
#include "raytrace/integrator.h"
#include "raytrace/trace_params.h"
#include "raytrace/trace_scene.h"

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

 private:
  glm::vec3 trace(const glm::vec3& origin, const glm::vec3& direction, float weight, int depth,
                  Sampler& sampler, RayCounts* counts) const;
  // DiffuseMode::gather: the mean radiance the field sends towards `point` (see TraceParams).
  glm::vec3 gathered_radiance(const ShadingPoint& point, Sampler& sampler, RayCounts* counts) const;
  glm::vec3 shade(const TraceHit& hit, const glm::vec3& direction, float weight, int depth,
                  Sampler& sampler, RayCounts* counts) const;

  const TraceScene& scene_;
  TraceParams params_;
};

}  // namespace radlab
