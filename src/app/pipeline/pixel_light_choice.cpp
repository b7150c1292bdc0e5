#include "app/pipeline/pixel_light_choice.h"

#include <algorithm>
#include <cmath>

namespace radlab {

double predicted_light_correction_seconds(double drawn_triangles) {
  // Measured at 128² (glFinish around it, render --time-limit 0.25 and 0.5): the Cornell box's
  // 2 100-4 600 triangles drawn 11-13 ms, the teapot box's 9 700 12-13 ms, the sphere box's
  // 11 400 15-17 ms. A second draw of it takes 5-8 ms, a plain pass of the same draws 3-5:
  // the correction's vertices carry four more varyings, and Lambert's formula is some 50
  // operations an edge per pixel.
  return 0.009 + 0.6e-6 * drawn_triangles;
}

double predicted_ray_light_correction_seconds(long long pixels, int lights) {
  // Measured (render --frame-renderer embree at 128², with --pixel-direct on and off): the
  // Cornell box's one light 3 ms, on the two cores.
  return static_cast<double>(pixels) * (6e-8 + 1.2e-7 * lights);
}

double predicted_pixel_shadow_seconds(double scene_triangles, long long pixels, int lights,
                                      int samples) {
  // Measured at 128² with 4, 16 and 64 samples (render --vertex-gather 64): 0.3-1.1 ms a
  // sample (the Cornell box 0.47, the teapot box 0.52, the sphere box 0.76, the furnished
  // room's 2 lights 1.1: about 30 ns a shadow ray, fewer where lights lie behind), and 2.4 ms
  // (36 triangles) to 13 ms (35 700) besides.
  return 0.003 + 0.3e-6 * scene_triangles +
         35e-9 * static_cast<double>(pixels) * std::max(lights, 1) * std::max(samples, 1);
}

double pixel_shadow_seconds_from_pilot(double pilot_seconds, long long pilot_pixels,
                                       int pilot_samples, long long pixels, int lights,
                                       int samples) {
  // A scene's rays may cost a third of a typical one's: the occluded box's 64 samples took
  // 11-14 ms where 40 were predicted, its dark room's shadow rays ending on the partition at
  // once; the teapot box's 22 ms where 52 were.
  const auto per_pixel = [&](int n) {
    return kCameraRayInShadowRays + static_cast<double>(std::max(lights, 1)) * std::max(n, 1);
  };
  return std::max(pilot_seconds, 0.0) * static_cast<double>(pixels) /
         static_cast<double>(std::max<long long>(pilot_pixels, 1)) * per_pixel(samples) /
         per_pixel(pilot_samples);
}

int pixel_shadow_samples_within(int asked, double time_limit, double most_seconds) {
  if (!(time_limit > 0.0)) return asked;
  return most_seconds <= kShareForMostPixelShadowSamples * time_limit
             ? std::max(asked, kMostPixelShadowSamples)
             : asked;
}

bool pixel_shadows_pay(double seconds, double time_limit) {
  return !(time_limit > 0.0) || seconds <= kLargestPixelShadowsShare * time_limit;
}

double light_correction_gain(double correction_share, double seconds, double time_limit) {
  constexpr double kFrontError = 0.05;  // as light_correction_pays
  const double taken = correction_share * correction_share / (2.0 * kFrontError);
  if (!(time_limit > 0.0)) return taken;
  return taken - 0.5 * kFrontError * std::max(seconds, 0.0) / time_limit;
}

bool light_correction_pays(double correction_share, double seconds, double time_limit) {
  // A correction c of the radiance takes an error e to √(e² − c²), about c² / 2e less; the
  // front's error falls about as t^-½ below a few seconds, so the share f = seconds / S that
  // the pass takes from the rest costs about f·e / 2. It pays where c > e·√f, with e taken as
  // 5 %, the front's error around S = 0.5 (measured: the Cornell box's correction at S = 0.25 is
  // 1.1 % of its radiance, the teapot box's 2.3 %, the sphere box's 0.6-1.0 %; at fixed settings
  // the Cornell box's error went 4.94 -> 4.58 %, the teapot box's 4.98 -> 3.99 %, the sphere box's
  // 2.05 -> 2.00 %).
  if (!(time_limit > 0.0)) return true;
  constexpr double kFrontError = 0.05;
  return correction_share > kFrontError * std::sqrt(std::max(seconds, 0.0) / time_limit);
}

PixelLightChoice choose_pixel_light(const PixelLightInputs& in) {
  PixelLightChoice out;
  const double s = in.time_limit;
  out.correction_seconds = in.correction_seconds;
  if (!in.direct) return out;
  bool shadows = in.shadows;
  int samples = in.asked_samples;
  double shadow_seconds = 0.0;
  if (shadows) {
    samples = pixel_shadow_samples_within(in.asked_samples, s,
                                          in.shadow_seconds(kMostPixelShadowSamples));
    shadow_seconds = in.shadow_seconds(samples);
  }
  if (shadows && s > 0.0) {
    // Nor where their time would cost the frame samples a pixel below kEnoughFrameSamples (the
    // Cornell box at S = 0.5: 4 × 4 became 3 × 3, 3.1 -> 3.9 %), or its emitters' edges theirs
    // (the teapot box at S = 0.25 lost its 32 × 32: 9.6 -> 18.7 %).
    auto fit = [&](double seconds) {
      bool keeps_samples = true;
      if (in.frame_samples) {
        const std::pair<int, int> with = in.frame_samples(in.correction_seconds + seconds);
        const std::pair<int, int> without = in.frame_samples(in.correction_seconds);
        const int floor = in.with_shadows - in.falloff >= kShadowsOutweighTheirNoise
                              ? kFramesSamplesForOutweighingShadows
                              : kEnoughFrameSamples;
        keeps_samples =
            with.second == without.second && (with.first == without.first || with.first >= floor);
      }
      return pixel_shadows_pay(seconds, s) && keeps_samples &&
             light_correction_gain(in.with_shadows, in.correction_seconds + seconds, s) >
                 light_correction_gain(in.falloff, in.correction_seconds, s);
    };
    shadows = fit(shadow_seconds);
    // Where those do not fit, fewer: on the coarse rows of the lowest S the vertices' shares
    // err the most, and 32 samples still pay there.
    if (!shadows && samples > kFewestPixelShadowSamples &&
        fit(in.shadow_seconds(kFewestPixelShadowSamples))) {
      shadows = true;
      samples = kFewestPixelShadowSamples;
      shadow_seconds = in.shadow_seconds(samples);
    }
    // Where the shadows correct far more than the falloff alone, fewer still: halved while
    // they do not fit, down to kFewestOutweighingShadowSamples.
    if (!shadows && in.with_shadows - in.falloff >= kShadowsOutweighTheirNoise) {
      for (int fewer = std::min(samples, kFewestPixelShadowSamples) / 2;
           fewer >= kFewestOutweighingShadowSamples && !shadows; fewer /= 2) {
        if (fit(in.shadow_seconds(fewer))) {
          shadows = true;
          samples = fewer;
          shadow_seconds = in.shadow_seconds(samples);
        }
      }
    }
  }
  out.direct =
      shadows ? light_correction_pays(in.with_shadows, in.correction_seconds + shadow_seconds, s)
              : light_correction_pays(in.falloff, in.correction_seconds, s);
  out.shadows = out.direct && shadows;
  out.shadow_samples = out.shadows ? samples : 0;
  out.shadow_seconds = out.shadows ? shadow_seconds : 0.0;
  return out;
}

}  // namespace radlab
