#include "raytrace/csg_intersect.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <glm/geometric.hpp>

namespace radlab {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
using Spans = std::vector<CsgSpan>;

CsgEvent event(float t, int primitive, const glm::vec3& normal) { return {t, primitive, normal}; }

// The interval (t0, t1) of a ray inside the slab lo ≤ s(t) ≤ hi, s(t) = s0 + t·ds; false when
// it misses.
bool slab(float s0, float ds, float lo, float hi, float* t0, float* t1) {
  if (ds == 0.0f) {
    *t0 = -kInf, *t1 = kInf;
    return s0 >= lo && s0 <= hi;
  }
  const float a = (lo - s0) / ds, b = (hi - s0) / ds;
  *t0 = std::min(a, b), *t1 = std::max(a, b);
  return true;
}

// Real roots of a t² + 2 b t + c = 0 (b halved), t0 ≤ t1, stable against cancellation.
bool quadratic(float a, float b, float c, float* t0, float* t1) {
  const double disc = static_cast<double>(b) * b - static_cast<double>(a) * c;
  if (disc < 0.0 || a == 0.0f) return false;
  const double q = -(b + std::copysign(std::sqrt(disc), static_cast<double>(b)));
  if (q == 0.0) return false;
  double r0 = q / a, r1 = c / q;
  if (r0 > r1) std::swap(r0, r1);
  *t0 = static_cast<float>(r0), *t1 = static_cast<float>(r1);
  return true;
}

void sphere_spans(const CsgPrimitive& p, int id, const glm::vec3& o, const glm::vec3& d,
                  Spans* out) {
  const glm::vec3 oc = o - p.center;
  float t0, t1;
  if (!quadratic(glm::dot(d, d), glm::dot(oc, d), glm::dot(oc, oc) - p.radius * p.radius, &t0,
                 &t1) ||
      !(t0 < t1))
    return;
  out->push_back(
      {event(t0, id, (oc + t0 * d) / p.radius), event(t1, id, (oc + t1 * d) / p.radius)});
}

void box_spans(const CsgPrimitive& p, int id, const glm::vec3& o, const glm::vec3& d, Spans* out) {
  float t_in = -kInf, t_out = kInf;
  glm::vec3 n_in(0.0f), n_out(0.0f);
  for (int k = 0; k < 3; ++k) {
    float a, b;
    if (!slab(o[k], d[k], p.lo[k], p.hi[k], &a, &b)) return;
    if (d[k] == 0.0f) continue;
    glm::vec3 n(0.0f);
    n[k] = d[k] > 0.0f ? -1.0f : 1.0f;  // entering through the face that faces the ray
    if (a > t_in) t_in = a, n_in = n;
    if (b < t_out) t_out = b, n_out = -n;
  }
  if (t_in < t_out) out->push_back({event(t_in, id, n_in), event(t_out, id, n_out)});
}

// Cylinders and cones: the ray in the frame of the axis.
struct AxialRay {
  float s0, ds;      // along the axis, from the base
  glm::vec3 r0, dr;  // across it
};

AxialRay axial_ray(const CsgPrimitive& p, const glm::vec3& o, const glm::vec3& d) {
  const glm::vec3 q = o - p.base;
  AxialRay a;
  a.s0 = glm::dot(q, p.axis);
  a.ds = glm::dot(d, p.axis);
  a.r0 = q - a.s0 * p.axis;
  a.dr = d - a.ds * p.axis;
  return a;
}

// The span inside both (c0, c1) and the side's set: one interval, or the complement of one
// (a cone's side quadratic opening upwards); the result of a convex primitive is one span.
bool clip(float c0, float c1, float s0, float s1, bool complement, float* t0, float* t1,
          bool* side_in, bool* side_out) {
  if (!complement) {
    *t0 = std::max(c0, s0), *t1 = std::min(c1, s1);
    *side_in = s0 > c0, *side_out = s1 < c1;
    return *t0 < *t1;
  }
  // (−∞, s0] ∪ [s1, ∞) against (c0, c1): the piece that survives (only one can, for a convex
  // solid; if both do from rounding, their hull).
  const bool low = c0<s0, high = c1> s1;
  if (!low && !high) return false;
  *t0 = low ? c0 : std::max(c0, s1);
  *t1 = high ? c1 : std::min(c1, s0);
  *side_in = !low && s1 > c0;
  *side_out = !high && s0 < c1;
  return *t0 < *t1;
}

void cylinder_spans(const CsgPrimitive& p, int id, const glm::vec3& o, const glm::vec3& d,
                    Spans* out) {
  const AxialRay a = axial_ray(p, o, d);
  float c0, c1;
  if (!slab(a.s0, a.ds, 0.0f, p.height, &c0, &c1)) return;
  float s0 = -kInf, s1 = kInf;
  const float qa = glm::dot(a.dr, a.dr);
  const float qc = glm::dot(a.r0, a.r0) - p.radius * p.radius;
  if (qa == 0.0f) {
    if (qc > 0.0f) return;  // parallel to the axis, outside
  } else if (!quadratic(qa, glm::dot(a.r0, a.dr), qc, &s0, &s1)) {
    return;
  }
  float t0, t1;
  bool side_in, side_out;
  if (!clip(c0, c1, s0, s1, false, &t0, &t1, &side_in, &side_out)) return;
  const auto normal = [&](float t, bool side, bool entering) {
    if (side) return (a.r0 + t * a.dr) / p.radius;
    // A cap: the base's normal is −axis; which cap depends on the direction along the axis.
    const bool at_base = (a.ds > 0.0f) == entering;
    return at_base ? -p.axis : p.axis;
  };
  out->push_back(
      {event(t0, id, normal(t0, side_in, true)), event(t1, id, normal(t1, side_out, false))});
}

void cone_spans(const CsgPrimitive& p, int id, const glm::vec3& o, const glm::vec3& d, Spans* out) {
  const AxialRay a = axial_ray(p, o, d);
  float c0, c1;
  if (!slab(a.s0, a.ds, 0.0f, p.height, &c0, &c1)) return;
  // Inside the side: k²(h − s)² − |radial|² ≥ 0, k = r/h; within the slab only the nappe
  // that opens towards the base exists.
  const float k2 = (p.radius / p.height) * (p.radius / p.height);
  const float w = p.height - a.s0;
  const float qa = k2 * a.ds * a.ds - glm::dot(a.dr, a.dr);
  const float qb = -k2 * w * a.ds - glm::dot(a.r0, a.dr);  // halved
  const float qc = k2 * w * w - glm::dot(a.r0, a.r0);
  float s0 = -kInf, s1 = kInf;
  bool complement = false;
  if (qa == 0.0f) {
    // Linear: 2 qb t + qc ≥ 0.
    if (qb == 0.0f) {
      if (qc < 0.0f) return;
    } else {
      const float root = -qc / (2.0f * qb);
      (qb > 0.0f ? s0 : s1) = root;
    }
  } else if (!quadratic(qa, qb, qc, &s0, &s1)) {
    if (qa < 0.0f) return;  // the quadratic is negative everywhere: outside
  } else {
    complement = qa > 0.0f;
  }
  float t0, t1;
  bool side_in, side_out;
  if (!clip(c0, c1, s0, s1, complement, &t0, &t1, &side_in, &side_out)) return;
  const float k = p.radius / p.height;
  const auto normal = [&](float t, bool side) {
    if (!side) return -p.axis;  // the base (the apex plane touches at a point only)
    const glm::vec3 r = a.r0 + t * a.dr;
    const float len = glm::length(r);
    const glm::vec3 e = len > 0.0f ? r / len : glm::vec3(0.0f);
    return glm::normalize(e + k * p.axis);
  };
  out->push_back({event(t0, id, normal(t0, side_in)), event(t1, id, normal(t1, side_out))});
}

void mesh_spans(const CsgPrimitive& p, int id, const glm::vec3& o, const glm::vec3& d, Spans* out) {
  float b0 = -kInf, b1 = kInf;
  for (int k = 0; k < 3; ++k) {
    float a, b;
    if (!slab(o[k], d[k], p.bounds.min[k], p.bounds.max[k], &a, &b)) return;
    b0 = std::max(b0, a), b1 = std::min(b1, b);
  }
  if (!(b0 <= b1)) return;
  // Every crossing along the whole line (Möller–Trumbore, any t); inside by parity.
  std::vector<CsgEvent> crossings;
  for (const glm::uvec3& tri : p.triangles) {
    const glm::vec3 a = p.positions[tri.x], b = p.positions[tri.y], c = p.positions[tri.z];
    float t;
    if (line_meets_triangle(o, d, a, b, c, &t))
      crossings.push_back(event(t, id, glm::normalize(glm::cross(b - a, c - a))));
  }
  std::sort(crossings.begin(), crossings.end(),
            [](const CsgEvent& a, const CsgEvent& b) { return a.t < b.t; });
  for (std::size_t i = 0; i + 1 < crossings.size(); i += 2) {
    if (crossings[i].t < crossings[i + 1].t) out->push_back({crossings[i], crossings[i + 1]});
  }
}

Spans primitive_spans(const CsgSolid& solid, int id, const glm::vec3& o, const glm::vec3& d) {
  Spans out;
  const CsgPrimitive& p = solid.primitives[id];
  switch (p.kind) {
    case CsgPrimitive::Kind::sphere:
      sphere_spans(p, id, o, d, &out);
      break;
    case CsgPrimitive::Kind::box:
      box_spans(p, id, o, d, &out);
      break;
    case CsgPrimitive::Kind::cylinder:
      cylinder_spans(p, id, o, d, &out);
      break;
    case CsgPrimitive::Kind::cone:
      cone_spans(p, id, o, d, &out);
      break;
    case CsgPrimitive::Kind::mesh:
      mesh_spans(p, id, o, d, &out);
      break;
  }
  return out;
}

// Union of sorted, disjoint lists: everything sorted by entry, overlapping spans merged.
Spans unite(Spans all) {
  std::sort(all.begin(), all.end(),
            [](const CsgSpan& a, const CsgSpan& b) { return a.in.t < b.in.t; });
  Spans out;
  for (const CsgSpan& s : all) {
    if (!out.empty() && s.in.t <= out.back().out.t) {
      if (s.out.t > out.back().out.t) out.back().out = s.out;
    } else {
      out.push_back(s);
    }
  }
  return out;
}

// Intersection of two sorted, disjoint lists: a merge walk.
Spans intersect(const Spans& a, const Spans& b) {
  Spans out;
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    const CsgEvent& in = a[i].in.t >= b[j].in.t ? a[i].in : b[j].in;
    const CsgEvent& exit = a[i].out.t <= b[j].out.t ? a[i].out : b[j].out;
    if (in.t < exit.t) out.push_back({in, exit});
    (a[i].out.t <= b[j].out.t ? i : j)++;
  }
  return out;
}

// The gaps of a sorted, disjoint list over the whole line: leaving a span is entering a gap.
Spans complement(const Spans& a) {
  Spans out;
  CsgEvent start = event(-kInf, -1, glm::vec3(0.0f));
  for (const CsgSpan& s : a) {
    if (start.t < s.in.t) out.push_back({start, s.in});
    start = s.out;
  }
  if (start.t < kInf) out.push_back({start, event(kInf, -1, glm::vec3(0.0f))});
  return out;
}

Spans node_spans(const CsgSolid& solid, int node, const glm::vec3& o, const glm::vec3& d) {
  const CsgNode& n = solid.nodes[node];
  switch (n.op) {
    case CsgNode::Op::primitive:
      return primitive_spans(solid, n.primitive, o, d);
    case CsgNode::Op::union_of: {
      Spans all;
      for (int c : n.children) {
        const Spans s = node_spans(solid, c, o, d);
        all.insert(all.end(), s.begin(), s.end());
      }
      return unite(std::move(all));
    }
    case CsgNode::Op::intersection_of: {
      Spans acc = node_spans(solid, n.children.front(), o, d);
      for (std::size_t i = 1; i < n.children.size() && !acc.empty(); ++i)
        acc = intersect(acc, node_spans(solid, n.children[i], o, d));
      return acc;
    }
    case CsgNode::Op::difference_of: {
      Spans acc = node_spans(solid, n.children.front(), o, d);
      for (std::size_t i = 1; i < n.children.size() && !acc.empty(); ++i)
        acc = intersect(acc, complement(node_spans(solid, n.children[i], o, d)));
      return acc;
    }
  }
  return {};
}

}  // namespace

std::vector<CsgSpan> csg_spans(const CsgSolid& solid, const glm::vec3& origin,
                               const glm::vec3& direction) {
  if (solid.nodes.empty()) return {};
  return node_spans(solid, 0, origin, direction);
}

bool intersect_csg(const CsgSolid& solid, const glm::vec3& origin, const glm::vec3& direction,
                   float t_min, float t_max, CsgHit* hit) {
  // The solid's frame is an affine map of the world's: t is the same in both.
  const glm::vec3 o = glm::vec3(solid.to_local * glm::vec4(origin, 1.0f));
  const glm::vec3 d = glm::vec3(solid.to_local * glm::vec4(direction, 0.0f));
  for (const CsgSpan& s : csg_spans(solid, o, d)) {
    for (const CsgEvent* e : {&s.in, &s.out}) {
      if (!(e->t > t_min)) continue;
      if (!(e->t < t_max) || e->primitive < 0) return false;
      hit->t = e->t;
      hit->primitive = e->primitive;
      glm::vec3 n = glm::normalize(solid.normal_to_world * e->normal);
      // Outward: against the ray where it enters the solid, along it where it leaves.
      const bool entering = e == &s.in;
      if ((glm::dot(n, direction) > 0.0f) == entering) n = -n;
      hit->normal = n;
      return true;
    }
  }
  return false;
}

}  // namespace radlab
