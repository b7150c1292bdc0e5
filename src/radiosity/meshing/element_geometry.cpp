// An element's geometry, for polygons and for grouped elements alike.
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {
namespace {

// A zero-area polygon has no normal: it keeps `fallback` (with no area it receives and
// shoots nothing anyway).
glm::vec3 unit_or(const glm::vec3& v, const glm::vec3& fallback) {
  const float length = glm::length(v);
  return length > 0.0f && std::isfinite(length) ? v / length : fallback;
}

}  // namespace

void compute_element_geometry(const RadiosityMesh& mesh, Element* e) {
  const auto& p = mesh.positions;
  if (e->is_grouped()) {
    glm::vec3 cross_sum(0.0f), weighted(0.0f);
    float area = 0.0f;
    for_each_polygon(mesh, *e, [&](std::span<const std::uint32_t> v) {
      const glm::vec3 cross = glm::cross(p[v[1]] - p[v[0]], p[v[2]] - p[v[0]]);
      const float a = 0.5f * glm::length(cross);
      cross_sum += cross;
      area += a;
      weighted += a * (p[v[0]] + p[v[1]] + p[v[2]]) / 3.0f;
    });
    e->area = area;
    e->normal = unit_or(cross_sum, e->normal);
    const glm::vec3 mean =
        area > 0.0f ? weighted / area : p[mesh.grouped_triangles[e->first_triangle].x];
    float nearest = std::numeric_limits<float>::max();
    for_each_polygon(mesh, *e, [&](std::span<const std::uint32_t> v) {
      const glm::vec3 c = (p[v[0]] + p[v[1]] + p[v[2]]) / 3.0f;
      const float d = glm::length(c - mean);
      if (d < nearest) {
        nearest = d;
        e->center = c;
      }
    });
    return;
  }
  if (e->vertex_count == 4) {
    const glm::vec3 a = p[e->vertices[0]], b = p[e->vertices[1]], c = p[e->vertices[2]],
                    d = p[e->vertices[3]];
    const glm::vec3 cross = glm::cross(c - a, d - b);
    e->area = 0.5f * glm::length(cross);
    e->normal = unit_or(cross, e->normal);
    e->center = 0.25f * (a + b + c + d);
  } else {
    const glm::vec3 a = p[e->vertices[0]], b = p[e->vertices[1]], c = p[e->vertices[2]];
    const glm::vec3 cross = glm::cross(b - a, c - a);
    e->area = 0.5f * glm::length(cross);
    e->normal = unit_or(cross, e->normal);
    e->center = (a + b + c) / 3.0f;
  }
}

glm::vec3 point_on_element(const RadiosityMesh& mesh, const Element& e, float u, float v) {
  const auto& p = mesh.positions;
  auto in_triangle = [&](std::uint32_t i0, std::uint32_t i1, std::uint32_t i2, float s, float t) {
    const bool fold = s + t > 1.0f;
    if (fold) s = 1.0f - s, t = 1.0f - t;
    return p[i0] + s * (p[i1] - p[i0]) + t * (p[i2] - p[i0]);
  };
  if (e.vertex_count == 4) {
    const glm::vec3 a = p[e.vertices[0]], b = p[e.vertices[1]], c = p[e.vertices[2]],
                    d = p[e.vertices[3]];
    return (1 - u) * (1 - v) * a + u * (1 - v) * b + u * v * c + (1 - u) * v * d;
  }
  if (!e.is_grouped()) return in_triangle(e.vertices[0], e.vertices[1], e.vertices[2], u, v);
  // Walk the triangles to the one holding the share u of the area; what is left of u, rescaled,
  // is uniform again inside it.
  float target = u * e.area;
  const std::uint32_t last = e.first_triangle + e.triangle_count - 1;
  for (std::uint32_t t = e.first_triangle; t <= last; ++t) {
    const glm::uvec3 tri = mesh.grouped_triangles[t];
    const float a = 0.5f * glm::length(glm::cross(p[tri.y] - p[tri.x], p[tri.z] - p[tri.x]));
    if (target < a || t == last) {
      const float s = a > 0.0f ? std::clamp(target / a, 0.0f, 0.9999f) : 0.5f;
      return in_triangle(tri.x, tri.y, tri.z, s, v);
    }
    target -= a;
  }
  return e.center;
}

}  // namespace radlab
