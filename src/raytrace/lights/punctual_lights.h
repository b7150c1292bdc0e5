#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace radlab {

// A KHR_lights_punctual light with the constants of its falloff worked out once, so that the
// shadow rays of a packet (or of a whole frame) share them instead of taking two cosines each.
// The falloff is scene/light_falloff.h's, operation for operation, so the tracer's direct light
// stays bit for bit what spot_attenuation() × range_window() give (and what the radiosity
// solver shot).
struct PunctualLight {
  Light::Type type = Light::Type::point;
  glm::vec3 position{0.0f};
  glm::vec3 axis{0.0f, 0.0f, -1.0f};     // the spot's axis, as the scene gives it
  glm::vec3 to_light{0.0f, 0.0f, 1.0f};  // directional: the unit direction towards the light
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  float range = 0.0f;      // 0 = infinite
  double cos_outer = 0.0;  // spot: cos of the outer cone, and 1 / (cos inner − cos outer)
  double spot_scale = 1.0;
};

inline PunctualLight make_punctual_light(const Light& light) {
  PunctualLight p;
  p.type = light.type;
  p.position = light.position;
  p.axis = light.direction;
  if (light.type == Light::Type::directional) p.to_light = -glm::normalize(light.direction);
  p.color = light.color;
  p.intensity = light.intensity;
  p.range = light.range;
  if (light.type == Light::Type::spot) {
    p.cos_outer = std::cos(light.outer_cone);
    const double cos_inner = std::cos(light.inner_cone);
    p.spot_scale = 1.0 / std::max(0.001, cos_inner - p.cos_outer);
  }
  return p;
}

// What reaches a point from the light, beyond the inverse square: the spot's cone falloff
// times the range window. `from_light` is the offset from the light to the point, `distance`
// its length.
inline double punctual_falloff(const PunctualLight& light, const glm::vec3& from_light,
                               float distance) {
  double spot = 1.0;
  if (light.type == Light::Type::spot) {
    const double cos_angle = glm::dot(glm::normalize(from_light), light.axis);
    const double t = std::clamp((cos_angle - light.cos_outer) * light.spot_scale, 0.0, 1.0);
    spot = t * t;
  }
  double window = 1.0;
  if (light.range > 0.0f) {
    const double r = static_cast<double>(distance) / light.range;
    window = std::clamp(1.0 - r * r * r * r, 0.0, 1.0);
  }
  return spot * window;
}

// The shadow ray a point needs towards the light, if any: none where the light is behind the
// point (either normal) or sends it nothing (outside a spot's cone, beyond the range). Sets the
// unit direction, the distance (∞ for a directional light) and the irradiance per unit colour
// that arrives unoccluded (intensity × falloff × cos θ / r²).
inline bool punctual_shadow_ray(const PunctualLight& light, const glm::vec3& position,
                                const glm::vec3& normal, const glm::vec3& offset_normal,
                                glm::vec3* to_light, float* distance, float* strength) {
  float attenuation = 1.0f;
  if (light.type == Light::Type::directional) {
    *to_light = light.to_light;
    *distance = std::numeric_limits<float>::infinity();
  } else {
    const glm::vec3 d = light.position - position;
    *distance = glm::length(d);
    if (!(*distance > 0.0f)) return false;
    *to_light = d / *distance;
    attenuation =
        static_cast<float>(punctual_falloff(light, -d, *distance)) / (*distance * *distance);
  }
  const float cos_r = glm::dot(normal, *to_light);
  if (cos_r <= 0.0f || glm::dot(offset_normal, *to_light) <= 0.0f || attenuation <= 0.0f)
    return false;
  *strength = light.intensity * attenuation * cos_r;
  return true;
}

}  // namespace radlab
