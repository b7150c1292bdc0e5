#pragma once

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace radlab {

// KHR_lights_punctual point and spot lights as radiosity sources. glTF gives their intensity in
// candela; radlab, being radiometric throughout, reads it as W/sr per unit of colour. Their
// light is shot before anything else, once: they emit but never receive.

// The spot cone's smooth falloff (KHR_lights_punctual's recommended formula); 1 for points.
double spot_attenuation(const Light& light, const glm::vec3& direction_from_light);

// The range window clamp(1 − (d/range)⁴, 0, 1); 1 when the range is infinite.
double range_window(const Light& light, double distance);

// ∫ spot_attenuation dω over the sphere: 4π for a point light. The light's emitted power is
// this times colour × intensity.
double emitting_solid_angle(const Light& light);

}  // namespace radlab
