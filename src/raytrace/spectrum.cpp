#include "raytrace/spectrum.h"

#include <cmath>

namespace radlab {
namespace {

// One piecewise Gaussian lobe of the Wyman–Sloan–Shirley fit: widths σ₁ below μ, σ₂ above.
float spectral_lobe(float lambda, float mu, float sigma1, float sigma2) {
  const float t = (lambda - mu) / (lambda < mu ? sigma1 : sigma2);
  return std::exp(-0.5f * t * t);
}

glm::vec3 unnormalised_srgb(float lambda_nm) {
  const glm::vec3 xyz = cie_xyz(lambda_nm);
  // XYZ → linear sRGB (IEC 61966-2-1, D65).
  return {3.2404542f * xyz.x - 1.5371385f * xyz.y - 0.4985314f * xyz.z,
          -0.9692660f * xyz.x + 1.8760108f * xyz.y + 0.0415560f * xyz.z,
          0.0556434f * xyz.x - 0.2040259f * xyz.y + 1.0572252f * xyz.z};
}

// The mean of unnormalised_srgb over the visible range (midpoint rule, 0.05 nm steps: converged
// far beyond float precision for these smooth lobes), once.
glm::vec3 srgb_mean() {
  constexpr int kSteps = 7000;
  const double step = (double{kLambdaMax} - kLambdaMin) / kSteps;
  double sum[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < kSteps; ++i) {
    const glm::vec3 c = unnormalised_srgb(static_cast<float>(kLambdaMin + (i + 0.5) * step));
    for (int k = 0; k < 3; ++k) sum[k] += c[k];
  }
  return {static_cast<float>(sum[0] / kSteps), static_cast<float>(sum[1] / kSteps),
          static_cast<float>(sum[2] / kSteps)};
}

}  // namespace

glm::vec3 cie_xyz(float l) {
  const float x = 1.056f * spectral_lobe(l, 599.8f, 37.9f, 31.0f) +
                  0.362f * spectral_lobe(l, 442.0f, 16.0f, 26.7f) -
                  0.065f * spectral_lobe(l, 501.1f, 20.4f, 26.2f);
  const float y = 0.821f * spectral_lobe(l, 568.8f, 46.9f, 40.5f) +
                  0.286f * spectral_lobe(l, 530.9f, 16.3f, 31.1f);
  const float z = 1.217f * spectral_lobe(l, 437.0f, 11.8f, 36.0f) +
                  0.681f * spectral_lobe(l, 459.0f, 26.0f, 13.8f);
  return {x, y, z};
}

glm::vec3 wavelength_rgb(float lambda_nm) {
  static const glm::vec3 mean = srgb_mean();  // thread-safe once (C++11 statics)
  return unnormalised_srgb(lambda_nm) / mean;
}

}  // namespace radlab
