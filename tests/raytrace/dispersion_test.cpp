// Dispersion (issue 16): Cauchy's index through the Abbe number, the colour matching functions,
// Descartes' rainbow angles traced with the tracers' own optics, and the bows of
// assets/water_drop.gltf where Descartes puts them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec4.hpp>

#include "raytrace/optics.h"
#include "raytrace/spectrum.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"
#include "scene/scene_loader.h"

namespace radlab {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;
constexpr float kWaterIor = 1.333f;
constexpr float kWaterDispersion = 20.0f / 55.7f;  // V_d = 55.7

// Descartes: the ray of least deviation after k reflections inside meets the drop at
// cos² i = (n² − 1) / (k² + 2k) (1/3 for the primary, 1/8 for the secondary); it leaves at
// 4r − 2i from the antisolar point for k = 1 and at 180° + 2i − 6r for k = 2 (sin i = n sin r).
double descartes_angle_deg(double n, int k) {
  const double i = std::acos(std::sqrt((n * n - 1.0) / (k * k + 2.0 * k)));
  const double r = std::asin(std::sin(i) / n);
  return (k == 1 ? 4.0 * r - 2.0 * i : std::numbers::pi + 2.0 * i - 6.0 * r) * kDeg;
}

TEST(Dispersion, CauchyFitHasTheIorAtTheDLineAndTheAbbeNumber) {
  const CauchyIor water = cauchy_fit(kWaterIor, kWaterDispersion);
  EXPECT_NEAR(water.at(kLambdaD), kWaterIor, 1e-6f);
  const double abbe = (water.at(kLambdaD) - 1.0) / (water.at(kLambdaF) - water.at(kLambdaC));
  EXPECT_NEAR(abbe, 55.7, 0.05);
  EXPECT_GT(water.at(400.0f), water.at(700.0f));  // blue bends more
  // Water's measured indices (Hale & Querry 1973) are 1.3435 at 400 nm and 1.3311 at 700 nm.
  EXPECT_NEAR(water.at(400.0f), 1.3435f, 1.5e-3f);
  EXPECT_NEAR(water.at(700.0f), 1.3311f, 1.5e-3f);
  // No dispersion: the same index, exactly, at every wavelength.
  const CauchyIor glass = cauchy_fit(1.5f, 0.0f);
  EXPECT_EQ(glass.at(400.0f), 1.5f);
  EXPECT_EQ(glass.at(700.0f), 1.5f);
}

TEST(Dispersion, AFlatSpectrumIsWhite) {
  constexpr int kSteps = 3500;  // 0.1 nm
  glm::dvec3 sum(0.0);
  for (int i = 0; i < kSteps; ++i) {
    const glm::vec3 c = wavelength_rgb(sample_wavelength((i + 0.5f) / kSteps));
    sum += glm::dvec3(c);
  }
  const glm::dvec3 mean = sum / static_cast<double>(kSteps);
  EXPECT_NEAR(mean.x, 1.0, 1e-4);
  EXPECT_NEAR(mean.y, 1.0, 1e-4);
  EXPECT_NEAR(mean.z, 1.0, 1e-4);
  // The fit's luminous peak: ȳ(555 nm) = 1 in the CIE table.
  EXPECT_NEAR(cie_xyz(555.0f).y, 1.0f, 0.02f);
  // Red light is red, blue light blue.
  const glm::vec3 red = wavelength_rgb(640.0f), blue = wavelength_rgb(450.0f);
  EXPECT_GT(red.x, std::max(red.y, red.z));
  EXPECT_GT(blue.z, std::max(blue.x, blue.y));
}

// Where an observer sees sunlight that met a unit sphere at impact parameter b and left after
// k reflections inside, traced with optics.h as the tracers trace it: the angle between the
// observer's look back along the light and the antisolar direction (the one sunlight travels).
double traced_exit_angle_deg(float b, float n, int k) {
  const glm::vec3 sun_travel(0.0f, 0.0f, -1.0f);
  glm::vec3 p(b, 0.0f, std::sqrt(1.0f - b * b));  // where the ray meets the sphere
  glm::vec3 d = sun_travel, t;
  EXPECT_TRUE(refract_direction(d, p, 1.0f / n, &t));
  d = t;
  for (int bounce = 0; bounce <= k; ++bounce) {
    p += -2.0f * glm::dot(p, d) * d;  // the far side of the chord through the unit sphere
    const glm::vec3 inward = -p;      // facing the ray, which is inside
    if (bounce < k) {
      d = reflect_direction(d, inward);
    } else {
      EXPECT_TRUE(refract_direction(d, inward, n, &t));
      d = t;
    }
  }
  return std::acos(std::clamp(static_cast<double>(glm::dot(-d, sun_travel)), -1.0, 1.0)) * kDeg;
}

TEST(Dispersion, TracedMinimumDeviationIsDescartesAngleAtEveryWavelength) {
  const CauchyIor water = cauchy_fit(kWaterIor, kWaterDispersion);
  double previous_primary = 90.0, previous_secondary = 0.0;
  for (float lambda : {400.0f, 450.0f, 500.0f, kLambdaD, 650.0f, 700.0f}) {
    const float n = water.at(lambda);
    // The primary bow is the largest angle any ray reaches, the secondary the smallest.
    double primary = 0.0, secondary = 180.0;
    constexpr int kRays = 20000;
    for (int i = 1; i < kRays; ++i) {
      const float b = static_cast<float>(i) / kRays;
      primary = std::max(primary, traced_exit_angle_deg(b, n, 1));
      secondary = std::min(secondary, traced_exit_angle_deg(b, n, 2));
    }
    EXPECT_NEAR(primary, descartes_angle_deg(n, 1), 0.01) << lambda << " nm";
    EXPECT_NEAR(secondary, descartes_angle_deg(n, 2), 0.01) << lambda << " nm";
    // Longer waves: the primary wider, the secondary narrower (red outside, then inside).
    if (lambda > 400.0f) {
      EXPECT_GT(primary, previous_primary) << lambda << " nm";
      EXPECT_LT(secondary, previous_secondary) << lambda << " nm";
    }
    previous_primary = primary;
    previous_secondary = secondary;
  }
  EXPECT_NEAR(descartes_angle_deg(kWaterIor, 1), 42.08, 0.01);
  EXPECT_NEAR(descartes_angle_deg(kWaterIor, 2), 50.89, 0.01);
}

struct WaterDrops {
  std::vector<std::string> warnings;
  Scene scene = load_scene(std::string(RADLAB_ASSETS_DIR) + "/water_drop.gltf", &warnings);
  TraceScene trace{scene};
  glm::vec3 sun{0.0f};
  double sun_deg = 0.0;            // the sun disk's angular radius seen from the eye
  std::vector<glm::vec3> centres;  // each surface's: a drop's centre, the sun disk's
  WaterDrops() {
    for (const Surface& s : scene.surfaces) {
      glm::vec3 c(0.0f);
      for (const glm::vec3& p : s.positions) c += p;
      centres.push_back(c / static_cast<float>(s.positions.size()));
      if (!scene.materials[s.material].emits()) continue;
      sun = centres.back();
      float radius = 0.0f;
      for (const glm::vec3& p : s.positions) radius = std::max(radius, glm::length(p - sun));
      sun_deg = std::atan(radius / glm::length(sun - scene.cameras.at(0).eye)) * kDeg;
    }
  }
};

// assets/water_drop.gltf's radiance binned by each pixel's angle from the antisolar point as
// seen from the drop its ray meets (the sun is 40 units away, so the drops 1 unit from the eye
// see it up to 0.6° apart), channel by channel, and luminance (channel 3), per unit of the
// drops' cover: each pixel counts for the share of its area that drops cover (4 × 4 rays), so
// that the gaps between rows of drops do not ripple the profile.
constexpr double kFrom = 36.0, kTo = 58.0, kBin = 0.5;
constexpr int kBins = static_cast<int>((kTo - kFrom) / kBin);
double bin_centre(int bin) { return kFrom + (bin + 0.5) * kBin; }

struct BowProfile {
  std::vector<glm::dvec4> sum = std::vector<glm::dvec4>(kBins, glm::dvec4(0.0));
  std::vector<double> count = std::vector<double>(kBins, 0.0);

  BowProfile(const WaterDrops& drops, const Image& image, const Camera& camera) {
    const PinholeCamera pinhole(camera, image.width, image.height);
    constexpr int kSub = 4;
    for (int y = 0; y < image.height; ++y) {
      for (int x = 0; x < image.width; ++x) {
        double cover = 0.0, angle = -1.0;
        for (int j = 0; j < kSub * kSub; ++j) {
          const glm::vec3 d =
              pinhole.direction(x + (j % kSub + 0.5f) / kSub, y + (j / kSub + 0.5f) / kSub);
          TraceHit hit;
          if (!drops.trace.intersect(pinhole.eye(), d, std::numeric_limits<float>::infinity(),
                                     &hit) ||
              drops.scene.materials[drops.scene.surfaces[hit.surface].material].emits()) {
            continue;
          }
          cover += 1.0 / (kSub * kSub);
          if (angle < 0.0) {
            const glm::vec3 to_sun = glm::normalize(drops.sun - drops.centres[hit.surface]);
            angle = std::acos(
                        glm::dot(glm::normalize(pinhole.direction(x + 0.5f, y + 0.5f)), -to_sun)) *
                    kDeg;
          }
        }
        if (cover == 0.0) continue;
        const int bin = static_cast<int>(std::floor((angle - kFrom) / kBin));
        if (bin < 0 || bin >= kBins) continue;
        const glm::dvec3 c(image.at(x, y));
        sum[bin] += glm::dvec4(c, 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z);
        count[bin] += cover;
      }
    }
  }
  double mean(int bin, int channel) const {
    return count[bin] > 0.0 ? sum[bin][channel] / count[bin] : 0.0;
  }
  // The mean luminance over [lo, hi] degrees.
  double brightness(double lo, double hi) const {
    double s = 0.0, n = 0.0;
    for (int b = 0; b < kBins; ++b) {
      if (bin_centre(b) < lo || bin_centre(b) > hi) continue;
      s += sum[b][3];
      n += count[b];
    }
    return s / std::max(n, 1e-9);
  }
};

// What Descartes' optics make of the drops: the radiance of bow k (1, 2) against the angle from
// the antisolar point, on a 0.05° grid from 30° to 62°, up to a factor, for wavelengths weighted
// by `weight` (a colour matching function, or one channel of wavelength_rgb): impact parameters
// over the drop's disk (b² evenly), each ray's exit angle as traced_exit_angle_deg traces it
// and its Fresnel weight T·R^k·T (the tracers' Russian roulette keeps the faint ones, on
// average), spread over the sun's disk of angular radius sun_deg (its projection: the
// semicircle law), per unit solid angle (÷ sin θ).
constexpr double kModelFrom = 30.0, kModelStep = 0.05;
constexpr int kModelBins = 640;

template <typename Weight>
std::vector<double> descartes_profile(int k, double sun_deg, Weight weight) {
  std::vector<double> profile(kModelBins, 0.0);
  const CauchyIor water = cauchy_fit(kWaterIor, kWaterDispersion);
  constexpr int kRays = 6000, kOffsets = 15, kWavelengths = 24;
  for (int l = 0; l < kWavelengths; ++l) {
    const float lambda = sample_wavelength((l + 0.5f) / kWavelengths);
    const double w_lambda = weight(lambda);
    const float n = water.at(lambda);
    for (int i = 0; i < kRays; ++i) {
      const float b = std::sqrt((i + 0.5f) / kRays);
      const float cos_i = std::sqrt(1.0f - b * b), cos_r = std::sqrt(1.0f - b * b / (n * n));
      const float t_in = 1.0f - fresnel_dielectric(cos_i, 1.0f / n);
      const float r = fresnel_dielectric(cos_r, n);
      const float w = t_in * std::pow(r, static_cast<float>(k)) * (1.0f - r);
      const double angle = traced_exit_angle_deg(b, n, k);
      for (int j = 0; j < kOffsets; ++j) {
        const double u = std::numbers::pi * ((j + 0.5) / kOffsets - 0.5);
        const double at = angle + sun_deg * std::sin(u);
        const int bin = static_cast<int>(std::floor((at - kModelFrom) / kModelStep));
        if (bin >= 0 && bin < kModelBins) profile[bin] += w_lambda * w * std::cos(u) * std::cos(u);
      }
    }
  }
  for (int bin = 0; bin < kModelBins; ++bin)
    profile[bin] /= std::sin((kModelFrom + (bin + 0.5) * kModelStep) / kDeg);
  return profile;
}

double model_at(const std::vector<double>& model, double angle) {
  const double x = (angle - kModelFrom) / kModelStep - 0.5;
  const int i = static_cast<int>(std::floor(x));
  if (i < 0 || i + 1 >= kModelBins) return 0.0;
  return model[i] + (x - i) * (model[i + 1] - model[i]);
}

// The shift (degrees, outwards positive) that best fits a·model(θ − shift) + c to the profile's
// channel over [lo, hi] (least squares in a and c for each shift, shifts 0.05° apart in ±2°):
// where the image's bow lies against the model's.
double fitted_shift(const BowProfile& profile, int channel, const std::vector<double>& model,
                    double lo, double hi) {
  double best_shift = 0.0, best_error = std::numeric_limits<double>::infinity();
  for (int s = -40; s <= 40; ++s) {
    const double shift = 0.05 * s;
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, syy = 0;
    for (int b = 0; b < kBins; ++b) {
      if (bin_centre(b) < lo || bin_centre(b) > hi || profile.count[b] == 0.0) continue;
      const double x = model_at(model, bin_centre(b) - shift), y = profile.mean(b, channel);
      n += 1;
      sx += x;
      sy += y;
      sxx += x * x;
      sxy += x * y;
      syy += y * y;
    }
    const double det = n * sxx - sx * sx;
    if (!(det > 0.0)) continue;
    const double a = (n * sxy - sx * sy) / det, c = (sy - a * sx) / n;
    const double error = syy - 2 * a * sxy - 2 * c * sy + a * a * sxx + 2 * a * c * sx + c * c * n;
    if (a > 0.0 && error < best_error) {
      best_error = error;
      best_shift = shift;
    }
  }
  return best_shift;
}

// `secondary`: the secondary bow too (the path tracer, which follows one of the Fresnel
// branches at random, finds its faint light too seldom for a test's time); `order`: how far
// (degrees) the red channel's primary must lie beyond the blue one's.
void expect_bows_where_descartes_puts_them(const WaterDrops& drops, const Image& image,
                                           const Camera& camera, bool secondary, double order) {
  const BowProfile profile(drops, image, camera);
  const auto luminance = [](float lambda) { return double{cie_xyz(lambda).y}; };
  const auto white = [](float) { return 1.0; };
  const double sun = drops.sun_deg;
  // The bows' light (luminance) against the model of the luminance: within 0.5° of where
  // Descartes puts them.
  const double primary_at =
      fitted_shift(profile, 3, descartes_profile(1, sun, luminance), 37.0, 46.0);
  EXPECT_NEAR(primary_at, 0.0, 0.5);
  // Red outside on the primary, inside on the secondary: against one model (white light at
  // every wavelength), the red channel's bows lie beyond and within the blue channel's.
  const std::vector<double> primary = descartes_profile(1, sun, white);
  EXPECT_GT(fitted_shift(profile, 0, primary, 37.0, 46.0),
            fitted_shift(profile, 2, primary, 37.0, 46.0) + order);
  if (secondary) {
    // The secondary is there: brighter than the band by far.
    EXPECT_GT(profile.brightness(51.0, 55.0), 2.0 * profile.brightness(44.5, 46.5));
    EXPECT_NEAR(fitted_shift(profile, 3, descartes_profile(2, sun, luminance), 48.0, 56.0), 0.0,
                0.5);
    const std::vector<double> model = descartes_profile(2, sun, white);
    EXPECT_LT(fitted_shift(profile, 0, model, 48.0, 56.0) + 0.5,
              fitted_shift(profile, 2, model, 48.0, 56.0));
  }
  // Alexander's dark band: between the bows, beyond the sun's blur, only the drops' outer
  // reflections: darker than inside the primary by far.
  EXPECT_LT(profile.brightness(44.5, 46.5), 0.2 * profile.brightness(37.0, 40.5));
}

TEST(Dispersion, WhittedBowsOfTheWaterDropsAreDescartes) {
  const WaterDrops drops;
  EXPECT_NEAR(drops.sun_deg, 1.5, 0.01);
  TraceParams params;
  params.diffuse = DiffuseMode::direct;
  const WhittedTracer tracer(drops.trace, params);
  // 16 spp: the drops' glints are few (each drop sends the sun's light to the eye from a dot
  // of it), so the fits scatter over seeds, the secondary's by up to about 0.4°.
  const Image image = render_image(tracer, drops.scene.cameras.at(0), 300, 150, 16, 3);
  expect_bows_where_descartes_puts_them(drops, image, drops.scene.cameras.at(0), true, 0.5);
}

TEST(Dispersion, PathTracedPrimaryBowOfTheWaterDropsIsDescartes) {
  const WaterDrops drops;
  TraceParams params;
  const PathTracer tracer(drops.trace, params);
  // The view's lower half only (36.5°–46.5° from the antisolar point), where the primary is:
  // the path tracer, which follows one Fresnel branch at random, finds the bows' light seldom.
  Camera camera = drops.scene.cameras.at(0);
  camera.yfov *= 0.5f;
  camera.target = camera.eye + glm::vec3(0.0f, -std::tan(camera.yfov / 2.0f), -1.0f);
  const Image image = render_image(tracer, camera, 150, 75, 1024, 3);
  // Its colours are noisier: red beyond blue by a quarter of a degree (Whitted: half).
  expect_bows_where_descartes_puts_them(drops, image, camera, false, 0.25);
}

}  // namespace
}  // namespace radlab
