#include "scene/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>

namespace radlab {

glm::mat4 view_matrix(const Camera& camera) {
  return glm::lookAt(camera.eye, camera.target, camera.up);
}

glm::mat4 projection_matrix(const Camera& camera, float aspect, const Bounds& bounds) {
  const float radius = std::max(bounds.radius(), 1e-6f);
  const float distance = glm::length(bounds.center() - camera.eye);
  const float far_plane = distance + radius * 1.01f;
  // The near plane may not pass the closest geometry, but it must not collapse to zero either:
  // 1e-4 of the far plane keeps 24-bit-like precision in a 32-bit float depth buffer.
  const float near_plane = std::max(far_plane * 1e-4f, distance - radius * 1.01f);
  return glm::perspective(camera.yfov, aspect, near_plane, far_plane);
}

Camera framing_camera(const Bounds& bounds, float yfov) {
  Camera camera;
  camera.name = "framing";
  camera.yfov = yfov;
  camera.target = bounds.center();
  const float radius = std::max(bounds.radius(), 1e-6f);
  // Far enough that the bounding sphere fits the vertical field of view, with a margin.
  const float distance = 1.1f * radius / std::sin(0.5f * yfov);
  const glm::vec3 direction = glm::normalize(glm::vec3(0.0f, 0.35f, 1.0f));
  camera.eye = camera.target + distance * direction;
  camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return camera;
}

Camera default_camera(const Scene& scene) {
  if (!scene.cameras.empty()) return scene.cameras.front();
  return framing_camera(scene_bounds(scene), glm::radians(40.0f));
}

const Camera* find_camera(const Scene& scene, const std::string& name) {
  for (const Camera& c : scene.cameras) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

bool same_view(const Camera& a, const Camera& b) {
  return a.eye == b.eye && a.target == b.target && a.up == b.up && a.yfov == b.yfov;
}

}  // namespace radlab
