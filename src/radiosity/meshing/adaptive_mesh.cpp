#include "radiosity/meshing/adaptive_mesh.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "radiosity/radiosity_result.h"

namespace radlab {
namespace {

double luminance(const glm::dvec3& c) { return (c.x + c.y + c.z) / 3.0; }

using Edge = std::pair<std::uint32_t, std::uint32_t>;
Edge edge_key(std::uint32_t a, std::uint32_t b) { return a < b ? Edge{a, b} : Edge{b, a}; }

}  // namespace

std::vector<bool> elements_to_refine(const RadiosityMesh& mesh,
                                     const std::vector<glm::dvec3>& element_radiosity,
                                     const RefinementParams& params) {
  const std::vector<glm::vec3> vertex = vertex_radiosity(mesh, element_radiosity);
  double sum = 0.0, area = 0.0;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    if (mesh.elements[i].covered) continue;
    sum += luminance(element_radiosity[i]) * mesh.elements[i].area;
    area += mesh.elements[i].area;
  }
  const double floor = area > 0.0 ? 0.05 * sum / area : 0.0;
  std::vector<bool> split(mesh.elements.size(), false);
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    // A grouped element is whole input triangles: there is no finer mesh to split it into.
    if (e.covered || e.area <= params.min_area || e.is_grouped()) continue;
    // A translucent element stays whole: its twin on the other side must stay its match.
    if (mesh.patches[e.patch].twin >= 0) continue;
    const double own = luminance(element_radiosity[i]);
    double variation = 0.0;
    for (int v = 0; v < e.vertex_count; ++v)
      variation =
          std::max(variation, std::fabs(luminance(glm::dvec3(vertex[e.vertices[v]])) - own));
    split[i] = variation > params.threshold * (own + floor);
  }
  return split;
}

RadiosityMesh refine_mesh(const RadiosityMesh& mesh, const std::vector<bool>& split) {
  RadiosityMesh out;
  out.positions = mesh.positions;
  out.grouped_triangles = mesh.grouped_triangles;
  out.grouped_sources = mesh.grouped_sources;
  out.surface_reflectance = mesh.surface_reflectance;
  out.surface_emission = mesh.surface_emission;
  out.surface_transmittance = mesh.surface_transmittance;
  out.lights = mesh.lights;

  // Step 1: a midpoint on every edge of every element to split, shared by the elements on both
  // sides (vertices are shared within a surface, so a shared edge has one key).
  std::map<Edge, std::uint32_t> midpoints;
  auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
    const auto [it, added] =
        midpoints.emplace(edge_key(a, b), static_cast<std::uint32_t>(out.positions.size()));
    if (added) out.positions.push_back(0.5f * (mesh.positions[a] + mesh.positions[b]));
    return it->second;
  };
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    if (!split[i]) continue;
    const Element& e = mesh.elements[i];
    for (int v = 0; v < e.vertex_count; ++v)
      midpoint(e.vertices[v], e.vertices[(v + 1) % e.vertex_count]);
  }

  // Step 2: patch by patch, each element or its four children, so patches keep contiguous
  // element ranges.
  out.patches = mesh.patches;
  std::vector<std::uint32_t> parent_of;  // each new element's element in `mesh`
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    Patch& patch = out.patches[p];
    const Patch& old = mesh.patches[p];
    patch.first_element = static_cast<std::uint32_t>(out.elements.size());
    for (std::uint32_t i = old.first_element; i < old.first_element + old.element_count; ++i) {
      const Element& e = mesh.elements[i];
      Element base = e;
      base.covered = false;
      base.hanging.fill(Element::kNoVertex);
      auto child = [&](std::initializer_list<std::uint32_t> vertices) {
        Element c = base;
        c.vertex_count = static_cast<int>(vertices.size());
        std::copy(vertices.begin(), vertices.end(), c.vertices.begin());
        compute_element_geometry(out, &c);
        out.elements.push_back(c);
        parent_of.push_back(i);
      };
      const auto& v = e.vertices;
      if (!split[i]) {
        // Where a split neighbour put a midpoint on an edge, it hangs there.
        for (int k = 0; k < e.vertex_count; ++k) {
          const auto it = midpoints.find(edge_key(v[k], v[(k + 1) % e.vertex_count]));
          if (it != midpoints.end()) base.hanging[k] = it->second;
        }
        out.elements.push_back(base);
        parent_of.push_back(i);
      } else if (e.vertex_count == 4) {
        const std::uint32_t m01 = midpoint(v[0], v[1]), m12 = midpoint(v[1], v[2]),
                            m23 = midpoint(v[2], v[3]), m30 = midpoint(v[3], v[0]);
        const auto c = static_cast<std::uint32_t>(out.positions.size());
        out.positions.push_back(0.25f * (mesh.positions[v[0]] + mesh.positions[v[1]] +
                                         mesh.positions[v[2]] + mesh.positions[v[3]]));
        child({v[0], m01, c, m30});
        child({m01, v[1], m12, c});
        child({c, m12, v[2], m23});
        child({m30, c, m23, v[3]});
      } else {
        const std::uint32_t m01 = midpoint(v[0], v[1]), m12 = midpoint(v[1], v[2]),
                            m20 = midpoint(v[2], v[0]);
        child({v[0], m01, m20});
        child({m01, v[1], m12});
        child({m20, m12, v[2]});
        child({m01, m12, m20});
      }
    }
    patch.element_count = static_cast<std::uint32_t>(out.elements.size()) - patch.first_element;
  }
  // A child keeps its parent's texture means: close enough for a quarter of the element.
  for (auto [from, to] : {std::pair{&mesh.element_albedo_scale, &out.element_albedo_scale},
                          std::pair{&mesh.element_emission_scale, &out.element_emission_scale}}) {
    if (from->empty()) continue;
    to->reserve(parent_of.size());
    for (std::uint32_t p : parent_of) to->push_back((*from)[p]);
  }
  return out;
}

}  // namespace radlab
