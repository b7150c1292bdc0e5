#pragma once
// Exact ray intersection of CSG solids (scene/csg/csg.h) by interval lists: along a ray each
// primitive is a list of spans [entry, exit] where the ray is inside it; union, intersection
// and difference combine the lists; the solid's surface along the ray is the ends of the
// spans that remain. Each end remembers the primitive that bounds it (its normal, its
// material). No Embree here: TraceScene wraps this as user geometry.
#include <vector>

#include <glm/vec3.hpp>

#include "scene/csg/csg.h"

namespace radlab {

// One end of a span: where the ray enters or leaves, which primitive's surface that is, and
// that primitive's outward normal there (in the solid's frame, not yet oriented).
struct CsgEvent {
  float t = 0.0f;
  int primitive = -1;  // -1 on the sentinels at ±∞ that complements use
  glm::vec3 normal{0.0f};
};

struct CsgSpan {
  CsgEvent in, out;  // in.t < out.t
};

// The spans of the whole solid along origin + t·direction, both in the solid's frame (a
// direction of any length: t is the caller's), sorted, disjoint, over all t (negative too).
std::vector<CsgSpan> csg_spans(const CsgSolid& solid, const glm::vec3& origin,
                               const glm::vec3& direction);

struct CsgHit {
  float t = 0.0f;
  int primitive = -1;
  glm::vec3 normal{0.0f};  // world space, unit, the solid's outward normal
};

// The nearest point of the solid's surface on the world-space ray origin + t·direction with
// t in (t_min, t_max).
bool intersect_csg(const CsgSolid& solid, const glm::vec3& origin, const glm::vec3& direction,
                   float t_min, float t_max, CsgHit* hit);

}  // namespace radlab
