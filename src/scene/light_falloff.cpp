#include "scene/light_falloff.h"

#include <algorithm>
#include <cmath>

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

}  // namespace radlab
