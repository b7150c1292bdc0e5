#include "scene/csg/csg.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace radlab {
namespace {

// A point's place along a cylinder's or cone's axis: s from the base, and its offset from
// the axis.
struct AxialPoint {
  float s = 0.0f;
  glm::vec3 radial{0.0f};
};

AxialPoint axial(const CsgPrimitive& p, const glm::vec3& point) {
  const glm::vec3 q = point - p.base;
  AxialPoint a;
  a.s = glm::dot(q, p.axis);
  a.radial = q - a.s * p.axis;
  return a;
}

// A unit vector perpendicular to the axis, for points on it (where the radial one vanishes).
glm::vec3 any_perpendicular(const glm::vec3& axis) {
  const glm::vec3 t = std::abs(axis.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
  return glm::normalize(glm::cross(axis, t));
}

glm::vec3 radial_unit(const CsgPrimitive& p, const AxialPoint& a) {
  const float r = glm::length(a.radial);
  return r > 0.0f ? a.radial / r : any_perpendicular(p.axis);
}

// Which face of a box the point is nearest: 0/1 the −x/+x faces, 2/3 y, 4/5 z.
int box_face(const CsgPrimitive& p, const glm::vec3& point) {
  int best = 0;
  float nearest = std::numeric_limits<float>::max();
  for (int axis = 0; axis < 3; ++axis) {
    const float to_lo = std::abs(point[axis] - p.lo[axis]);
    const float to_hi = std::abs(p.hi[axis] - point[axis]);
    if (to_lo < nearest) nearest = to_lo, best = 2 * axis;
    if (to_hi < nearest) nearest = to_hi, best = 2 * axis + 1;
  }
  return best;
}

// The cone's side, as a distance: how far inside (positive) or outside the slanted wall.
float cone_side_distance(const CsgPrimitive& p, const AxialPoint& a) {
  const float k = p.radius / p.height;  // tan of the half angle
  return (p.radius - k * a.s - glm::length(a.radial)) / std::sqrt(1.0f + k * k);
}

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, §5.1.5).
glm::vec3 closest_on_triangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b,
                              const glm::vec3& c) {
  const glm::vec3 ab = b - a, ac = c - a, ap = p - a;
  const float d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0.0f && d2 <= 0.0f) return a;
  const glm::vec3 bp = p - b;
  const float d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0.0f && d4 <= d3) return b;
  const float vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0f && d1 >= 0.0f && d3 <= 0.0f) return a + (d1 / (d1 - d3)) * ab;
  const glm::vec3 cp = p - c;
  const float d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0.0f && d5 <= d6) return c;
  const float vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0f && d2 >= 0.0f && d6 <= 0.0f) return a + (d2 / (d2 - d6)) * ac;
  const float va = d3 * d6 - d5 * d4;
  if (va <= 0.0f && (d4 - d3) >= 0.0f && (d5 - d6) >= 0.0f)
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  const float denom = 1.0f / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

// The mesh triangle nearest the point, and how near.
std::pair<int, float> nearest_triangle(const CsgPrimitive& p, const glm::vec3& point) {
  int best = -1;
  float best_d2 = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < p.triangles.size(); ++i) {
    const glm::uvec3 t = p.triangles[i];
    const glm::vec3 q =
        closest_on_triangle(point, p.positions[t.x], p.positions[t.y], p.positions[t.z]);
    const float d2 = glm::dot(q - point, q - point);
    if (d2 < best_d2) best_d2 = d2, best = static_cast<int>(i);
  }
  return {best, std::sqrt(best_d2)};
}

// Inside a closed mesh: an odd number of crossings along a ray from the point. The ray's
// direction is off every axis and diagonal, so that it meets edges and vertices of meshes made
// on grids only with probability zero.
bool mesh_contains(const CsgPrimitive& p, const glm::vec3& point) {
  for (int k = 0; k < 3; ++k) {
    if (point[k] < p.bounds.min[k] || point[k] > p.bounds.max[k]) return false;
  }
  const glm::vec3 d = glm::normalize(glm::vec3(0.8017f, 0.3322f, 0.4967f));
  int crossings = 0;
  for (const glm::uvec3& tri : p.triangles) {
    float t;
    if (line_meets_triangle(point, d, p.positions[tri.x], p.positions[tri.y], p.positions[tri.z],
                            &t) &&
        t > 0.0f)
      ++crossings;
  }
  return crossings % 2 == 1;
}

void assign_signs(CsgSolid* solid, int node, float sign, int depth) {
  assert(depth <= kMaxCsgDepth + 1);
  const CsgNode& n = solid->nodes[node];
  if (n.op == CsgNode::Op::primitive) {
    solid->primitives[n.primitive].sign = sign;
    return;
  }
  for (std::size_t i = 0; i < n.children.size(); ++i) {
    const bool subtracted = n.op == CsgNode::Op::difference_of && i > 0;
    assign_signs(solid, n.children[i], subtracted ? -sign : sign, depth + 1);
  }
}

bool contains(const CsgSolid& solid, int node, const glm::vec3& point) {
  const CsgNode& n = solid.nodes[node];
  switch (n.op) {
    case CsgNode::Op::primitive:
      return primitive_contains(solid.primitives[n.primitive], point);
    case CsgNode::Op::union_of:
      return std::any_of(n.children.begin(), n.children.end(),
                         [&](int c) { return contains(solid, c, point); });
    case CsgNode::Op::intersection_of:
      return std::all_of(n.children.begin(), n.children.end(),
                         [&](int c) { return contains(solid, c, point); });
    case CsgNode::Op::difference_of:
      if (!contains(solid, n.children.front(), point)) return false;
      return std::none_of(n.children.begin() + 1, n.children.end(),
                          [&](int c) { return contains(solid, c, point); });
  }
  return false;
}

}  // namespace

bool primitive_contains(const CsgPrimitive& p, const glm::vec3& point) {
  switch (p.kind) {
    case CsgPrimitive::Kind::sphere:
      return glm::dot(point - p.center, point - p.center) <= p.radius * p.radius;
    case CsgPrimitive::Kind::box:
      return glm::all(glm::greaterThanEqual(point, p.lo)) &&
             glm::all(glm::lessThanEqual(point, p.hi));
    case CsgPrimitive::Kind::cylinder: {
      const AxialPoint a = axial(p, point);
      return a.s >= 0.0f && a.s <= p.height && glm::dot(a.radial, a.radial) <= p.radius * p.radius;
    }
    case CsgPrimitive::Kind::cone: {
      const AxialPoint a = axial(p, point);
      return a.s >= 0.0f && a.s <= p.height && cone_side_distance(p, a) >= 0.0f;
    }
    case CsgPrimitive::Kind::mesh:
      return mesh_contains(p, point);
  }
  return false;
}

bool csg_contains(const CsgSolid& solid, const glm::vec3& point) {
  return !solid.nodes.empty() && contains(solid, 0, point);
}

int primitive_face(const CsgPrimitive& p, const glm::vec3& point) {
  switch (p.kind) {
    case CsgPrimitive::Kind::box:
      return box_face(p, point);
    case CsgPrimitive::Kind::cylinder: {
      const AxialPoint a = axial(p, point);
      const float side = std::abs(p.radius - glm::length(a.radial));
      const float base = std::abs(a.s), top = std::abs(p.height - a.s);
      if (side <= base && side <= top) return 0;
      return base <= top ? 1 : 2;
    }
    case CsgPrimitive::Kind::cone: {
      const AxialPoint a = axial(p, point);
      return std::abs(cone_side_distance(p, a)) <= std::abs(a.s) ? 0 : 1;
    }
    case CsgPrimitive::Kind::sphere:
    case CsgPrimitive::Kind::mesh:
      return 0;
  }
  return 0;
}

glm::vec3 primitive_normal(const CsgPrimitive& p, const glm::vec3& point) {
  switch (p.kind) {
    case CsgPrimitive::Kind::sphere: {
      const glm::vec3 d = point - p.center;
      const float len = glm::length(d);
      return len > 0.0f ? d / len : glm::vec3(0.0f, 1.0f, 0.0f);
    }
    case CsgPrimitive::Kind::box: {
      const int face = box_face(p, point);
      glm::vec3 n(0.0f);
      n[face / 2] = face % 2 == 0 ? -1.0f : 1.0f;
      return n;
    }
    case CsgPrimitive::Kind::cylinder: {
      const int face = primitive_face(p, point);
      if (face == 1) return -p.axis;
      if (face == 2) return p.axis;
      return radial_unit(p, axial(p, point));
    }
    case CsgPrimitive::Kind::cone: {
      if (primitive_face(p, point) == 1) return -p.axis;
      // The gradient of |radial| + k·s: outwards and towards the apex.
      const AxialPoint a = axial(p, point);
      return glm::normalize(radial_unit(p, a) + (p.radius / p.height) * p.axis);
    }
    case CsgPrimitive::Kind::mesh: {
      const int t = nearest_triangle(p, point).first;
      if (t < 0) return glm::vec3(0.0f, 1.0f, 0.0f);
      const glm::uvec3 tri = p.triangles[t];
      glm::vec3 n = glm::cross(p.positions[tri.y] - p.positions[tri.x],
                               p.positions[tri.z] - p.positions[tri.x]);
      const float len = glm::length(n);
      n = len > 0.0f ? n / len : glm::vec3(0.0f, 1.0f, 0.0f);
      // Outward whatever the winding: the inside lies behind.
      const float h = 1e-4f * glm::length(p.bounds.max - p.bounds.min);
      return mesh_contains(p, point + h * n) && !mesh_contains(p, point - h * n) ? -n : n;
    }
  }
  return glm::vec3(0.0f, 1.0f, 0.0f);
}

float primitive_surface_distance(const CsgPrimitive& p, const glm::vec3& point) {
  switch (p.kind) {
    case CsgPrimitive::Kind::sphere:
      return std::abs(glm::length(point - p.center) - p.radius);
    case CsgPrimitive::Kind::box: {
      const glm::vec3 c = 0.5f * (p.lo + p.hi), h = 0.5f * (p.hi - p.lo);
      const glm::vec3 q = glm::abs(point - c) - h;
      const float outside = glm::length(glm::max(q, glm::vec3(0.0f)));
      const float inside = std::min(std::max(q.x, std::max(q.y, q.z)), 0.0f);
      return std::abs(outside + inside);
    }
    case CsgPrimitive::Kind::cylinder: {
      const AxialPoint a = axial(p, point);
      const float side = glm::length(a.radial) - p.radius;
      const float cap = std::max(-a.s, a.s - p.height);
      if (side > 0.0f && cap > 0.0f) return std::sqrt(side * side + cap * cap);
      if (side > 0.0f || cap > 0.0f) return std::max(side, cap);
      return -std::max(side, cap);
    }
    case CsgPrimitive::Kind::cone: {
      const AxialPoint a = axial(p, point);
      const float side = -cone_side_distance(p, a);
      const float cap = std::max(-a.s, a.s - p.height);
      return std::abs(std::max(side, cap));
    }
    case CsgPrimitive::Kind::mesh:
      return nearest_triangle(p, point).second;
  }
  return std::numeric_limits<float>::max();
}

Bounds csg_bounds(const CsgSolid& solid, int node) {
  const CsgNode& n = solid.nodes[node];
  if (n.op == CsgNode::Op::primitive) return solid.primitives[n.primitive].bounds;
  const auto empty = [](const Bounds& b) { return glm::any(glm::greaterThan(b.min, b.max)); };
  Bounds b = csg_bounds(solid, n.children.front());
  if (n.op == CsgNode::Op::difference_of) return b;
  for (std::size_t i = 1; i < n.children.size(); ++i) {
    const Bounds c = csg_bounds(solid, n.children[i]);
    if (n.op == CsgNode::Op::union_of) {
      if (empty(c)) continue;  // an empty operand adds nothing to a union
      if (empty(b)) {
        b = c;
        continue;
      }
      b.min = glm::min(b.min, c.min);
      b.max = glm::max(b.max, c.max);
    } else {
      b.min = glm::max(b.min, c.min);
      b.max = glm::min(b.max, c.max);
    }
  }
  return b;
}

void assign_csg_signs(CsgSolid* solid) {
  if (!solid->nodes.empty()) assign_signs(solid, 0, 1.0f, 0);
}

bool line_meets_triangle(const glm::vec3& o, const glm::vec3& d, const glm::vec3& a,
                         const glm::vec3& b, const glm::vec3& c, float* t) {
  // Möller–Trumbore, without its t > 0 test.
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 h = glm::cross(d, e2);
  const float det = glm::dot(e1, h);
  if (det == 0.0f) return false;
  const float inv = 1.0f / det;
  const glm::vec3 s = o - a;
  const float u = inv * glm::dot(s, h);
  if (u < 0.0f || u > 1.0f) return false;
  const glm::vec3 q = glm::cross(s, e1);
  const float v = inv * glm::dot(d, q);
  if (v < 0.0f || u + v > 1.0f) return false;
  *t = inv * glm::dot(e2, q);
  return true;
}

}  // namespace radlab
