#include "app/viewer/orbit_camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace radlab {
namespace {

constexpr float kRadiansPerPixel = 0.005f;
constexpr float kMaxPitch = 1.55f;  // just short of the poles, where yaw is undefined

}  // namespace

OrbitCamera make_orbit_camera(const Camera& camera) {
  OrbitCamera orbit;
  orbit.home = camera;
  orbit.pivot = camera.target;
  orbit.up = glm::normalize(camera.up);
  const glm::vec3 offset = camera.eye - camera.target;  // from pivot to eye
  orbit.distance = std::max(glm::length(offset), 1e-6f);
  const glm::vec3 dir = offset / orbit.distance;
  const float height = glm::dot(dir, orbit.up);
  orbit.pitch = std::asin(std::clamp(height, -1.0f, 1.0f));
  glm::vec3 flat = dir - height * orbit.up;
  if (glm::length(flat) < 1e-6f) {
    // Looking straight along up: any horizontal reference will do.
    flat = std::fabs(orbit.up.x) < 0.9f ? glm::cross(orbit.up, glm::vec3(1, 0, 0))
                                        : glm::cross(orbit.up, glm::vec3(0, 0, 1));
  }
  orbit.reference = glm::normalize(flat);
  orbit.yaw = 0.0f;
  return orbit;
}

Camera orbit_view(const OrbitCamera& orbit) {
  const glm::vec3 side = glm::cross(orbit.up, orbit.reference);
  const glm::vec3 horizontal = std::cos(orbit.yaw) * orbit.reference + std::sin(orbit.yaw) * side;
  const glm::vec3 dir = std::cos(orbit.pitch) * horizontal + std::sin(orbit.pitch) * orbit.up;
  Camera camera = orbit.home;
  camera.target = orbit.pivot;
  camera.eye = orbit.pivot + orbit.distance * dir;
  camera.up = orbit.up;
  return camera;
}

void orbit_rotate(OrbitCamera* orbit, float dx, float dy) {
  orbit->yaw -= dx * kRadiansPerPixel;
  orbit->pitch = std::clamp(orbit->pitch + dy * kRadiansPerPixel, -kMaxPitch, kMaxPitch);
}

void orbit_pan(OrbitCamera* orbit, float dx, float dy, int viewport_height) {
  const Camera view = orbit_view(*orbit);
  const glm::vec3 forward = glm::normalize(view.target - view.eye);
  const glm::vec3 right = glm::normalize(glm::cross(forward, orbit->up));
  const glm::vec3 up = glm::cross(right, forward);
  // World units per pixel at the pivot's depth.
  const float scale = 2.0f * orbit->distance * std::tan(0.5f * view.yfov) /
                      static_cast<float>(std::max(viewport_height, 1));
  orbit->pivot += (-dx * right + dy * up) * scale;
}

void orbit_zoom(OrbitCamera* orbit, float wheel_steps) {
  orbit->distance = std::clamp(orbit->distance * std::pow(0.9f, wheel_steps), 1e-6f, 1e9f);
}

void orbit_reset(OrbitCamera* orbit) { *orbit = make_orbit_camera(orbit->home); }

}  // namespace radlab
