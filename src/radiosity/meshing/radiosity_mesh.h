#pragma once

#include <array>
#include <cassert>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace radlab {

// The two-level mesh of Cohen et al. 1986: surfaces are split into patches, which shoot
// light, and each patch into elements, which receive it. Elements of one surface share
// vertices, so Gouraud interpolation of vertex radiosities is continuous across them.

struct Patch {
  int surface = 0;
  // The patch polygon (counter-clockwise seen from its front), the shooter in form factors.
  // A patch grouped from several small input triangles has no single polygon: corner_count
  // is 0 and the shooter is the union of its elements' polygons (see is_grouped()).
  std::array<glm::vec3, 4> corners{};
  int corner_count = 4;  // 3 or 4; 0 for a grouped patch
  glm::vec3 center{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // grouped: the area-weighted mean of its elements'
  float area = 0.0f;
  float radius = 0.0f;  // of a sphere about `center` holding the whole patch
  bool is_grouped() const { return corner_count == 0; }
  std::uint32_t first_element = 0;  // its elements are [first, first + count)
  std::uint32_t element_count = 0;
  // A translucent surface (KHR_materials_diffuse_transmission) is meshed twice, once for each
  // side, as two one-sided layers of patches facing apart (radiosity/meshing/translucent_mesh.h):
  // `twin` is the patch on the other side (its elements the twins of these, in the same
  // order), −1 on an opaque surface; `back` marks the layer facing against the surface's
  // winding.
  int twin = -1;
  bool back = false;
};

// Which of the scene surface's triangles a piece of the mesh was cut from: `count` (1, or 2
// for a quad merged from two) consecutive triangles from `first`. What maps a point of an
// element back to the model's texture coordinates.
struct SourceFace {
  std::uint32_t first = 0;
  std::uint32_t count = 0;  // 0: unknown (a mesh built by hand)
};

struct Element {
  int patch = 0;
  int surface = 0;
  std::array<std::uint32_t, 4> vertices{};  // counter-clockwise; 3 used for triangles
  int vertex_count = 4;                     // 3 or 4; 0 for a grouped element
  // A grouped element: several whole input triangles, smaller than an element, gathered into
  // one receiver of about the element size. Its triangles are
  // RadiosityMesh::grouped_triangles[first, first + count); `vertices` is unused.
  std::uint32_t first_triangle = 0;
  std::uint32_t triangle_count = 0;
  bool is_grouped() const { return vertex_count == 0; }
  SourceFace source;  // the face it was cut from (grouped: see RadiosityMesh::grouped_sources)
  glm::vec3 center{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  float area = 0.0f;
  // Lies under other geometry (the Cornell ceiling behind its light, a floor under a box):
  // it receives nothing and stays out of vertex averages and surface means.
  bool covered = false;
  // Adaptive meshing: the vertex in the middle of edge i (from vertex i to i + 1) where a
  // split neighbour put one, else kNoVertex. The element itself is still the polygon of its
  // corners; the display mesh draws it around these.
  static constexpr std::uint32_t kNoVertex = 0xffffffffu;
  std::array<std::uint32_t, 4> hanging{kNoVertex, kNoVertex, kNoVertex, kNoVertex};
};

struct RadiosityMesh {
  std::vector<glm::vec3> positions;           // shared vertices
  std::vector<glm::uvec3> grouped_triangles;  // the grouped elements' triangles
  std::vector<SourceFace> grouped_sources;    // the face each grouped triangle belongs to
  std::vector<Patch> patches;
  std::vector<Element> elements;
  // Per scene surface: diffuse reflectance ρ and emitted exitance E = π × glTF radiance.
  std::vector<glm::vec3> surface_reflectance;
  std::vector<glm::vec3> surface_emission;
  // Per scene surface: diffuse transmittance τ (empty: none). A translucent element passes τ
  // of what it receives to its twin on the other side: B = E + ρH + τH_twin.
  std::vector<glm::vec3> surface_transmittance;
  // The scene's point and spot lights (directional lights do not take part in radiosity).
  std::vector<Light> lights;

  // Caches built on first use from the geometry above (see grouped_shading.cpp): the blend
  // weights of vertices inside grouped elements, shared by copies until they change.
  struct ShadingStencil;
  mutable std::shared_ptr<const ShadingStencil> shading_stencil;

  // Per element (empty: all 1): what its surface's textures multiply ρ and E by there, their
  // area-weighted mean over the element in linear RGB (radiosity/meshing/element_textures.h). Kept
  // apart from the surface values so that editing a surface's ρ or E keeps its texture.
  std::vector<glm::vec3> element_albedo_scale;
  std::vector<glm::vec3> element_emission_scale;

  // `e` is one of `elements` (its index is &e − elements.data()).
  glm::vec3 reflectance(const Element& e) const {
    glm::vec3 rho = surface_reflectance[e.surface];
    if (!element_albedo_scale.empty())
      rho = glm::min(rho * element_albedo_scale[index_of(e)], glm::vec3(kMaxReflectance));
    // ρ + τ stays below 1 where a texture or an edit would push it over.
    if (!surface_transmittance.empty())
      rho = glm::min(rho, glm::vec3(kMaxReflectance) - surface_transmittance[e.surface]);
    return rho;
  }
  // The element on the other side of a translucent surface, or −1.
  std::int64_t twin_of(const Element& e) const {
    const Patch& p = patches[e.patch];
    if (p.twin < 0) return -1;
    const Patch& q = patches[p.twin];
    assert(q.element_count == p.element_count);
    return static_cast<std::int64_t>(q.first_element) +
           (static_cast<std::int64_t>(index_of(e)) - p.first_element);
  }
  // τ: what of the light arriving on this element goes on to its twin's side (0 where the
  // twin lies under other geometry: that light is absorbed).
  glm::vec3 transmittance(const Element& e) const {
    if (surface_transmittance.empty() || patches[e.patch].twin < 0) return glm::vec3(0.0f);
    if (elements[static_cast<std::size_t>(twin_of(e))].covered) return glm::vec3(0.0f);
    return surface_transmittance[e.surface];
  }
  bool translucent() const { return !surface_transmittance.empty(); }
  glm::vec3 emission(const Element& e) const {
    const glm::vec3 emitted = surface_emission[e.surface];
    if (element_emission_scale.empty()) return emitted;
    return emitted * element_emission_scale[index_of(e)];
  }
  std::size_t index_of(const Element& e) const {
    const auto i = static_cast<std::size_t>(&e - elements.data());
    assert(i < elements.size());
    return i;
  }
};

// Fills in an element's area, normal and centre from its vertices. A grouped element's
// centre is the centroid of its triangle nearest the area-weighted centroid, so that it lies
// on the surface (a curved group's mean point would lie inside the object).
void compute_element_geometry(const RadiosityMesh& mesh, Element* element);

// Calls fn(std::span<const std::uint32_t> vertices) once for the element's polygon, or once
// per triangle of a grouped element: the way to walk any element's geometry.
template <class Fn>
void for_each_polygon(const RadiosityMesh& mesh, const Element& e, Fn&& fn) {
  if (!e.is_grouped()) {
    fn(std::span<const std::uint32_t>(e.vertices.data(), static_cast<std::size_t>(e.vertex_count)));
    return;
  }
  for (std::uint32_t t = e.first_triangle; t < e.first_triangle + e.triangle_count; ++t) {
    const glm::uvec3& tri = mesh.grouped_triangles[t];
    const std::array<std::uint32_t, 3> v{tri.x, tri.y, tri.z};
    fn(std::span<const std::uint32_t>(v.data(), 3));
  }
}

struct MeshingParams {
  float patch_size = 0.0f;  // longest patch edge in scene units; 0: a fifth of the bounds' radius
  int elements_per_patch = 2;  // k: each patch is split into k × k elements
};

// The patch size that MeshingParams{0} picks for this scene.
float default_patch_size(const Scene& scene);

// How many elements build_radiosity_mesh would make, computed without making them (and
// without overflowing for absurd patch sizes), so callers can refuse first.
double estimate_element_count(const Scene& scene, const MeshingParams& params);

// Meshes every surface. Planar convex quads (two triangles sharing an edge, as exporters write
// quads) stay quads; other triangles are split on a barycentric grid. Vertices are shared
// within a surface except across creases sharper than 30°.
RadiosityMesh build_radiosity_mesh(const Scene& scene, const MeshingParams& params);

// Calls fn(std::span<const glm::dvec3> corners, glm::dvec3 normal) for each of the element's
// polygons (its own, or a grouped element's triangles), in double for the exact formulas.
template <class Fn>
void for_each_exact_polygon(const RadiosityMesh& mesh, const Element& e, Fn&& fn) {
  for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
    glm::dvec3 corners[4];
    for (std::size_t c = 0; c < v.size(); ++c) corners[c] = glm::dvec3(mesh.positions[v[c]]);
    glm::dvec3 normal(e.normal);
    if (e.is_grouped()) {
      const glm::dvec3 cross = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
      const double length = glm::length(cross);
      if (!(length > 0.0)) return;  // no area: contributes nothing
      normal = cross / length;
    }
    fn(std::span<const glm::dvec3>(corners, v.size()), normal);
  });
}

// The point at (u, v) ∈ [0,1)² on the element, uniform in area: bilinear on a quad, folded
// barycentric on a triangle; a grouped element picks its triangle by area with u first.
glm::vec3 point_on_element(const RadiosityMesh& mesh, const Element& e, float u, float v);

// Calls fn(vertex, area, normal, centre) for each corner of the element's polygons, with the
// polygon it is a corner of: the element itself, or a grouped element's triangle. Vertex
// averages weight by these so that a vertex gets what its own polygons around it see.
template <class Fn>
void for_each_corner(const RadiosityMesh& mesh, const Element& e, Fn&& fn) {
  if (!e.is_grouped()) {
    for (int v = 0; v < e.vertex_count; ++v) fn(e.vertices[v], e.area, e.normal, e.center);
    return;
  }
  const auto& p = mesh.positions;
  for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
    const glm::vec3 cross = glm::cross(p[v[1]] - p[v[0]], p[v[2]] - p[v[0]]);
    const float length = glm::length(cross);
    const glm::vec3 normal = length > 0.0f ? cross / length : e.normal;
    const glm::vec3 centre = (p[v[0]] + p[v[1]] + p[v[2]]) / 3.0f;
    for (std::uint32_t k : v) fn(k, 0.5f * length, normal, centre);
  });
}

}  // namespace radlab
