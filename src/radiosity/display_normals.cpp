#include "radiosity/display_normals.h"

#include <glm/geometric.hpp>

#include "radiosity/meshing/element_textures.h"

namespace radlab {
namespace {

// The model's unit normal at a point of a source face, or zero where there is none.
glm::vec3 model_normal(const Surface& s, SourceFace source, glm::vec3 p) {
  if (source.count == 0 || s.normals.size() != s.positions.size()) return glm::vec3(0.0f);
  const SourcePoint at = locate_on_source(s, source, p);
  if (at.triangle >= s.triangles.size()) return glm::vec3(0.0f);
  const glm::uvec3 t = s.triangles[at.triangle];
  const glm::vec3 n = (1.0f - at.bary.x - at.bary.y) * s.normals[t.x] + at.bary.x * s.normals[t.y] +
                      at.bary.y * s.normals[t.z];
  const float length = glm::length(n);
  return length > 0.0f ? n / length : glm::vec3(0.0f);
}

}  // namespace

void add_model_normals(const Scene& scene, const RadiosityMesh& mesh, DisplayMesh* d) {
  const std::size_t n = d->positions.size();
  if (d->normals.size() != n) return;
  std::vector<glm::vec3> sum(n, glm::vec3(0.0f));
  std::vector<char> refused(n, 0);  // a model normal there faced away from its polygon
  auto add = [&](const Surface& s, SourceFace source, std::uint32_t v, float area,
                 glm::vec3 facet) {
    if (v >= n) return;
    const glm::vec3 m = model_normal(s, source, mesh.positions[v]);
    if (glm::dot(m, facet) <= 0.0f) {
      refused[v] = 1;
      return;
    }
    sum[v] += m * area;
  };
  const auto& p = mesh.positions;
  for (const Element& e : mesh.elements) {
    if (e.surface < 0 || static_cast<std::size_t>(e.surface) >= scene.surfaces.size()) continue;
    const Surface& s = scene.surfaces[e.surface];
    if (!e.is_grouped()) {
      for (int k = 0; k < e.vertex_count; ++k) add(s, e.source, e.vertices[k], e.area, e.normal);
      continue;
    }
    for (std::uint32_t t = e.first_triangle; t < e.first_triangle + e.triangle_count; ++t) {
      const SourceFace source =
          t < mesh.grouped_sources.size() ? mesh.grouped_sources[t] : SourceFace{};
      const glm::uvec3 tri = mesh.grouped_triangles[t];
      const glm::vec3 cross = glm::cross(p[tri.y] - p[tri.x], p[tri.z] - p[tri.x]);
      const float length = glm::length(cross);
      if (length <= 0.0f) continue;
      for (std::uint32_t v : {tri.x, tri.y, tri.z})
        add(s, source, v, 0.5f * length, cross / length);
    }
  }
  for (std::size_t v = 0; v < n; ++v) {
    const float length = glm::length(sum[v]);
    if (length > 0.0f && !refused[v]) d->normals[v] = sum[v] / length;
  }
}

}  // namespace radlab
