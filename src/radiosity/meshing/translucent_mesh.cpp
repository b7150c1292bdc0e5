#include "radiosity/meshing/translucent_mesh.h"

#include <unordered_map>

namespace radlab {

void add_back_sides(RadiosityMesh* mesh) {
  if (mesh->surface_transmittance.empty()) return;
  const std::size_t front_patches = mesh->patches.size();
  const bool albedo = !mesh->element_albedo_scale.empty();
  const bool emission = !mesh->element_emission_scale.empty();
  // Per vertex of a translucent surface: its copy on the back (vertices are never shared
  // between surfaces, so one map serves them all).
  std::unordered_map<std::uint32_t, std::uint32_t> back_vertex;
  auto copy = [&](std::uint32_t v) {
    const auto [it, added] =
        back_vertex.try_emplace(v, static_cast<std::uint32_t>(mesh->positions.size()));
    if (added) mesh->positions.push_back(mesh->positions[v]);
    return it->second;
  };
  for (std::size_t p = 0; p < front_patches; ++p) {
    const glm::vec3 tau = mesh->surface_transmittance[mesh->patches[p].surface];
    if (tau == glm::vec3(0.0f)) continue;
    // Step 1: the patch turned over: corners in the opposite order, normal reversed.
    Patch back = mesh->patches[p];
    for (int c = 0; c < back.corner_count; ++c)
      back.corners[c] = mesh->patches[p].corners[back.corner_count - 1 - c];
    back.normal = -back.normal;
    back.back = true;
    back.twin = static_cast<int>(p);
    back.first_element = static_cast<std::uint32_t>(mesh->elements.size());
    const int back_index = static_cast<int>(mesh->patches.size());
    mesh->patches[p].twin = back_index;
    // Step 2: its elements, each reversed onto copied vertices, in the same order.
    const Patch& front = mesh->patches[p];
    for (std::uint32_t i = front.first_element; i < front.first_element + front.element_count;
         ++i) {
      Element e = mesh->elements[i];
      e.patch = back_index;
      e.covered = false;
      e.normal = -e.normal;  // kept by a zero-area element, which has none of its own
      if (e.is_grouped()) {
        e.first_triangle = static_cast<std::uint32_t>(mesh->grouped_triangles.size());
        const Element& source = mesh->elements[i];
        for (std::uint32_t t = source.first_triangle;
             t < source.first_triangle + source.triangle_count; ++t) {
          const glm::uvec3 tri = mesh->grouped_triangles[t];
          mesh->grouped_triangles.emplace_back(copy(tri.x), copy(tri.z), copy(tri.y));
          mesh->grouped_sources.push_back(mesh->grouped_sources[t]);
        }
      } else {
        for (int v = 0; v < e.vertex_count; ++v)
          e.vertices[v] = copy(mesh->elements[i].vertices[(e.vertex_count - v) % e.vertex_count]);
      }
      compute_element_geometry(*mesh, &e);
      mesh->elements.push_back(e);
      if (albedo) mesh->element_albedo_scale.push_back(mesh->element_albedo_scale[i]);
      if (emission) mesh->element_emission_scale.push_back(mesh->element_emission_scale[i]);
    }
    mesh->patches.push_back(back);
  }
}

}  // namespace radlab
