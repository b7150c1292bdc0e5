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

// The area lights' visible share at every pixel of the camera's view (PixelShares): the
// centre's ray traced into the scene, and at the point it hits, the area lights' shadow rays
// as the Whitted tracer draws them (area_light_packet: stratified over each light, weighted by
// the unoccluded integrand), their visible over their unoccluded irradiance. A point that sees
// all of the lights, or none, is exact whatever the samples; only penumbrae are noisy. At the
// centre, but where a shadow's edge passes (the share steps to a neighbour's), over the pixel:
// four more points on a 2 × 2 grid within it, pooled with the centre where they see its
// surface. A pixel the edge crosses then takes its part of each side, as the box filter of the
// references does, where its centre alone gave it all of one (the teapot box at fixed
// settings, 36 and 400 rays a vertex: 2.13 -> 2.01 %, 1.80 -> 1.66 %; the shadows per pixel's
// time 24 -> 30 ms). Not everywhere: contact shadows change within a pixel, where points
// spread over it draw noise (the Cornell box at fixed settings, 256 samples: 1.83 % at the
// centres, 2.34 % at a jittered point, 1.86 % over 2 × 2 cells). Camera rays and shadow rays
// in packets, parallel over 8 × 8 tiles and the edge pixels; deterministic for a seed.
PixelShares pixel_light_shares(const TraceScene& scene, const PinholeCamera& camera,
                               const PixelShareParams& params);

}  // namespace radlab
