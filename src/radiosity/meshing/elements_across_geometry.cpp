#include "radiosity/meshing/elements_across_geometry.h"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <span>

#include <glm/geometric.hpp>

#include "radiosity/meshing/adaptive_mesh.h"
#include "radiosity/meshing/contact_cuts.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/radiosity_result.h"

namespace radlab {

std::vector<bool> elements_across_geometry(const RadiosityMesh& mesh, const RayQueries& rays) {
  std::vector<bool> crossed(mesh.elements.size(), false);
  for (std::size_t k = 0; k < mesh.elements.size(); ++k) {
    const Element& e = mesh.elements[k];
    if (e.covered) continue;
    bool cut = false;
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      for (std::size_t c = 0; c < v.size() && !cut; ++c) {
        const glm::vec3 a = mesh.positions[v[c]], b = mesh.positions[v[(c + 1) % v.size()]];
        const glm::vec3 a_in = a + 0.02f * (e.center - a), b_in = b + 0.02f * (e.center - b);
        const float length = glm::length(b_in - a_in);
        if (!(length > 0.0f)) continue;
        const glm::vec3 origin = a_in + 0.01f * length * e.normal;
        cut = rays.occluded(origin, (b_in - a_in) / length, 0.0f, length);
      }
    });
    crossed[k] = cut;
  }
  return crossed;
}

RadiosityMesh shoot_crossed_patches_by_element(const RadiosityMesh& mesh,
                                               const std::vector<bool>& crossed) {
  if (mesh.translucent()) return mesh;
  std::vector<char> split(mesh.patches.size(), 0);
  bool any = false;
  for (std::size_t k = 0; k < crossed.size(); ++k) {
    const Element& e = mesh.elements[k];
    const Patch& p = mesh.patches[e.patch];
    if (crossed[k] && !p.is_grouped() && p.element_count > 1) split[e.patch] = 1, any = true;
  }
  if (!any) return mesh;
  RadiosityMesh out = mesh;
  out.shading_stencil.reset();
  out.patches.clear();
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    const Patch& old = mesh.patches[p];
    if (!split[p]) {
      const int index = static_cast<int>(out.patches.size());
      out.patches.push_back(old);
      for (std::uint32_t i = old.first_element; i < old.first_element + old.element_count; ++i)
        out.elements[i].patch = index;
      continue;
    }
    // Each element its own patch, its polygon the shooter.
    for (std::uint32_t i = old.first_element; i < old.first_element + old.element_count; ++i) {
      Element& e = out.elements[i];
      Patch q = old;
      q.corner_count = e.vertex_count;
      q.radius = 0.0f;
      for (int c = 0; c < e.vertex_count; ++c) {
        q.corners[c] = mesh.positions[e.vertices[c]];
        q.radius = std::max(q.radius, glm::length(q.corners[c] - e.center));
      }
      q.center = e.center;
      q.normal = e.normal;
      q.area = e.area;
      q.first_element = i;
      q.element_count = 1;
      e.patch = static_cast<int>(out.patches.size());
      out.patches.push_back(q);
    }
  }
  return out;
}

namespace {

// Per element, whether its patch falls apart into two sides or more: its elements outside any
// solid (ContactCuts::inside), joined where they share a vertex, make more than one piece.
std::vector<bool> parted_patches(const ContactCuts& cuts) {
  const RadiosityMesh& mesh = cuts.mesh;
  std::vector<bool> parted(mesh.elements.size(), false);
  std::vector<std::uint32_t> root(mesh.positions.size());
  std::iota(root.begin(), root.end(), 0u);
  auto find = [&](std::uint32_t k) {
    while (root[k] != k) k = root[k] = root[root[k]];
    return k;
  };
  for (const Patch& p : mesh.patches) {
    const std::uint32_t first = p.first_element, last = first + p.element_count;
    bool cut = false;
    for (std::uint32_t i = first; i < last; ++i) cut = cut || (cuts.crossed[i] && !cuts.uncut[i]);
    if (!cut) continue;
    for (std::uint32_t i = first; i < last; ++i) {
      const Element& e = mesh.elements[i];
      if (cuts.inside[i] || e.is_grouped()) continue;
      for (int c = 1; c < e.vertex_count; ++c) root[find(e.vertices[c])] = find(e.vertices[0]);
    }
    std::uint32_t side = Element::kNoVertex;
    bool apart = false;
    for (std::uint32_t i = first; i < last && !apart; ++i) {
      const Element& e = mesh.elements[i];
      if (cuts.inside[i] || e.is_grouped()) continue;
      const std::uint32_t r = find(e.vertices[0]);
      if (side == Element::kNoVertex) side = r;
      apart = r != side;
    }
    for (std::uint32_t i = first; i < last; ++i) {
      parted[i] = apart;
      const Element& e = mesh.elements[i];
      for (int c = 0; c < e.vertex_count; ++c) root[e.vertices[c]] = e.vertices[c];  // next patch
    }
  }
  return parted;
}

}  // namespace

RadiosityMesh split_across_geometry(const RadiosityMesh& mesh, const RayQueries& rays,
                                    float scene_radius, std::size_t* split_count,
                                    bool crossed_by_element) {
  std::vector<bool> split = elements_across_geometry(mesh, rays);
  // Translucent and grouped elements stay whole, as refine_mesh's other callers keep them.
  for (std::size_t k = 0; k < split.size(); ++k)
    split[k] = split[k] && !mesh.elements[k].is_grouped() && !mesh.translucent();
  *split_count = static_cast<std::size_t>(std::count(split.begin(), split.end(), true));
  if (*split_count == 0) return mesh;
  // Cut along the planes of what cuts them (contact_cuts.h); where no plane was found, split
  // in four.
  const ContactCuts cuts = cut_along_contacts(mesh, rays, split);
  // A patch the cuts part into two sides (its elements outside any solid fall apart into
  // pieces that share no vertex: the rooms on the two sides of a partition) shoots from each
  // of its elements, so that it does not shoot its lit side's light from its dark side
  // (testing::partitioned_box's dark room got 2 % of the light through patches that span the
  // partition). A patch a box on the floor or a chair's leg cuts keeps one side around it, and
  // shoots whole: by element, the furnished room's small patches had slowed its solve (at
  // S = 4, 2.1 -> 2.4 %).
  std::vector<bool> by_element = crossed_by_element ? cuts.crossed : parted_patches(cuts);
  const RadiosityMesh shooting = shoot_crossed_patches_by_element(cuts.mesh, by_element);
  RadiosityMesh fine = refine_mesh(shooting, cuts.uncut);
  mark_covered_elements(&fine, rays, scene_radius);
  // The pieces inside a solid are covered: refine_mesh keeps the elements patch by patch, four
  // children for each it splits.
  std::size_t j = 0;
  for (const Patch& p : shooting.patches) {
    for (std::uint32_t i = p.first_element; i < p.first_element + p.element_count; ++i) {
      for (int c = 0; c < (cuts.uncut[i] ? 4 : 1); ++c, ++j)
        if (cuts.inside[i]) fine.elements[j].covered = true;
    }
  }
  return fine;
}

}  // namespace radlab
