#pragma once

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "raytrace/optics.h"

namespace radlab {

// Light by wavelength, for dispersive dielectrics (KHR_materials_dispersion). The tracers carry
// RGB; a path that meets a dispersive material picks wavelengths there and from then on carries
// one wavelength λ, its RGB weight wavelength_rgb(λ): a white (flat) spectrum of unit radiance
// over [kLambdaMin, kLambdaMax] then adds up to RGB (1, 1, 1), so that a dispersive material
// that happens to bend every wavelength alike renders as its achromatic twin would.

constexpr float kLambdaMin = 380.0f;  // nm: where the CIE 1931 observer starts to see
constexpr float kLambdaMax = 730.0f;  // and where it has all but stopped
// The Fraunhofer lines the Abbe number is defined by (helium d, hydrogen F and C), nm.
constexpr float kLambdaD = 587.56f;
constexpr float kLambdaF = 486.13f;
constexpr float kLambdaC = 656.27f;

// The CIE 1931 2° colour matching functions x̄, ȳ, z̄ at λ (nm): Wyman, Sloan and Shirley's
// multi-lobe Gaussian fit (JCGT 2013), within a few per cent of the tabulated observer.
glm::vec3 cie_xyz(float lambda_nm);

// The linear sRGB weight of wavelength λ: XYZ → sRGB (D65 primaries) of the matching
// functions, each channel divided by its mean over [kLambdaMin, kLambdaMax], so that the mean
// of wavelength_rgb over uniformly drawn λ is (1, 1, 1). Channels go negative where a spectral
// colour lies outside the sRGB gamut (the red channel of cyan light), as they must for the
// sums to come out right.
glm::vec3 wavelength_rgb(float lambda_nm);

// A uniformly drawn wavelength for u in [0, 1): density 1 / (kLambdaMax − kLambdaMin).
inline float sample_wavelength(float u) { return kLambdaMin + u * (kLambdaMax - kLambdaMin); }

// Cauchy's n(λ) = A + B / λ² through the material's index at the d line, its slope from the
// Abbe number V_d = (n_d − 1) / (n_F − n_C): KHR_materials_dispersion's `dispersion` is 20 / V_d,
// so B = (n_d − 1) · dispersion / 20 / (λ_F⁻² − λ_C⁻²) and A = n_d − B / λ_d².
struct CauchyIor {
  float a = 1.5f;
  float b = 0.0f;  // nm²
  float at(float lambda_nm) const { return a + b / (lambda_nm * lambda_nm); }
};

inline CauchyIor cauchy_fit(float ior_d, float dispersion) {
  CauchyIor c;
  if (!(dispersion > 0.0f)) {
    c.a = ior_d;
    return c;
  }
  const double abbe = 20.0 / static_cast<double>(dispersion);
  const double span = 1.0 / (double{kLambdaF} * kLambdaF) - 1.0 / (double{kLambdaC} * kLambdaC);
  const double b = (static_cast<double>(ior_d) - 1.0) / (abbe * span);
  c.b = static_cast<float>(b);
  c.a = static_cast<float>(ior_d - b / (double{kLambdaD} * kLambdaD));
  return c;
}

// The index of a dispersive response at λ (surface_response() keeps ior at the d line).
inline float ior_at(const SurfaceResponse& r, float lambda_nm) {
  return cauchy_fit(r.ior, r.dispersion).at(lambda_nm);
}

// Where a ray leaving a dispersive dielectric's hit starts: `epsilon` off the surface, as the
// tracers' other rays, but moved along the ray's own line rather than along the normal, so that
// the path inside a small drop keeps its exact geometry (a sideways step of ε shifts every
// later hit on a sphere of radius R, and the rainbow's angle by about ε/R radians). Grazing
// rays, whose line barely leaves the surface, step along the normal as the other rays do.
inline glm::vec3 offset_along_ray(const glm::vec3& position, const glm::vec3& direction,
                                  const glm::vec3& offset_normal, float epsilon) {
  const float c = glm::dot(direction, offset_normal);
  if (std::abs(c) < 0.25f) return position + std::copysign(epsilon, c) * offset_normal;
  return position + (epsilon / std::abs(c)) * direction;
}

// Wavelengths per dispersive split in the Whitted tracer: stratified over the visible range,
// one jitter per split (so the camera samples fill the strata in).
constexpr int kWhittedWavelengths = 4;

}  // namespace radlab
