#include "radiosity/gather_filter.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <unordered_map>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace radlab {
namespace {

std::uint64_t cell_key(int surface, const glm::ivec3& c) {
  const auto h = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)); };
  return h(c.x) * 0x9E3779B97F4A7C15ull ^ h(c.y) * 0xC2B2AE3D27D4EB4Full ^ h(c.z) ^
         h(surface) * 0x165667B19E3779F9ull;
}

// Union-find over the mesh positions.
std::uint32_t root_of(std::vector<std::uint32_t>& parent, std::uint32_t k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

}  // namespace

void filter_gathered_indirect(const RadiosityMesh& mesh, const std::vector<std::uint32_t>& vertices,
                              const std::vector<glm::vec3>& guide, std::vector<glm::vec3>* gathered,
                              const GatherFilterParams& params) {
  // Step 1: each vertex's normal, surface and radius from its uncovered elements.
  const std::size_t n = mesh.positions.size();
  std::vector<glm::vec3> normal(n, glm::vec3(0.0f));
  std::vector<float> area(n, 0.0f), count(n, 0.0f);
  std::vector<int> surface(n, -1);
  for (const Element& e : mesh.elements) {
    if (e.covered) continue;
    for_each_corner(mesh, e, [&](std::uint32_t k, float a, glm::vec3 nk, glm::vec3) {
      normal[k] += a * nk;
      surface[k] = e.surface;
    });
    // The element's own area, once per vertex it touches, for the radius; a grouped element's
    // triangle's own, which is what spaces a model's vertices. With the group's, a vertex of the
    // teapot searched a radius three elements wide among vertices a few millimetres apart: its
    // body's shading was blurred over them (render --time-limit 0.75 2.08 -> 1.83-1.88 %), and
    // a furnished room of 350 000 triangles spent 3.4 s filtering under --time-limit 4 (6.7 s
    // in all; now 0.3 s, 3.5 s).
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      float a = e.area;
      if (e.is_grouped()) {
        a = 0.5f * glm::length(glm::cross(mesh.positions[v[1]] - mesh.positions[v[0]],
                                          mesh.positions[v[2]] - mesh.positions[v[0]]));
      }
      for (std::uint32_t k : v) {
        area[k] += a;
        count[k] += 1.0f;
      }
    });
  }
  // Each vertex's region: the vertices its uncovered elements join. A partition's contact
  // lines, cut into the ceiling and walls it meets (radiosity/meshing/contact_cuts.h), leave
  // covered elements under it, and the rooms on its two sides are two regions: one's
  // residuals, drawn across, had turned the dark room's vertices along the contact black.
  std::vector<std::uint32_t> region(n);
  for (std::uint32_t k = 0; k < n; ++k) region[k] = k;
  for (const Element& e : mesh.elements) {
    if (e.covered) continue;
    for_each_polygon(mesh, e, [&](std::span<const std::uint32_t> v) {
      for (std::size_t c = 1; c < v.size(); ++c)
        region[root_of(region, v[c])] = root_of(region, v[0]);
    });
  }
  for (std::uint32_t k = 0; k < n; ++k) region[k] = root_of(region, k);
  std::vector<float> radius(n, 0.0f);
  int surfaces = 0;
  for (std::uint32_t k : vertices) {
    const float len = glm::length(normal[k]);
    normal[k] = len > 0.0f ? normal[k] / len : glm::vec3(0.0f);
    radius[k] = count[k] > 0.0f ? params.radius_in_elements * std::sqrt(area[k] / count[k]) : 0.0f;
    if (!std::isfinite(radius[k])) radius[k] = 0.0f;
    surfaces = std::max(surfaces, surface[k] + 1);
  }
  // Cells as wide as the median radius of the vertex's surface: a model's dense vertices
  // must not share a few cells sized for the walls' large elements, nor the walls' vertices
  // search thousands of cells sized for the model's (the teapot box's walls searched up to
  // 17³, a tenth of its whole render under --time-limit 0.35). A vertex with a larger radius
  // than its surface's median searches more cells.
  std::vector<std::vector<float>> radii(static_cast<std::size_t>(surfaces));
  for (std::uint32_t k : vertices)
    if (surface[k] >= 0 && radius[k] > 0.0f) radii[surface[k]].push_back(radius[k]);
  std::vector<float> reach(radii.size(), 0.0f);
  bool any = false;
  for (std::size_t s = 0; s < radii.size(); ++s) {
    std::vector<float>& r = radii[s];
    if (r.empty()) continue;
    std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
    reach[s] = r[r.size() / 2];
    any = true;
  }
  if (!any) return;

  // Step 2: the residuals in a grid of cells.
  std::vector<glm::vec3> residual(n, glm::vec3(0.0f));
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  auto cell_of = [&](const glm::vec3& p, int s) {
    return glm::ivec3(glm::clamp(glm::floor(p / reach[s]), glm::vec3(-1e9f), glm::vec3(1e9f)));
  };
  for (std::uint32_t k : vertices) {
    if (surface[k] < 0 || !(reach[surface[k]] > 0.0f)) continue;
    residual[k] = (*gathered)[k] - guide[k];
    cells[cell_key(surface[k], cell_of(mesh.positions[k], surface[k]))].push_back(k);
  }

  // Step 3: each vertex takes the weighted mean residual of its neighbourhood; the vertices
  // apart, on the thread pool (the teapot box's 3 700 vertices: 28 ms on one thread, what its
  // gather's rays took under render --time-limit 0.25).
  std::vector<glm::vec3> out(vertices.size());
  // The bilateral part (GatherFilterParams::noise): 1 without it, and for the vertex itself.
  const std::vector<float>* noise =
      params.noise && params.noise->size() == n && params.range_sigmas > 0.0f ? params.noise
                                                                              : nullptr;
  const float two_kappa2 = 2.0f * params.range_sigmas * params.range_sigmas;
  auto range_weight = [&](std::uint32_t k, std::uint32_t j) {
    if (!noise || j == k) return 1.0f;
    const glm::vec3 d = residual[j] - residual[k];
    const float differ = glm::dot(d, d) / 3.0f;
    const float sigma2 = (*noise)[j] * (*noise)[j] + (*noise)[k] * (*noise)[k];
    // Two noiseless values (every ray of both brought the same light) that differ: structure.
    if (!(sigma2 > 0.0f)) return differ > 0.0f ? 0.0f : 1.0f;
    return std::exp(-differ / (two_kappa2 * sigma2));
  };
  auto filter_one = [&](std::size_t v) {
    const std::uint32_t k = vertices[v];
    out[v] = (*gathered)[k];
    if (surface[k] < 0 || !(radius[k] > 0.0f) || !(reach[surface[k]] > 0.0f)) return;
    const glm::vec3 x = mesh.positions[k];
    const glm::ivec3 c = cell_of(x, surface[k]);
    const int m = std::min(8, static_cast<int>(std::ceil(radius[k] / reach[surface[k]])));
    glm::vec3 sum(0.0f);
    float weight = 0.0f;
    for (int dx = -m; dx <= m; ++dx) {
      for (int dy = -m; dy <= m; ++dy) {
        for (int dz = -m; dz <= m; ++dz) {
          const auto it = cells.find(cell_key(surface[k], c + glm::ivec3(dx, dy, dz)));
          if (it == cells.end()) continue;
          for (std::uint32_t j : it->second) {
            if (region[j] != region[k] || glm::dot(normal[j], normal[k]) < params.min_facing)
              continue;
            const float t = 1.0f - glm::length(mesh.positions[j] - x) / radius[k];
            if (t <= 0.0f) continue;
            const float w = t * t * range_weight(k, j);
            sum += w * residual[j];
            weight += w;
          }
        }
      }
    }
    // Never below zero: the guide and the residuals are radiances of light that arrived.
    if (weight > 0.0f) out[v] = glm::max(guide[k] + sum / weight, glm::vec3(0.0f));
  };
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, vertices.size(), 64), [&](const auto& r) {
    for (std::size_t v = r.begin(); v != r.end(); ++v) filter_one(v);
  });
  for (std::size_t v = 0; v < vertices.size(); ++v) (*gathered)[vertices[v]] = out[v];
}

}  // namespace radlab
