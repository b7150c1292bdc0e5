#pragma once

#include <array>
#include <cstdint>
#include <vector>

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
};

struct Element {
  int patch = 0;
  int surface = 0;
  std::array<std::uint32_t, 4> vertices{};  // counter-clockwise; 3 used for triangles
  int vertex_count = 4;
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
  std::vector<glm::vec3> positions;  // shared vertices
  std::vector<Patch> patches;
  std::vector<Element> elements;
  // Per scene surface: diffuse reflectance ρ and emitted exitance E = π × glTF radiance.
  std::vector<glm::vec3> surface_reflectance;
  std::vector<glm::vec3> surface_emission;
  // The scene's point and spot lights (directional lights do not take part in radiosity).
  std::vector<Light> lights;

  glm::vec3 reflectance(const Element& e) const { return surface_reflectance[e.surface]; }
  glm::vec3 emission(const Element& e) const { return surface_emission[e.surface]; }
};

// Fills in an element's area, normal and centre from its vertices.
void compute_element_geometry(const RadiosityMesh& mesh, Element* element);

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

}  // namespace radlab
