#pragma once

#include <cstdint>

#include "core/image.h"
#include "raytrace/tracers/integrator.h"
#include "raytrace/tracers/tile_renderer.h"
#include "scene/scene.h"

namespace radlab {

// A ray-traced image refined over frames, for the viewer: each pass adds one sample per pixel
// to a running sum; restart() drops it (the camera moved or the window changed size).
class ProgressiveTrace {
 public:
  // The integrator must outlive this.
  explicit ProgressiveTrace(const Integrator& integrator, std::uint32_t seed = 0);

  void restart(const Camera& camera, int width, int height);
  // Adds 1-spp passes until `budget_seconds` have gone (at least one pass, so a slow scene
  // still converges). Returns the passes added.
  int refine(double budget_seconds);
  // The mean of the passes so far (black before the first).
  const Image& image() const { return image_; }
  int samples() const { return samples_; }
  const RayCounts& counts() const { return counts_; }

 private:
  const Integrator& integrator_;
  std::uint32_t seed_;
  PinholeCamera camera_{Camera{}, 1, 1};
  Image sum_, image_;
  int samples_ = 0;
  RayCounts counts_;
};

}  // namespace radlab
