#include "radiosity/display_textures.h"

#include <array>
#include <numbers>
#include <span>

#include "radiosity/meshing/element_textures.h"
#include "radiosity/radiosity_result.h"

namespace radlab {
namespace {

// The texture coordinates (both sets, untransformed) at a point of the model.
std::array<glm::vec2, 2> raw_uv(const Surface& s, const SourcePoint& p) {
  std::array<glm::vec2, 2> out{glm::vec2(0.0f), glm::vec2(0.0f)};
  if (p.triangle >= s.triangles.size()) return out;
  const glm::uvec3 t = s.triangles[p.triangle];
  for (int set = 0; set < 2; ++set) {
    const auto& uv = s.texcoords[set];
    if (uv.size() != s.positions.size()) continue;
    out[set] = (1.0f - p.bary.x - p.bary.y) * uv[t.x] + p.bary.x * uv[t.y] + p.bary.y * uv[t.z];
  }
  return out;
}

}  // namespace

void add_display_textures(const Scene& scene, const RadiosityMesh& mesh, DisplayMesh* d) {
  const std::size_t surfaces = scene.surfaces.size();
  std::vector<int> material_of(surfaces, -1);  // per surface: its DisplayMesh material
  for (std::size_t s = 0; s < surfaces; ++s) {
    const Material& m = scene.materials[scene.surfaces[s].material];
    if (!m.textured() || s >= mesh.surface_reflectance.size()) continue;
    material_of[s] = static_cast<int>(d->materials.size());
    d->materials.push_back({m.base_color_texture, m.emissive_texture, mesh.surface_reflectance[s],
                            mesh.surface_emission[s] * std::numbers::inv_pi_v<float>});
  }
  if (d->materials.empty()) return;
  d->textures = &scene.textures;

  // Per vertex: its texture coordinates, from an element around it.
  const std::size_t n = d->positions.size();
  for (auto& uv : d->texcoords) uv.assign(n, glm::vec2(0.0f));
  std::vector<char> placed(n, 0);
  auto place = [&](const Surface& s, SourceFace source, std::uint32_t v) {
    if (v >= n || placed[v] || source.count == 0) return;
    const std::array<glm::vec2, 2> uv = raw_uv(s, locate_on_source(s, source, mesh.positions[v]));
    d->texcoords[0][v] = uv[0];
    d->texcoords[1][v] = uv[1];
    placed[v] = 1;
  };
  for (const Element& e : mesh.elements) {
    if (material_of[e.surface] < 0) continue;
    const Surface& s = scene.surfaces[e.surface];
    if (e.is_grouped()) {
      for (std::uint32_t t = e.first_triangle; t < e.first_triangle + e.triangle_count; ++t) {
        const SourceFace source =
            t < mesh.grouped_sources.size() ? mesh.grouped_sources[t] : SourceFace{};
        const glm::uvec3 tri = mesh.grouped_triangles[t];
        for (std::uint32_t v : {tri.x, tri.y, tri.z}) place(s, source, v);
      }
      continue;
    }
    for (int k = 0; k < e.vertex_count; ++k) {
      place(s, e.source, e.vertices[k]);
      if (e.hanging[k] != Element::kNoVertex) place(s, e.source, e.hanging[k]);
    }
  }

  // Per vertex: the mean ρ̄ and E/π of the elements around it, as the colours are averaged.
  std::vector<glm::dvec3> rho(mesh.elements.size()), emitted(mesh.elements.size());
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    rho[i] = glm::dvec3(mesh.reflectance(mesh.elements[i]));
    emitted[i] = glm::dvec3(mesh.emission(mesh.elements[i]));
  }
  d->albedo_mean = vertex_radiosity(mesh, rho);
  d->emission_mean = vertex_radiance(mesh, emitted);

  // The triangles in radiosity_display_mesh's order (for_each_display_element).
  std::size_t triangle = 0;
  std::vector<glm::uvec3> scratch;
  for_each_display_element(
      mesh,
      [&](const Element& e) {
        scratch.clear();
        element_triangles(mesh, e, &scratch);
        const int material = material_of[e.surface];
        if (material >= 0 && !scratch.empty()) {
          auto& ranges = d->textured_ranges;
          if (!ranges.empty() && ranges.back().material == material &&
              ranges.back().first_triangle + ranges.back().triangle_count == triangle) {
            ranges.back().triangle_count += scratch.size();
          } else {
            ranges.push_back({triangle, scratch.size(), material});
          }
        }
        triangle += scratch.size();
      },
      [](int) {});
}

}  // namespace radlab
