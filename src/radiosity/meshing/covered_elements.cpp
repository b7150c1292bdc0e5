#include "radiosity/meshing/covered_elements.h"

#include <algorithm>
#include <cmath>
#include <vector>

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

// Another surface lying on the element: parallel to it and in front of it within `contact`,
// or exactly in its plane facing the same way (the official Cornell light in the ceiling).
// Of two coincident surfaces the emitter is on top, else the later one in the file, so that
// exactly one of them is covered.
bool lies_on(const Element& e, const RadiosityMesh& mesh, const RayQueries& rays, float coincident,
             float contact, std::vector<RayHit>* hits) {
  rays.all_hits(e.center - contact * e.normal, e.normal, 0.0f, 2.0f * contact, hits);
  for (const RayHit& h : *hits) {
    if (h.surface == e.surface) continue;
    const float facing = glm::dot(h.geometric_normal, e.normal);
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

bool covered(const Element& e, const RadiosityMesh& mesh, const RayQueries& rays, float offset,
             float contact, std::vector<RayHit>* hits) {
  if (lies_on(e, mesh, rays, offset, contact, hits)) return true;
  const glm::vec3 origin = e.center + offset * e.normal;

  glm::vec3 t, b;
  basis(e.normal, &t, &b);
  // Eight directions 60° off the normal, plus the normal itself.
  constexpr int kProbes = 8;
  int clean_back_faces = 0;
  const float sin60 = 0.8660254f, cos60 = 0.5f;
  for (int i = 0; i <= kProbes; ++i) {
    glm::vec3 dir = e.normal;
    if (i < kProbes) {
      const float phi = 2.0f * 3.14159265f * i / kProbes;
      dir = glm::normalize(cos60 * e.normal + sin60 * (std::cos(phi) * t + std::sin(phi) * b));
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

}  // namespace

std::size_t mark_covered_elements(RadiosityMesh* mesh, const RayQueries& rays, float scene_radius) {
  const float offset = scene_radius * 1e-5f;  // off the element's own plane
  const float contact = scene_radius * 1e-3f;
  std::size_t count = 0;
  std::vector<RayHit> hits;
  for (Element& e : mesh->elements) {
    e.covered = e.area > 0.0f && covered(e, *mesh, rays, offset, contact, &hits);
    count += e.covered ? 1 : 0;
  }
  return count;
}

}  // namespace radlab
