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

void smooth_grouped_vertices(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_values,
                             std::vector<glm::vec3>* vertex_values) {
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
  if (!(reach > 0.0f) || !std::isfinite(reach)) return;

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
    glm::dvec3 sum(0.0);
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
            sum += w * element_values[j];
            weight += w;
          }
        }
      }
    }
    if (weight > 0.0) (*vertex_values)[k] = glm::vec3(sum / weight);
  }
}

}  // namespace radlab
