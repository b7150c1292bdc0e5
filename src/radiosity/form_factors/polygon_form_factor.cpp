#include "radiosity/form_factors/polygon_form_factor.h"

#include <cassert>
#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

namespace radlab {
namespace {

constexpr int kMaxVertices = 8;
constexpr int kMaxClipped = kMaxVertices + 1;  // clipping a convex polygon by a plane adds ≤ 1

// Sutherland–Hodgman against the half-space dot(p − point, normal) ≥ 0. Returns the count.
int clip_to_hemisphere(const glm::dvec3& point, const glm::dvec3& normal,
                       std::span<const glm::dvec3> in, glm::dvec3* out) {
  int count = 0;
  const std::size_t n = in.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = in[i];
    const glm::dvec3& b = in[(i + 1) % n];
    const double da = glm::dot(a - point, normal);
    const double db = glm::dot(b - point, normal);
    if (da >= 0.0) out[count++] = a;
    if ((da >= 0.0) != (db >= 0.0)) {
      const double t = da / (da - db);
      out[count++] = a + t * (b - a);
    }
  }
  assert(count <= kMaxClipped);
  return count;
}

}  // namespace

double point_to_polygon_form_factor(const glm::dvec3& point, const glm::dvec3& normal,
                                    std::span<const glm::dvec3> polygon,
                                    const glm::dvec3& polygon_normal) {
  assert(polygon.size() >= 3 && polygon.size() <= kMaxVertices);
  // The polygon emits only from its front side.
  if (glm::dot(point - polygon[0], polygon_normal) <= 0.0) return 0.0;

  glm::dvec3 clipped[kMaxClipped];
  const int n = clip_to_hemisphere(point, normal, polygon, clipped);
  if (n < 3) return 0.0;

  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const glm::dvec3 r0 = clipped[i] - point;
    const glm::dvec3 r1 = clipped[(i + 1) % n] - point;
    const glm::dvec3 cross = glm::cross(r0, r1);
    const double sin_length = glm::length(cross);
    // An edge seen end-on (or a vertex at the point itself) spans no solid angle.
    if (sin_length <= 1e-300) continue;
    const double angle = std::atan2(sin_length, glm::dot(r0, r1));
    sum += angle * glm::dot(normal, cross) / sin_length;
  }
  // The sign only says which way the contour winds as seen from the point.
  return std::fabs(sum) / (2.0 * std::numbers::pi);
}

}  // namespace radlab
