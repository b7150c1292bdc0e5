#pragma once

#include "scene/camera.h"

namespace radlab {

// Turntable camera control like Blender's and MeshLab's: orbit about a pivot (left drag), pan
// the pivot in the view plane (middle or shift-left drag), dolly towards it (wheel). Angles are
// kept about the up axis of the camera it started from, so a glTF camera comes back exactly
// on reset.
struct OrbitCamera {
  Camera home;  // what Home returns to
  glm::vec3 pivot{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  glm::vec3 reference{0.0f, 0.0f, 1.0f};  // unit, ⟂ up: the direction of yaw 0
  float distance = 1.0f;
  float yaw = 0.0f;    // radians about up
  float pitch = 0.0f;  // radians above the plane ⟂ up
};

OrbitCamera make_orbit_camera(const Camera& camera);
Camera orbit_view(const OrbitCamera& orbit);

// Mouse motion in pixels; `viewport_height` scales pan so the pivot follows the cursor.
void orbit_rotate(OrbitCamera* orbit, float dx_pixels, float dy_pixels);
void orbit_pan(OrbitCamera* orbit, float dx_pixels, float dy_pixels, int viewport_height);
void orbit_zoom(OrbitCamera* orbit, float wheel_steps);
void orbit_reset(OrbitCamera* orbit);

}  // namespace radlab
