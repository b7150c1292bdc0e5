#pragma once

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "raytrace/optics.h"
#include "raytrace/sampler.h"
#include "raytrace/trace_scene.h"

namespace radlab {

// A point being lit: where, which way it faces (the side the ray came from), and where the
// viewer is (for highlights).
struct ShadingPoint {
  glm::vec3 position{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};         // shading normal, on the viewer's side
  glm::vec3 offset_normal{0.0f, 0.0f, 1.0f};  // geometric normal, on the viewer's side
  glm::vec3 to_viewer{0.0f, 0.0f, 1.0f};
};

// The point a ray hit, turned to face the way the ray came; `front` says whether that is the
// side glTF's winding calls front. Written in place (a packet's points go straight into their
// array).
inline void face_the_ray(const TraceHit& hit, const glm::vec3& direction, ShadingPoint* point,
                         bool* front) {
  *front = glm::dot(direction, hit.geometric_normal) < 0.0f;
  const float side = *front ? 1.0f : -1.0f;
  point->position = hit.position;
  point->normal = side * hit.shading_normal;
  point->offset_normal = side * hit.geometric_normal;
  point->to_viewer = -direction;
}

inline ShadingPoint shading_point(const TraceHit& hit, const glm::vec3& direction, bool* front) {
  ShadingPoint point;
  face_the_ray(hit, direction, &point, front);
  return point;
}

// The same point seen from the far side: where a translucent surface's transmitted light is
// gathered (shadow rays and bounces leave from that side).
inline ShadingPoint turned_over(const ShadingPoint& point) {
  ShadingPoint far = point;
  far.normal = -point.normal;
  far.offset_normal = -point.offset_normal;
  far.to_viewer = -point.to_viewer;
  return far;
}

struct DirectLight {
  glm::vec3 irradiance{0.0f};  // W/m² arriving from lights and emitters, shadows included
  glm::vec3 highlight{0.0f};   // reflected radiance of the Phong lobe
  int shadow_rays = 0;
  // The area lights' share of `irradiance`, and what they would give unoccluded (Lambert's
  // formula, summed over the lights a sample of which reached the point's front): their ratio
  // is the point's visible share of them, which a renderer may carry where the exact
  // unoccluded irradiance is cheap to recompute (the Gouraud view's per-pixel direct light).
  glm::vec3 area_irradiance{0.0f};
  glm::vec3 area_unoccluded{0.0f};
};

// The visible share of the area lights' light, per channel: `irradiance` (shadowed) over
// `unoccluded`, at most 1; 1 in a channel no light reaches.
glm::vec3 visible_share(const glm::vec3& irradiance, const glm::vec3& unoccluded);
inline glm::vec3 visible_share(const DirectLight& d) {
  return visible_share(d.area_irradiance, d.area_unoccluded);
}

// Lambert's formula: the irradiance at `point` (normal `normal`) from a uniform Lambertian
// triangle of radiance `radiance` that emits on its normal's side, clipped to the half-space in
// front of the point. Exact; no occlusion.
glm::vec3 triangle_irradiance(const EmitterTriangle& emitter, const glm::vec3& point,
                              const glm::vec3& normal);

// The Whitted tracer's direct light: every punctual light with one shadow ray, and every
// emissive triangle as an area light: its exact unoccluded irradiance times its visible share,
// estimated from `light_samples` stratified, jittered points weighted by the unoccluded
// integrand (so a fully lit or fully shadowed point is exact; only penumbrae are noisy).
// Lights behind the point cost no ray. The scene's sky counts as one more area light, its
// `light_samples` directions cosine-weighted about the normal (its exact unoccluded irradiance
// times the visible share); its sun is one of the punctual lights.
//
// `across_passes`: an area light's k × k points are instead points sample_index·k² … of Sobol's
// (0, 2)-sequence (raytrace/low_discrepancy.h), digitally shifted per pixel and light, so that a
// pixel's passes together stratify the light as one grid of k² times their number would (each
// pass's own points one a cell as well, k² a power of two), where independent jitter leaves a
// penumbra's noise at 1/√passes. Only for a camera hit's own sampler: a sampler shared by
// several shading points (a gather's landings) would give them all the same points.
DirectLight whitted_direct_light(const TraceScene& scene, const ShadingPoint& point,
                                 const SurfaceResponse& response, int light_samples,
                                 Sampler& sampler, bool across_passes = false);

// whitted_direct_light() for a packet of up to TraceScene::kPacketSize points (neighbouring
// camera hits), where active[i]: the shadow rays towards each light, and towards each cell of
// an area light's grid, go to Embree as one packet, and a light's constants are worked out
// once for them all. Each point's sampler draws what whitted_direct_light() would draw, in the
// same order, and out[i] is what it would return (the same arithmetic, operation for
// operation); out[i] is zero where the point is inactive.
void whitted_direct_light_packet(const TraceScene& scene, const ShadingPoint* points,
                                 const SurfaceResponse* const* responses, const bool* active,
                                 int count, int light_samples, Sampler* samplers, DirectLight* out,
                                 bool across_passes = false);

// The area lights' part of whitted_direct_light_packet alone (no punctual light, no sky):
// irradiance, area_irradiance and area_unoccluded of the emissive triangles, each sampler
// drawing what whitted_direct_light_packet would draw for them. Where only their visible share
// is wanted (the Gouraud view's shadows per pixel, raytrace/pixel_light_shares.h).
void area_light_packet(const TraceScene& scene, const ShadingPoint* points,
                       const SurfaceResponse* const* responses, const bool* active, int count,
                       int light_samples, Sampler* samplers, DirectLight* out);

// The power heuristic (Veach 1997, β = 2) for a sample drawn with density `a` where the other
// strategy would have had density `b`.
inline float power_heuristic(float a, float b) { return a * a / (a * a + b * b); }

// The path tracer's next-event estimate of the irradiance: every punctual light (the sun
// too), plus one point on one emitter picked by power, that one weighted by the power
// heuristic against the cosine-weighted bounce that could also have found it (the bounce adds
// the rest). The sky is left to the bounces, which sample it by its cosine already.
glm::vec3 sampled_irradiance(const TraceScene& scene, const ShadingPoint& point, Sampler& sampler,
                             int* shadow_rays);

}  // namespace radlab
