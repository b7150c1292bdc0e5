#pragma once

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace radlab {

// How much of a KHR_lights_punctual light reaches a point, beyond the inverse square: shared by
// the radiosity solver (which shoots the lights) and the ray tracer (which samples them).

// The spot cone's smooth falloff (KHR_lights_punctual's recommended formula); 1 for points.
double spot_attenuation(const Light& light, const glm::vec3& direction_from_light);

// The range window clamp(1 − (d/range)⁴, 0, 1); 1 when the range is infinite.
double range_window(const Light& light, double distance);

}  // namespace radlab
