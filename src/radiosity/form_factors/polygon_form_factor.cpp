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

// atan2(s, c) for s > 0, in [0, π], to about 3e-14 of itself: the contour's edge angles are
// most of a ray-cast solve's arithmetic (std::atan2 was a sixth of the sphere box's whole
// solve), and a column is stored in floats anyway. The angle is folded onto [0, π/8] (the
// octant's symmetries and atan t = π/4 + atan((t − 1)/(t + 1))), where atan(t)/t is a
// polynomial in t² fitted by least squares on Chebyshev nodes (checked against std::atan2 in
// polygon_form_factor_test.cpp).
double edge_angle(double s, double c) {
  assert(s > 0.0);
  const double ac = std::fabs(c);
  const bool steep = s > ac;
  double t = steep ? ac / s : s / ac;
  double angle = 0.0;
  constexpr double kTanEighthPi = 0.41421356237309503;
  if (t > kTanEighthPi) {
    t = (t - 1.0) / (t + 1.0);
    angle = std::numbers::pi / 4.0;
  }
  const double z = t * t;
  constexpr double kC[] = {0.9999999999999741,   -0.33333333330872117, 0.1999999961323502,
                           -0.14285690810610158, 0.11110393860116777,  -0.09078501223855569,
                           0.07564452789794528,  -0.05877184834511281, 0.030701376584336037};
  double p = kC[8];
  for (int k = 7; k >= 0; --k) p = p * z + kC[k];
  angle += t * p;
  if (steep) angle = std::numbers::pi / 2.0 - angle;
  return c < 0.0 ? std::numbers::pi - angle : angle;
}

}  // namespace

double polygon_edge_angle(double sin_length, double cosine) {
  return edge_angle(sin_length, cosine);
}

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
    const double angle = edge_angle(sin_length, glm::dot(r0, r1));
    sum += angle * glm::dot(normal, cross) / sin_length;
  }
  // The sign only says which way the contour winds as seen from the point.
  return std::fabs(sum) / (2.0 * std::numbers::pi);
}

}  // namespace radlab
