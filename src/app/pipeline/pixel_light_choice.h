#pragma once

#include <functional>
#include <utility>

namespace radlab {

// What `render --vertex-gather` draws of the area lights per pixel (DisplayMesh::lights): the
// correction pass of their exact falloff, and with it their shadows traced per pixel
// (scene/pixel_shares.h), each where under --time-limit it gains more than its time costs.

// What the per-pixel direct light's correction pass adds to a render (DisplayMesh::lights):
// one more draw of the scene, at one sample a pixel, with Lambert's formula in each pixel; by
// camera rays (the frame's FrameRenderer::embree), a ray a pixel and the formula a light.
double predicted_light_correction_seconds(double drawn_triangles);
double predicted_ray_light_correction_seconds(long long pixels, int lights);
// Whether that pass pays under --time-limit S: where the share of the shown radiance it
// changes (GatheredVertices::light_correction) is more than the error its time would cost.
bool light_correction_pays(double correction_share, double seconds, double time_limit);
// What it gains, in that model: the error it takes away less what its time costs the rest,
// both as shares of the radiance (> 0 where it pays; with no time limit, the first alone).
double light_correction_gain(double correction_share, double seconds, double time_limit);
// The shadow samples a light at each pixel under --time-limit S (0: none): `asked`, or
// kMostPixelShadowSamples where those take (`most_seconds`) at most
// kShareForMostPixelShadowSamples of S.
constexpr int kMostPixelShadowSamples = 256;
constexpr double kShareForMostPixelShadowSamples = 0.05;
// And where the samples asked for do not fit, as few as this (choose_pixel_light): the Cornell
// box at the fixed settings of S = 0.25's row (coarse elements, two gather passes), without the
// shadows 4.58 %, with 32 samples 4.00 %, with 64 3.94 %.
constexpr int kFewestPixelShadowSamples = 32;
// Fewer samples' noise costs less than the shadows correct where they correct at least this
// much more of the radiance than the falloff alone: the teapot box's contact shadows (6.9
// against 1.6 %) at fixed settings (coarse patches of 4 × 4 elements, two passes of 25 rays, a
// 4 × 4 frame): 64 / 16 / 8 / 4 samples 2.56 / 2.59 / 2.64 / 2.75 %, none 4.66 %; the Cornell
// box's (2.6 against 1.1 %) do not (2.05 % without them, 2.43 % at 16). There the shadows may
// take as few as kFewestOutweighingShadowSamples rather than be left out.
constexpr double kShadowsOutweighTheirNoise = 0.03;
constexpr int kFewestOutweighingShadowSamples = 4;
// And they may take the frame down to 2 × 2 samples a pixel (kEnoughFrameSamples elsewhere):
// the teapot box at those settings, 2 × 2 with 16 samples 4.19 %, 3 × 3 without 5.02 % (but
// 1 × 1 with them 6.31 %).
constexpr int kFramesSamplesForOutweighingShadows = 2;
int pixel_shadow_samples_within(int asked, double time_limit, double most_seconds);
// Whether the shadows per pixel may take `seconds` of S: kLargestPixelShadowsShare of it at
// most. Below 64 samples their noise costs more than they correct (the Cornell box at fixed
// settings: 2.05 % without them, 2.43 % at 16 samples, 1.93 % at 64, 1.85 % at 256), and 64
// take 20-50 ms at 128².
constexpr double kLargestPixelShadowsShare = 0.15;
// The frame's samples a pixel (along each axis) that the shadows per pixel may take it down to.
// Since they are taken over the pixel where a shadow's edge passes (raytrace/pixel_light_shares.h)
// they win over more frame samples wherever measured: at fixed settings (coarse patches of 4 × 4
// elements, two passes of 25 rays a vertex), the shadows with a 4 × 4 frame / none with 8 × 8:
// the sphere box 2.76 / 3.46 %, the teapot box 2.56 / 4.56 %, the Cornell box 4.97 / 5.65 %.
// Under render --time-limit S, two runs each, 8 × 8 kept (as before, unless the shadows
// corrected 2 % more of the radiance than the falloff alone) / 4 × 4: the Cornell box at S = 0.2
// 3.84 / 2.85 %, at 0.3 3.07 / 2.70-2.87 %; the occluded box at 0.3 10.5-11.0 / 7.3-7.4 %, at
// 0.35 6.38 / 6.61 %; the sphere and teapot boxes within their runs' spread.
constexpr int kEnoughFrameSamples = 4;
bool pixel_shadows_pay(double seconds, double time_limit);
// What tracing the area lights' visible share at every pixel takes (render --pixel-shadows:
// the scene's ray tracing BVH, a camera ray a pixel, a shadow ray a light and sample), at a
// typical scene's cost of a ray.
double predicted_pixel_shadow_seconds(double scene_triangles, long long pixels, int lights,
                                      int samples);
// The same, the BVH built, from a pilot's time on this scene and view: `pilot_seconds` for
// `pilot_pixels` at `pilot_samples`, scaled to `pixels` at `samples` (a camera ray taken as
// kCameraRayInShadowRays shadow rays).
constexpr double kCameraRayInShadowRays = 2.0;
double pixel_shadow_seconds_from_pilot(double pilot_seconds, long long pilot_pixels,
                                       int pilot_samples, long long pixels, int lights,
                                       int samples);
// The probe's two answers (GatheredVertices::light_correction, light_correction_shadows), what
// was asked for, and what the passes would cost.
struct PixelLightInputs {
  double falloff = 0.0, with_shadows = 0.0;           // the shares of the radiance each corrects
  bool direct = true, shadows = true;                 // --pixel-direct, --pixel-shadows
  int asked_samples = 64;                             // --pixel-shadow-samples
  double time_limit = 0.0;                            // S, or 0: none
  double correction_seconds = 0.0;                    // predicted_light_correction_seconds
  std::function<double(int samples)> shadow_seconds;  // predicted_pixel_shadow_seconds
  // The frame's samples a pixel and its emitters' edges' (plan_frame_within's supersample and
  // edge_supersample) were `reserve` seconds more kept back; empty: the samples are not the
  // time limit's to choose.
  std::function<std::pair<int, int>(double reserve)> frame_samples;
};
struct PixelLightChoice {
  bool direct = false;   // the correction pass
  bool shadows = false;  // with the shares traced per pixel
  int shadow_samples = 0;
  double correction_seconds = 0.0, shadow_seconds = 0.0;  // predicted, of what is chosen
};
// Without a time limit, what was asked for. With one: the shadows where they take 15 % of S at
// most, leave the frame its samples a pixel and gain more than the falloff's correction alone
// (light_correction_gain), at kMostPixelShadowSamples where those fit, else at the samples
// asked for, else at kFewestPixelShadowSamples; then the pass where what it corrects (with the
// shadows or without) pays.
PixelLightChoice choose_pixel_light(const PixelLightInputs& in);

}  // namespace radlab
