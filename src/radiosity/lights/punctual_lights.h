#pragma once

#include <glm/vec3.hpp>

#include "scene/light_falloff.h"
#include "scene/scene.h"

namespace radlab {

// KHR_lights_punctual point and spot lights as radiosity sources. glTF gives their intensity in
// candela; radlab, being radiometric throughout, reads it as W/sr per unit of colour. Their
// light is shot before anything else, once: they emit but never receive.

// spot_attenuation and range_window live in scene/light_falloff.h, shared with the ray tracer.

// ∫ spot_attenuation dω over the sphere: 4π for a point light. The light's emitted power is
// this times colour × intensity.
double emitting_solid_angle(const Light& light);

}  // namespace radlab
