#pragma once

// Internal to src/raytrace (its .cpp files alone include it): Embree stays in this folder.

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

namespace radlab {

// An Embree ray from origin + t·direction, t in [t_min, t_max], every geometry mask.
inline RTCRay make_embree_ray(const glm::vec3& o, const glm::vec3& d, float t_min, float t_max) {
  RTCRay ray;
  ray.org_x = o.x;
  ray.org_y = o.y;
  ray.org_z = o.z;
  ray.dir_x = d.x;
  ray.dir_y = d.y;
  ray.dir_z = d.z;
  ray.tnear = t_min;
  ray.tfar = t_max;
  ray.time = 0.0f;
  ray.mask = 0xFFFFFFFFu;
  ray.id = 0;
  ray.flags = 0;
  return ray;
}

}  // namespace radlab
