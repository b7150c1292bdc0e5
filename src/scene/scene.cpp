#include "scene/scene.h"

#include <limits>

#include <glm/geometric.hpp>

namespace radlab {

float Bounds::radius() const { return 0.5f * glm::length(max - min); }

Bounds scene_bounds(const Scene& scene) {
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  bool any = false;
  for (const Surface& s : scene.surfaces) {
    for (const glm::vec3& p : s.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
      any = true;
    }
  }
  if (!any) return Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
  return Bounds{lo, hi};
}

size_t triangle_count(const Scene& scene) {
  size_t n = 0;
  for (const Surface& s : scene.surfaces) n += s.triangles.size();
  return n;
}

double surface_area(const Surface& surface) {
  double area = 0.0;
  for (const glm::uvec3& t : surface.triangles) {
    const glm::vec3 e1 = surface.positions[t.y] - surface.positions[t.x];
    const glm::vec3 e2 = surface.positions[t.z] - surface.positions[t.x];
    area += 0.5 * glm::length(glm::cross(e1, e2));
  }
  return area;
}

}  // namespace radlab
