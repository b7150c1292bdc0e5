#include "radiosity/lights/punctual_lights.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace radlab {

double emitting_solid_angle(const Light& light) {
  if (light.type != Light::Type::spot) return 4.0 * std::numbers::pi;
  // dω = 2π d(cos θ), and the profile is 0, then ((c − c_outer)/w)², then 1, in c = cos θ:
  // integrated in closed form.
  const double cos_outer = std::cos(light.outer_cone);
  const double w = std::max(0.001, std::cos(light.inner_cone) - cos_outer);
  const double ramp_end = std::min(1.0, cos_outer + w);
  const double ramp = std::pow(ramp_end - cos_outer, 3) / (3.0 * w * w);
  const double flat = std::max(0.0, 1.0 - cos_outer - w);
  return 2.0 * std::numbers::pi * (ramp + flat);
}

}  // namespace radlab
