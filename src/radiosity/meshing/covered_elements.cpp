#include "radiosity/meshing/covered_elements.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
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

bool emits(const RadiosityMesh& mesh, int surface) {
  return mesh.surface_emission[surface] != glm::vec3(0.0f);
}

bool translucent_surface(const RadiosityMesh& mesh, int surface) {
  return surface >= 0 && static_cast<std::size_t>(surface) < mesh.surface_transmittance.size() &&
         mesh.surface_transmittance[surface] != glm::vec3(0.0f);
}

// Where an element is probed from: a point on it, just off its plane along its normal.
struct Site {
  glm::vec3 point{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
};

// Another surface lying on the element: parallel to it and in front of it within `contact`,
// or exactly in its plane facing the same way (the official Cornell light in the ceiling).
// Of two coincident surfaces the emitter is on top, else the later one in the file, so that
// exactly one of them is covered.
bool lies_on(const Element& e, const Site& site, const RadiosityMesh& mesh, const RayQueries& rays,
             float coincident, float contact, std::vector<RayHit>* hits) {
  rays.all_hits(site.point - contact * site.normal, site.normal, 0.0f, 2.0f * contact, hits);
  for (const RayHit& h : *hits) {
    if (h.surface == e.surface) continue;
    const float facing = glm::dot(h.geometric_normal, site.normal);
    if (std::fabs(facing) < 0.999f) continue;  // not parallel: it crosses, it does not cover
    const float height = h.t - contact;        // above the element's plane
    if (height > coincident) return true;
    if (height >= -coincident && facing > 0.0f) {
      const bool other_emits = emits(mesh, h.surface), self_emits = emits(mesh, e.surface);
      if (other_emits != self_emits ? other_emits : h.surface > e.surface) return true;
    }
  }
  return false;
}

// What lies where a probe meets its nearest face at t: whether a back face lies just before
// it (within `contact`) or at it, and whether a front face lies at it (within `coincident`).
// A back face just before a front one is the probe leaving a solid through a face another
// object rests on (a cushion on a sofa's base): the front face is that object's outside, not
// the room's. A thin object's own far side lies after its front face, not before.
struct ProbeHit {
  bool back_face = false, front_face = false;
};

ProbeHit faces_at(const RayQueries& rays, const glm::vec3& origin, const glm::vec3& dir, float t,
                  float contact, float coincident, std::vector<RayHit>* hits) {
  rays.all_hits(origin, dir, std::max(0.0f, t - contact), t + coincident, hits);
  ProbeHit out;
  for (const RayHit& h : *hits) {
    if (glm::dot(h.geometric_normal, dir) >= 0.0f)
      out.back_face = true;
    else if (h.t >= t - coincident)
      out.front_face = true;
  }
  return out;
}

bool covered_at(const Element& e, const Site& site, const RadiosityMesh& mesh,
                const RayQueries& rays, float offset, float contact, std::vector<RayHit>* hits) {
  if (lies_on(e, site, mesh, rays, offset, contact, hits)) return true;
  const glm::vec3 origin = site.point + offset * site.normal;

  glm::vec3 t, b;
  basis(site.normal, &t, &b);
  // Eight directions 60° off the normal, plus the normal itself.
  constexpr int kProbes = 8;
  int clean_back_faces = 0;
  const float sin60 = 0.8660254f, cos60 = 0.5f;
  for (int i = 0; i <= kProbes; ++i) {
    glm::vec3 dir = site.normal;
    if (i < kProbes) {
      const float phi = 2.0f * 3.14159265f * i / kProbes;
      dir = glm::normalize(cos60 * site.normal + sin60 * (std::cos(phi) * t + std::sin(phi) * b));
    }
    RayHit hit;
    if (!rays.intersect(origin, dir, 0.0f, 1e30f, &hit)) return false;  // sees the sky
    if (translucent_surface(mesh, hit.surface))
      return false;  // a translucent surface has two fronts
    const bool front = glm::dot(hit.geometric_normal, dir) < 0.0f;
    const ProbeHit at = faces_at(rays, origin, dir, hit.t, contact, offset, hits);
    if (front && !at.back_face) return false;  // sees a front face
    if (!at.front_face && !front) ++clean_back_faces;
  }
  // A back face with a front one at it, or just after, is also what a wall modelled twice,
  // back to back, looks like from the room: at least one probe must meet a back face alone.
  return clean_back_faces > 0;
}

// A grouped element's small faces may lie partly inside other geometry: a teapot's spout
// where it enters the body. Its centre (one of its faces) alone decided for all of them, and
// shut a visible part of the spout and the body around it out of the light and the gather.
// Instead its faces are probed each from its own centroid along its own normal (up to
// kMostProbed of them, spread over the element), and it is covered where the covered ones
// hold most of the probed area.
bool covered(const Element& e, const RadiosityMesh& mesh, const RayQueries& rays, float offset,
             float contact, std::vector<RayHit>* hits) {
  if (!e.is_grouped())
    return covered_at(e, {e.center, e.normal}, mesh, rays, offset, contact, hits);
  constexpr std::uint32_t kMostProbed = 8;
  const std::uint32_t stride = std::max(1u, (e.triangle_count + kMostProbed - 1) / kMostProbed);
  const auto& p = mesh.positions;
  float probed = 0.0f, shut = 0.0f;
  for (std::uint32_t k = 0; k < e.triangle_count; k += stride) {
    const glm::uvec3 tri = mesh.grouped_triangles[e.first_triangle + k];
    const glm::vec3 cross = glm::cross(p[tri.y] - p[tri.x], p[tri.z] - p[tri.x]);
    const float length = glm::length(cross);
    if (!(length > 0.0f) || !std::isfinite(length)) continue;
    const Site site{(p[tri.x] + p[tri.y] + p[tri.z]) / 3.0f, cross / length};
    probed += length;
    if (covered_at(e, site, mesh, rays, offset, contact, hits)) shut += length;
  }
  return probed > 0.0f && shut > 0.5f * probed;
}

}  // namespace

std::size_t mark_covered_elements(RadiosityMesh* mesh, const RayQueries& rays, float scene_radius) {
  const float offset = scene_radius * 1e-5f;  // off the element's own plane
  const float contact = scene_radius * 1e-3f;
  // In parallel: a million-triangle model's probes took a tenth of its meshing on one core.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, mesh->elements.size(), 256),
                    [&](const tbb::blocked_range<std::size_t>& range) {
                      std::vector<RayHit> hits;
                      for (std::size_t i = range.begin(); i != range.end(); ++i) {
                        Element& e = mesh->elements[i];
                        e.covered =
                            e.area > 0.0f && covered(e, *mesh, rays, offset, contact, &hits);
                      }
                    });
  return static_cast<std::size_t>(std::count_if(mesh->elements.begin(), mesh->elements.end(),
                                                [](const Element& e) { return e.covered; }));
}

}  // namespace radlab
