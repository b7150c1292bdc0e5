#pragma once

#include "raytrace/trace_params.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/integrator.h"

namespace radlab {

// An unbiased reference path tracer on the same scene: cosine-weighted diffuse bounces,
// next-event estimation on emitters and punctual lights, mirror and Fresnel-sampled glass
// lobes, Russian roulette after three bounces. Emitters found both ways (a light sample and a
// diffuse bounce) are weighted by the power heuristic, so nothing is counted twice and small
// distances (corners of a glowing furnace) stay quiet. params.max_depth bounds the path length;
// Phong highlights and the diffuse field are Whitted-only.
class PathTracer final : public Integrator {
 public:
  PathTracer(const TraceScene& scene, const TraceParams& params);
  glm::vec3 radiance(const glm::vec3& origin, const glm::vec3& direction, Sampler& sampler,
                     RayCounts* counts) const override;

 private:
  const TraceScene& scene_;
  TraceParams params_;
};

}  // namespace radlab
