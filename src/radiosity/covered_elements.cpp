#include "radiosity/covered_elements.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace radlab {
namespace {

// Two unit vectors that complete `n` to an orthonormal basis (Frisvad / Duff et al. 2017).
void basis(const glm::vec3& n, glm::vec3* t, glm::vec3* b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  *t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
  *b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
}

bool covered(const Element& e, const RayQueries& rays, float offset, float contact) {
  const glm::vec3 origin = e.center + offset * e.normal;
  if (rays.occluded(origin, e.normal, 0.0f, contact)) return true;

  glm::vec3 t, b;
  basis(e.normal, &t, &b);
  // Eight directions 60° off the normal, plus the normal itself.
  constexpr int kProbes = 8;
  const float sin60 = 0.8660254f, cos60 = 0.5f;
  for (int i = 0; i <= kProbes; ++i) {
    glm::vec3 dir = e.normal;
    if (i < kProbes) {
      const float phi = 2.0f * 3.14159265f * i / kProbes;
      dir = glm::normalize(cos60 * e.normal + sin60 * (std::cos(phi) * t + std::sin(phi) * b));
    }
    RayHit hit;
    if (!rays.intersect(origin, dir, 0.0f, 1e30f, &hit)) return false;  // sees the sky
    if (glm::dot(hit.geometric_normal, dir) < 0.0f) return false;       // sees a front face
  }
  return true;
}

}  // namespace

std::size_t mark_covered_elements(RadiosityMesh* mesh, const RayQueries& rays, float scene_radius) {
  const float offset = scene_radius * 1e-5f;  // off the element's own plane
  const float contact = scene_radius * 1e-3f;
  std::size_t count = 0;
  for (Element& e : mesh->elements) {
    e.covered = e.area > 0.0f && covered(e, rays, offset, contact);
    count += e.covered ? 1 : 0;
  }
  return count;
}

}  // namespace radlab
