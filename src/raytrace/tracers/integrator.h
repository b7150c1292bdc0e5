#pragma once

#include <cstdint>

#include <glm/vec3.hpp>

#include "raytrace/sampler.h"
#include "raytrace/trace_scene.h"

namespace radlab {

// Rays traced, by kind, for the rays-per-second figures.
struct RayCounts {
  std::uint64_t camera = 0;
  std::uint64_t shadow = 0;
  std::uint64_t secondary = 0;   // reflected, refracted, bounced
  std::uint64_t non_finite = 0;  // samples dropped because they were NaN or infinite
  std::uint64_t total() const { return camera + shadow + secondary; }
  void add(const RayCounts& o) {
    camera += o.camera;
    shadow += o.shadow;
    secondary += o.secondary;
    non_finite += o.non_finite;
  }
};

// Radiance along a camera ray: what the Whitted and path tracers have in common, so that one
// tile loop and one progressive accumulator serve both.
class Integrator {
 public:
  virtual ~Integrator() = default;
  // Radiance arriving at `origin` from `direction` (unit); the sampler is this camera
  // sample's own. Counts the rays it traces (the camera ray included) into `counts`.
  virtual glm::vec3 radiance(const glm::vec3& origin, const glm::vec3& direction, Sampler& sampler,
                             RayCounts* counts) const = 0;
  // An integrator that can shade from a first hit traced elsewhere (in a packet of camera
  // rays) names the scene the packet goes to; null: the tile loop calls radiance().
  virtual const TraceScene* packet_scene() const { return nullptr; }
  // As radiance(), with the camera ray already traced: `hit` is null where it hit nothing.
  virtual glm::vec3 radiance_from_hit(const glm::vec3& origin, const glm::vec3& direction,
                                      const TraceHit* hit, Sampler& sampler,
                                      RayCounts* counts) const {
    (void)hit;
    return radiance(origin, direction, sampler, counts);
  }
  // radiance_from_hit() for a packet of `count` camera rays (at most TraceScene::kPacketSize)
  // from `origin`: hits[i] counts where found[i]; samplers[i] is ray i's own; the radiance goes
  // to out[i]. One by one here; an integrator may share work across the packet.
  virtual void radiance_from_hits(const glm::vec3& origin, const glm::vec3* directions,
                                  const TraceHit* hits, const bool* found, int count,
                                  Sampler* samplers, RayCounts* counts, glm::vec3* out) const {
    for (int i = 0; i < count; ++i) {
      out[i] = radiance_from_hit(origin, directions[i], found[i] ? &hits[i] : nullptr, samplers[i],
                                 counts);
    }
  }
};

}  // namespace radlab
