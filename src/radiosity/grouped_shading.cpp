#include "radiosity/grouped_shading.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace radlab {
namespace {

constexpr float kKernelRadius = 2.0f;  // in units of an element's √A

struct CellKey {
  int surface;
  glm::ivec3 cell;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  std::size_t operator()(const CellKey& k) const {
    const auto h = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)); };
    return static_cast<std::size_t>(h(k.cell.x) * 0x9E3779B97F4A7C15ull ^
                                    h(k.cell.y) * 0xC2B2AE3D27D4EB4Full ^ h(k.cell.z) ^
                                    h(k.surface) * 0x165667B19E3779F9ull);
  }
};

}  // namespace

// The blend weights, which depend on the geometry only: built once, applied every frame.
struct RadiosityMesh::ShadingStencil {
  std::uint64_t key = 0;
  std::vector<std::uint32_t> vertex;  // the vertices to blend
  std::vector<std::uint32_t> first;   // their terms: [first[i], first[i + 1])
  std::vector<std::uint32_t> element;
  std::vector<float> weight;  // normalised: a vertex's weights sum to 1
};

namespace {

// What the stencil depends on; a copy edited since (adaptive meshing, covered elements) differs.
std::uint64_t geometry_key(const RadiosityMesh& mesh) {
  std::uint64_t covered = 0;
  for (const Element& e : mesh.elements) covered += e.covered ? 1 : 0;
  return (static_cast<std::uint64_t>(mesh.elements.size()) * 0x9E3779B97F4A7C15ull) ^
         (static_cast<std::uint64_t>(mesh.positions.size()) * 0xC2B2AE3D27D4EB4Full) ^
         (covered * 0x165667B19E3779F9ull) ^ mesh.grouped_triangles.size();
}

std::shared_ptr<const RadiosityMesh::ShadingStencil> build_stencil(const RadiosityMesh& mesh,
                                                                   std::uint64_t key) {
  auto stencil = std::make_shared<RadiosityMesh::ShadingStencil>();
  stencil->key = key;
  stencil->first.push_back(0);
  // Step 1: the vertices to smooth, with their normals and surfaces, and the largest kernel.
  const std::size_t n = mesh.positions.size();
  std::vector<glm::vec3> normal(n, glm::vec3(0.0f));
  std::vector<int> surface(n, -1);
  std::vector<bool> smooth(n, false);
  float reach = 0.0f;
  for (const Element& e : mesh.elements) {
    if (e.covered) continue;
    reach = std::max(reach, kKernelRadius * std::sqrt(e.area));
    for_each_corner(mesh, e, [&](std::uint32_t k, float area, glm::vec3 nk, glm::vec3) {
      normal[k] += area * nk;
      surface[k] = e.surface;
      smooth[k] = smooth[k] || e.is_grouped();
    });
  }
  if (!(reach > 0.0f) || !std::isfinite(reach)) return stencil;

  // Step 2: the uncovered elements' centres in a grid of cells as wide as the largest kernel.
  std::unordered_map<CellKey, std::vector<std::uint32_t>, CellHash> cells;
  auto cell_of = [&](const glm::vec3& p) {
    return glm::ivec3(glm::clamp(glm::floor(p / reach), glm::vec3(-1e9f), glm::vec3(1e9f)));
  };
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (e.covered || !(e.area > 0.0f)) continue;
    cells[{e.surface, cell_of(e.center)}].push_back(static_cast<std::uint32_t>(i));
  }

  // Step 3: each such vertex blends the elements whose kernel covers it.
  for (std::size_t k = 0; k < n; ++k) {
    if (!smooth[k]) continue;
    const glm::vec3 x = mesh.positions[k];
    const float len = glm::length(normal[k]);
    const glm::vec3 nk = len > 0.0f ? normal[k] / len : glm::vec3(0.0f);
    const glm::ivec3 c = cell_of(x);
    const std::size_t start = stencil->element.size();
    double weight = 0.0;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({surface[k], c + glm::ivec3(dx, dy, dz)});
          if (it == cells.end()) continue;
          for (std::uint32_t j : it->second) {
            const Element& e = mesh.elements[j];
            const float radius = kKernelRadius * std::sqrt(e.area);
            const float t = 1.0f - glm::length(e.center - x) / radius;
            const float facing = glm::dot(e.normal, nk);
            if (t <= 0.0f || facing <= 0.0f) continue;
            const double w = static_cast<double>(e.area) * t * t * facing;
            stencil->element.push_back(j);
            stencil->weight.push_back(static_cast<float>(w));
            weight += w;
          }
        }
      }
    }
    if (!(weight > 0.0)) {  // no kernel reaches it: it keeps the plain average
      stencil->element.resize(start);
      stencil->weight.resize(start);
      continue;
    }
    for (std::size_t t = start; t < stencil->weight.size(); ++t)
      stencil->weight[t] = static_cast<float>(stencil->weight[t] / weight);
    stencil->vertex.push_back(static_cast<std::uint32_t>(k));
    stencil->first.push_back(static_cast<std::uint32_t>(stencil->element.size()));
  }
  return stencil;
}

}  // namespace

void smooth_grouped_vertices(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_values,
                             std::vector<glm::vec3>* vertex_values) {
  const std::uint64_t key = geometry_key(mesh);
  if (!mesh.shading_stencil || mesh.shading_stencil->key != key)
    mesh.shading_stencil = build_stencil(mesh, key);
  const RadiosityMesh::ShadingStencil& s = *mesh.shading_stencil;
  for (std::size_t i = 0; i < s.vertex.size(); ++i) {
    glm::dvec3 sum(0.0);
    for (std::uint32_t t = s.first[i]; t < s.first[i + 1]; ++t)
      sum += static_cast<double>(s.weight[t]) * element_values[s.element[t]];
    (*vertex_values)[s.vertex[i]] = glm::vec3(sum);
  }
}

}  // namespace radlab
