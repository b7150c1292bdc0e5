#pragma once

#include <cstdint>

#include "raytrace/trace_scene.h"
#include "raytrace/tracers/tile_renderer.h"
#include "scene/pixel_shares.h"

namespace radlab {

struct PixelShareParams {
  int light_samples = 16;  // stratified shadow samples per area light at each pixel
  std::uint32_t seed = 0;
};

// The area lights' visible share at every pixel centre of the camera's view (PixelShares):
// the centre's ray traced into the scene, and at the point it hits, the area lights' shadow
// rays as the Whitted tracer draws them (area_light_packet: stratified over each light,
// weighted by the unoccluded integrand), their visible over their unoccluded irradiance. A
// point that sees all of the lights, or none, is exact whatever the samples; only penumbrae
// are noisy. At the centre, not over the pixel: contact shadows change within a pixel, where
// a point spread over it draws noise (the Cornell box at fixed settings, 256 samples: 1.83 %
// at the centres, 2.34 % at a jittered point, 1.86 % over 2 × 2 cells). Camera rays and
// shadow rays in packets, parallel over 8 × 8 tiles; deterministic for a seed.
PixelShares pixel_light_shares(const TraceScene& scene, const PinholeCamera& camera,
                               const PixelShareParams& params);

}  // namespace radlab
