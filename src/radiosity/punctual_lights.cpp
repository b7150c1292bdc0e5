#include "radiosity/punctual_lights.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace radlab {
namespace {

// The falloff as a function of cos(angle to the spot's axis).
double spot_profile(const Light& light, double cos_angle) {
  if (light.type != Light::Type::spot) return 1.0;
  const double cos_outer = std::cos(light.outer_cone);
  const double cos_inner = std::cos(light.inner_cone);
  const double scale = 1.0 / std::max(0.001, cos_inner - cos_outer);
  const double t = std::clamp((cos_angle - cos_outer) * scale, 0.0, 1.0);
  return t * t;
}

}  // namespace

double spot_attenuation(const Light& light, const glm::vec3& direction_from_light) {
  return spot_profile(light, glm::dot(glm::normalize(direction_from_light), light.direction));
}

double range_window(const Light& light, double distance) {
  if (light.range <= 0.0f) return 1.0;
  const double r = distance / light.range;
  return std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
}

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
