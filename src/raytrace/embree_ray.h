#pragma once

// Internal to src/raytrace (its .cpp files alone include it): Embree stays in this folder.

#include <cstring>
#include <span>
#include <string>

#include <embree3/rtcore.h>
#include <glm/vec3.hpp>

#include "core/error.h"

namespace radlab {

// A new Embree device; Error("Embree", ...) where none can be made.
inline RTCDevice new_embree_device() {
  RTCDevice device = rtcNewDevice(nullptr);
  if (!device) {
    throw Error("Embree", "cannot create a device (error " +
                              std::to_string(rtcGetDeviceError(nullptr)) + ")");
  }
  return device;
}

// A triangle geometry over copies of `positions` and `triangles` (indices into positions), not
// yet committed: a caller may set a filter on it first.
inline RTCGeometry new_triangle_geometry(RTCDevice device, std::span<const glm::vec3> positions,
                                         std::span<const glm::uvec3> triangles) {
  RTCGeometry geometry = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, sizeof(float) * 3, positions.size()));
  std::memcpy(vertices, positions.data(), sizeof(float) * 3 * positions.size());
  auto* indices = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              sizeof(unsigned) * 3, triangles.size()));
  std::memcpy(indices, triangles.data(), sizeof(unsigned) * 3 * triangles.size());
  return geometry;
}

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
