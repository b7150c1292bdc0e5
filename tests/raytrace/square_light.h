#pragma once

// A unit square light at z = 1 facing down, radiance (5, 4, 3), over the floor z = 0: the
// per-pixel direct light's tests (tests/gl/pixel_light_test.cpp for the GL renderer,
// tests/raytrace/gouraud_frame_test.cpp for the camera rays') check each pixel against its
// exact irradiance, by Lambert's formula on its two triangles (triangle_irradiance), not the
// polygon formula either renderer uses.

#include <glm/vec3.hpp>

#include "raytrace/lights/direct_light.h"

namespace radlab::testing {

inline const glm::vec3 kSquareLightCorners[4] = {
    {-0.5f, -0.5f, 1.0f}, {0.5f, -0.5f, 1.0f}, {0.5f, 0.5f, 1.0f}, {-0.5f, 0.5f, 1.0f}};
inline const glm::vec3 kSquareLightNormal(0.0f, 0.0f, -1.0f);
inline const glm::vec3 kSquareLightRadiance(5.0f, 4.0f, 3.0f);

// The light's irradiance at p (normal n) per unit radiance, clipped to p's horizon.
inline float square_light_irradiance(glm::vec3 p, glm::vec3 n) {
  float e = 0.0f;
  for (int t = 0; t < 2; ++t) {
    EmitterTriangle tri;
    tri.a = kSquareLightCorners[0], tri.b = kSquareLightCorners[1 + t],
    tri.c = kSquareLightCorners[2 + t];
    tri.normal = kSquareLightNormal;
    tri.radiance = glm::vec3(1.0f);
    e += triangle_irradiance(tri, p, n).x;
  }
  return e;
}

}  // namespace radlab::testing
