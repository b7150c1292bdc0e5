// The Whitted tracer at a dispersive dielectric (KHR_materials_dispersion): Step 4 of
// shade_point() with the index a function of wavelength.

#include <glm/geometric.hpp>

#include "raytrace/optics.h"
#include "raytrace/spectrum.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {

glm::vec3 WhittedTracer::dispersive_dielectric(const TraceHit& hit, const ShadingPoint& point,
                                               bool front, const glm::vec3& direction,
                                               const SurfaceResponse& response, float weight,
                                               int depth, Sampler& sampler, RayCounts* counts,
                                               float wavelength) const {
  const float cos_i = glm::dot(point.normal, point.to_viewer);
  const float glass = max_component(response.glass);
  const glm::vec3 r = reflect_direction(direction, point.normal);

  // One ray on, `share` of this one's light (Fresnel's), `colour` its spectral weight. Below
  // min_weight a ray here plays Russian roulette instead of stopping, a survivor carrying
  // 1 / its chance, so that the bows' faint rays count on average: a drop's secondary bow is
  // rays of weight T·R·R·T, 0.02 at its own ray (R 0.16, near the critical angle) but 0.001
  // a little inside the drop, and the plain cut loses about a tenth of its light.
  const auto follow = [&](const glm::vec3& d, float share, const glm::vec3& colour,
                          float lambda) -> glm::vec3 {
    float w = weight * share * glass;
    float gain = 1.0f;
    if (w < params_.min_weight) {
      if (!(w > 0.0f) || sampler.uniform() * params_.min_weight >= w) return glm::vec3(0.0f);
      gain = params_.min_weight / w;
      w = params_.min_weight;
    }
    ++counts->secondary;
    return (gain * share) * colour * response.glass *
           trace(offset_along_ray(hit.position, d, point.offset_normal, scene_.epsilon()), d, w,
                 depth + 1, sampler, counts, lambda);
  };

  // Step 1: a ray of one wavelength: Fresnel's split at that wavelength's index, as for any
  // dielectric; the new rays carry the wavelength on.
  if (wavelength > 0.0f) {
    const float ior = ior_at(response, wavelength);
    const float eta = front ? 1.0f / ior : ior;
    glm::vec3 t;
    const bool refracts = refract_direction(direction, point.normal, eta, &t);
    const float reflectance = refracts ? fresnel_dielectric(cos_i, eta) : 1.0f;
    glm::vec3 l = follow(r, reflectance, glm::vec3(1.0f), wavelength);
    if (refracts) l += follow(t, 1.0f - reflectance, glm::vec3(1.0f), wavelength);
    return l;
  }

  // Step 2: white light. The reflected ray leaves alike at every wavelength: one white ray,
  // Fresnel's share at the d line.
  const float eta_d = front ? 1.0f / response.ior : response.ior;
  glm::vec3 t_d;
  const bool refracts_d = refract_direction(direction, point.normal, eta_d, &t_d);
  glm::vec3 l =
      follow(r, refracts_d ? fresnel_dielectric(cos_i, eta_d) : 1.0f, glm::vec3(1.0f), 0.0f);

  // Step 3: the refracted light splits: kWhittedWavelengths rays, stratified over the visible
  // range with one jitter, each weighted by its wavelength's sRGB (whose mean is white) over
  // the count. Each keeps the full weight for the cut-off: it stands for its whole channel.
  const float jitter = sampler.uniform();
  for (int k = 0; k < kWhittedWavelengths; ++k) {
    const float lambda = sample_wavelength((static_cast<float>(k) + jitter) / kWhittedWavelengths);
    const float ior = ior_at(response, lambda);
    const float eta = front ? 1.0f / ior : ior;
    glm::vec3 t;
    if (!refract_direction(direction, point.normal, eta, &t)) continue;
    l += follow(t, 1.0f - fresnel_dielectric(cos_i, eta),
                wavelength_rgb(lambda) * (1.0f / kWhittedWavelengths), lambda);
  }
  return l;
}

}  // namespace radlab
