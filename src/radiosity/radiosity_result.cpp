#include "radiosity/radiosity_result.h"

#include <span>

#include <limits>
#include <map>
#include <numbers>
#include <utility>

#include <glm/geometric.hpp>

#include "radiosity/display_normals.h"
#include "radiosity/display_textures.h"
#include "radiosity/grouped_shading.h"

namespace radlab {

std::vector<glm::dvec3> shown_radiosity(const RadiosityMesh& mesh, const SolverState& state,
                                        bool ambient) {
  std::vector<glm::dvec3> b = state.radiosity;
  if (!ambient) return b;
  const glm::dvec3 a = ambient_exitance(mesh, state);
  for (std::size_t i = 0; i < b.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (!e.covered)
      b[i] += (glm::dvec3(mesh.reflectance(e)) + glm::dvec3(mesh.transmittance(e))) * a;
  }
  return b;
}

std::vector<glm::vec3> vertex_radiosity(const RadiosityMesh& mesh,
                                        const std::vector<glm::dvec3>& element_radiosity) {
  const std::size_t n = mesh.positions.size();
  std::vector<glm::dvec3> sum(n, glm::dvec3(0.0)), covered_sum(n, glm::dvec3(0.0));
  std::vector<double> weight(n, 0.0), covered_weight(n, 0.0);
  bool grouped = false;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    grouped = grouped || e.is_grouped();
    for_each_corner(mesh, e, [&](std::uint32_t k, float area, glm::vec3, glm::vec3) {
      auto& s = e.covered ? covered_sum[k] : sum[k];
      auto& w = e.covered ? covered_weight[k] : weight[k];
      s += element_radiosity[i] * static_cast<double>(area);
      w += area;
    });
  }
  std::vector<glm::vec3> result(n, glm::vec3(0.0f));
  for (std::size_t k = 0; k < n; ++k) {
    // A vertex with only covered elements around it is hidden; it keeps their mean.
    if (weight[k] > 0.0)
      result[k] = glm::vec3(sum[k] / weight[k]);
    else if (covered_weight[k] > 0.0)
      result[k] = glm::vec3(covered_sum[k] / covered_weight[k]);
  }
  // Inside a grouped element every vertex would get the element's one value: plateaus. They
  // blend their neighbours' values instead, so that a curved model looks smooth.
  if (grouped) smooth_grouped_vertices(mesh, element_radiosity, &result);
  // A hanging vertex (adaptive meshing) takes the value the coarse edge it lies on
  // interpolates there, so that shading is continuous across the edge: no T-vertex cracks.
  for (const Element& e : mesh.elements) {
    for (int v = 0; v < e.vertex_count; ++v) {
      const std::uint32_t m = e.hanging[v];
      if (m == Element::kNoVertex) continue;
      result[m] = 0.5f * (result[e.vertices[v]] + result[e.vertices[(v + 1) % e.vertex_count]]);
    }
  }
  return result;
}

namespace {

// Every element edge once; an edge bounds a patch unless two elements of that one patch share
// it. Elements of a surface share vertices, so shared edges have the same index pair.
void add_edges(const RadiosityMesh& mesh, DisplayMesh* d) {
  struct Use {
    int patch = -1;
    int count = 0;
    bool patch_border = false;
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, Use> edges;
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> own;  // a grouped element's edges
  for (const Element& e : mesh.elements) {
    if (mesh.patches[e.patch].back) continue;  // drawn from its front layer
    own.clear();
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        std::uint32_t a = v[i], b = v[(i + 1) % v.size()];
        if (a > b) std::swap(a, b);
        ++own[{a, b}];
      }
    });
    for (const auto& [edge, count] : own) {
      if (count > 1) continue;  // between two of the element's own triangles: not an edge
      Use& use = edges[edge];
      if (use.count > 0 && use.patch != e.patch) use.patch_border = true;
      use.patch = e.patch;
      ++use.count;
    }
  }
  for (const auto& [edge, use] : edges) {
    const glm::uvec2 pair(edge.first, edge.second);
    d->element_edges.push_back(pair);
    if (use.count == 1 || use.patch_border) d->patch_edges.push_back(pair);
  }
}

}  // namespace

void element_triangles(const RadiosityMesh& mesh, const Element& e,
                       std::vector<glm::uvec3>* triangles) {
  if (e.is_grouped()) {
    triangles->insert(triangles->end(), mesh.grouped_triangles.begin() + e.first_triangle,
                      mesh.grouped_triangles.begin() + e.first_triangle + e.triangle_count);
    return;
  }
  std::uint32_t outline[8];
  int n = 0, first_hanging = -1;
  for (int v = 0; v < e.vertex_count; ++v) {
    outline[n++] = e.vertices[v];
    if (e.hanging[v] != Element::kNoVertex) {
      if (first_hanging < 0) first_hanging = n;
      outline[n++] = e.hanging[v];
    }
  }
  if (first_hanging < 0) {
    triangles->emplace_back(e.vertices[0], e.vertices[1], e.vertices[2]);
    if (e.vertex_count == 4) triangles->emplace_back(e.vertices[0], e.vertices[2], e.vertices[3]);
    return;
  }
  // The fan's two triangles beside the hanging vertex would be degenerate (it lies on the
  // edge between its neighbours), so the fan starts one further and ends one before.
  const std::uint32_t hub = outline[first_hanging];
  for (int k = 1; k + 1 < n; ++k) {
    const std::uint32_t a = outline[(first_hanging + k) % n],
                        b = outline[(first_hanging + k + 1) % n];
    triangles->emplace_back(hub, a, b);
  }
}

std::vector<glm::vec3> vertex_radiance(const RadiosityMesh& mesh,
                                       const std::vector<glm::dvec3>& element_radiosity) {
  std::vector<glm::vec3> v = vertex_radiosity(mesh, element_radiosity);
  for (glm::vec3& c : v) c /= std::numbers::pi_v<float>;  // exitance → radiance
  return v;
}

DisplayMesh radiosity_display_mesh(const RadiosityMesh& mesh,
                                   const std::vector<glm::dvec3>& element_radiosity) {
  DisplayMesh d;
  d.positions = mesh.positions;
  d.normals.assign(mesh.positions.size(), glm::vec3(0.0f));
  for (const Element& e : mesh.elements) {
    for_each_corner(mesh, e, [&](std::uint32_t k, float area, glm::vec3 normal, glm::vec3) {
      d.normals[k] += normal * area;
    });
  }
  // Covered elements first, recessed: they still fill the floor to the edge of a box standing
  // on it, but lose every depth tie with what covers them (no speckle under a coplanar light).
  // Translucent elements last, both layers, one-sided: each side shows its own radiosity.
  for_each_display_element(
      mesh, [&](const Element& e) { element_triangles(mesh, e, &d.triangles); },
      [&](int group) {
        if (group == 0) d.recessed_triangles = d.triangles.size();
        if (group == 1) d.one_sided_triangles = d.triangles.size();
      });
  d.one_sided_triangles = d.triangles.size() - d.one_sided_triangles;
  for (glm::vec3& n : d.normals) {
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  add_edges(mesh, &d);
  d.colors = vertex_radiance(mesh, element_radiosity);
  d.emission.assign(mesh.positions.size(), glm::vec3(0.0f));  // already inside B
  return d;
}

std::vector<BakedSurface> baked_surfaces(const Scene& scene, const RadiosityMesh& mesh,
                                         const std::vector<glm::dvec3>& element_radiosity,
                                         const std::vector<glm::vec3>* vertex_radiance) {
  DisplayMesh display = radiosity_display_mesh(mesh, element_radiosity);
  if (vertex_radiance) display.colors = *vertex_radiance;
  add_model_normals(scene, mesh, &display);
  add_display_textures(scene, mesh, &display);
  std::vector<BakedSurface> baked(scene.surfaces.size());
  std::vector<std::int64_t> local(mesh.positions.size(), -1);  // vertex → index in its surface
  for (std::size_t s = 0; s < baked.size(); ++s) {
    baked[s].name = scene.surfaces[s].name;
    // A base colour texture goes with the file, unless the surface emits (glTF's unlit
    // model has no emission to add): COLOR_0 is then the irradiance to multiply it by.
    const Material& m = scene.materials[scene.surfaces[s].material];
    if (display.textured() && m.base_color_texture.used() && !m.emits() &&
        s < mesh.surface_reflectance.size()) {
      baked[s].texture = m.base_color_texture;
      baked[s].texture.texcoord = 0;  // written as TEXCOORD_0
      baked[s].albedo_factor = mesh.surface_reflectance[s];
    }
  }
  auto vertex = [&](BakedSurface& b, std::uint32_t v) {
    if (local[v] < 0) {
      local[v] = static_cast<std::int64_t>(b.positions.size());
      b.positions.push_back(display.positions[v]);
      b.normals.push_back(display.normals[v]);
      if (b.texture.used()) {
        const Material& m = scene.materials[scene.surfaces[&b - baked.data()].material];
        b.texcoords.push_back(display.texcoords[m.base_color_texture.texcoord == 1 ? 1 : 0][v]);
        b.radiance.push_back(display.colors[v]);
        b.colors.push_back(glm::max(display.colors[v] - display.emission_mean[v], glm::vec3(0.0f)) /
                           glm::max(display.albedo_mean[v], glm::vec3(1e-6f)));
      } else {
        b.colors.push_back(display.colors[v]);
      }
    }
    return static_cast<unsigned>(local[v]);
  };
  // Vertices are never shared between surfaces, so one map serves them all. A translucent
  // surface is written as its front layer.
  for (const Element& e : mesh.elements) {
    if (mesh.patches[e.patch].back) continue;
    BakedSurface& b = baked[e.surface];
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      const unsigned v0 = vertex(b, v[0]), v1 = vertex(b, v[1]), v2 = vertex(b, v[2]);
      b.triangles.emplace_back(v0, v1, v2);
      if (v.size() == 4) b.triangles.emplace_back(v0, v2, vertex(b, v[3]));
    });
  }
  return baked;
}

std::vector<SurfaceRadiosity> surface_radiosity(const Scene& scene, const RadiosityMesh& mesh,
                                                const std::vector<glm::dvec3>& element_radiosity) {
  std::vector<SurfaceRadiosity> result(scene.surfaces.size());
  std::vector<double> visible_area(scene.surfaces.size(), 0.0);
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s < result.size(); ++s) {
    result[s].name = scene.surfaces[s].name;
    result[s].emission = glm::dvec3(mesh.surface_emission[s]);
    result[s].reflectance = glm::dvec3(mesh.surface_reflectance[s]);
    result[s].min = glm::dvec3(inf);
    result[s].max = glm::dvec3(-inf);
  }
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (mesh.patches[e.patch].back) continue;  // a translucent surface reports its front
    SurfaceRadiosity& r = result[e.surface];
    r.area += e.area;
    if (e.covered) continue;
    visible_area[e.surface] += e.area;
    r.radiosity += element_radiosity[i] * static_cast<double>(e.area);
    r.min = glm::min(r.min, element_radiosity[i]);
    r.max = glm::max(r.max, element_radiosity[i]);
  }
  for (std::size_t s = 0; s < result.size(); ++s) {
    if (visible_area[s] > 0.0) {
      result[s].radiosity /= visible_area[s];
    } else {
      result[s].min = result[s].max = glm::dvec3(0.0);
    }
  }
  // A textured surface reports its mean ρ and E over its elements (area-weighted).
  if (!mesh.element_albedo_scale.empty()) {
    const std::size_t n = result.size();
    std::vector<glm::dvec3> rho(n, glm::dvec3(0.0)), emitted(n, glm::dvec3(0.0));
    std::vector<double> area(n, 0.0);
    for (const Element& e : mesh.elements) {
      if (mesh.patches[e.patch].back) continue;
      rho[e.surface] += glm::dvec3(mesh.reflectance(e)) * static_cast<double>(e.area);
      emitted[e.surface] += glm::dvec3(mesh.emission(e)) * static_cast<double>(e.area);
      area[e.surface] += e.area;
    }
    for (std::size_t s = 0; s < n; ++s) {
      if (!scene.materials[scene.surfaces[s].material].textured() || !(area[s] > 0.0)) continue;
      result[s].reflectance = rho[s] / area[s];
      result[s].emission = emitted[s] / area[s];
    }
  }
  return result;
}

}  // namespace radlab
