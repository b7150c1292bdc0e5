#include "scene/csg/csg_tessellation.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <tuple>
#include <unordered_map>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace radlab {
namespace {

// The grid the inside test is sampled on, in the solid's frame.
struct Grid {
  glm::vec3 origin{0.0f};
  float cell = 0.0f;
  glm::ivec3 points{0};  // grid points along each axis

  glm::vec3 position(int i, int j, int k) const {
    return origin +
           cell * glm::vec3(static_cast<float>(i), static_cast<float>(j), static_cast<float>(k));
  }
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * points.y + j) * points.x + i;
  }
};

// The six tetrahedra of a cube (Kuhn's decomposition: each walks from corner 0 to corner 7 one
// axis at a time; corner bit 0 is +x, bit 1 +y, bit 2 +z). Every cube splits its faces along the
// same diagonals, so neighbouring cubes' tetrahedra meet face to face and the surface is closed.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra = {
    {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7}, {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}}};

struct Tessellator {
  const CsgSolid& solid;
  Grid grid;
  std::vector<char> inside;                                           // per grid point
  std::unordered_map<std::uint64_t, std::uint32_t> crossing_of_edge;  // grid edge -> crossing
  std::vector<glm::vec3> crossings;                     // points on the surface, solid's frame
  std::vector<std::array<std::uint32_t, 3>> triangles;  // crossings, outward winding
  std::size_t max_triangles = std::numeric_limits<std::size_t>::max();
  bool over_limit = false;

  // Where the surface crosses the edge from an inside point to an outside one: bisection
  // down to a millionth of a cell.
  std::uint32_t crossing(std::size_t a, std::size_t b, const glm::vec3& in, const glm::vec3& out) {
    const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
    const auto found = crossing_of_edge.find(key);
    if (found != crossing_of_edge.end()) return found->second;
    glm::vec3 lo = in, hi = out;
    for (int i = 0; i < 20; ++i) {
      const glm::vec3 mid = 0.5f * (lo + hi);
      (csg_contains(solid, mid) ? lo : hi) = mid;
    }
    const auto id = static_cast<std::uint32_t>(crossings.size());
    crossings.push_back(0.5f * (lo + hi));
    crossing_of_edge.emplace(key, id);
    return id;
  }

  void add_triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c, const glm::vec3& outward) {
    if (a == b || b == c || a == c) return;
    const glm::vec3 n = glm::cross(crossings[b] - crossings[a], crossings[c] - crossings[a]);
    if (!(glm::dot(n, n) > 1e-14f * grid.cell * grid.cell * grid.cell * grid.cell)) return;
    if (glm::dot(n, outward) < 0.0f) std::swap(b, c);
    triangles.push_back({a, b, c});
  }

  void tetrahedron(const std::array<std::size_t, 4>& id, const std::array<glm::vec3, 4>& p) {
    int in_count = 0;
    for (int v = 0; v < 4; ++v) in_count += inside[id[v]];
    if (in_count == 0 || in_count == 4) return;
    std::array<int, 4> ins{}, outs{};
    int ni = 0, no = 0;
    for (int v = 0; v < 4; ++v) (inside[id[v]] ? ins[ni++] : outs[no++]) = v;
    const auto x = [&](int i, int o) { return crossing(id[i], id[o], p[i], p[o]); };
    const glm::vec3 outward = p[outs[0]] - p[ins[0]];
    if (ni == 1) {
      add_triangle(x(ins[0], outs[0]), x(ins[0], outs[1]), x(ins[0], outs[2]), outward);
    } else if (ni == 3) {
      add_triangle(x(ins[0], outs[0]), x(ins[1], outs[0]), x(ins[2], outs[0]), outward);
    } else {
      // Two in, two out: a quad through the four crossing edges, in order around it.
      const std::uint32_t q0 = x(ins[0], outs[0]), q1 = x(ins[0], outs[1]);
      const std::uint32_t q2 = x(ins[1], outs[1]), q3 = x(ins[1], outs[0]);
      add_triangle(q0, q1, q2, outward);
      add_triangle(q0, q2, q3, outward);
    }
  }

  void run() {
    for (int k = 0; k < grid.points.z; ++k)
      for (int j = 0; j < grid.points.y; ++j)
        for (int i = 0; i < grid.points.x; ++i)
          inside[grid.index(i, j, k)] = csg_contains(solid, grid.position(i, j, k)) ? 1 : 0;
    for (int k = 0; k + 1 < grid.points.z; ++k) {
      for (int j = 0; j + 1 < grid.points.y; ++j) {
        for (int i = 0; i + 1 < grid.points.x; ++i) {
          if (triangles.size() > max_triangles) {
            over_limit = true;
            return;
          }
          std::array<std::size_t, 8> id;
          std::array<glm::vec3, 8> pos;
          int in_count = 0;
          for (int c = 0; c < 8; ++c) {
            const int ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + ((c >> 2) & 1);
            id[c] = grid.index(ci, cj, ck);
            pos[c] = grid.position(ci, cj, ck);
            in_count += inside[id[c]];
          }
          if (in_count == 0 || in_count == 8) continue;
          for (const auto& t : kTetrahedra) {
            tetrahedron({id[t[0]], id[t[1]], id[t[2]], id[t[3]]},
                        {pos[t[0]], pos[t[1]], pos[t[2]], pos[t[3]]});
          }
        }
      }
    }
  }
};

// The primitive whose surface the point lies on: the nearest surface among them.
int owning_primitive(const CsgSolid& solid, const glm::vec3& point) {
  int best = 0;
  float nearest = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < solid.primitives.size(); ++i) {
    const float d = primitive_surface_distance(solid.primitives[i], point);
    if (d < nearest) nearest = d, best = static_cast<int>(i);
  }
  return best;
}

}  // namespace

CsgTessellation tessellate_csg(const CsgSolid& solid, std::size_t max_triangles) {
  CsgTessellation out;
  out.primitive_surface.assign(solid.primitives.size(), -1);
  if (solid.nodes.empty()) return out;
  const Bounds b = csg_bounds(solid);
  const glm::vec3 extent = b.max - b.min;
  if (!(extent.x > 0.0f && extent.y > 0.0f && extent.z > 0.0f)) return out;

  // Step 1: a grid a cell larger than the bounds all round, its origin off by an odd fraction
  // of a cell so that axis-aligned faces never sit exactly on grid points.
  Tessellator t{solid};
  t.max_triangles = max_triangles;
  t.grid.cell =
      std::max(extent.x, std::max(extent.y, extent.z)) / static_cast<float>(solid.resolution);
  // Bounds too small for a float cell (1e-43 across) have no grid.
  if (!(t.grid.cell > 0.0f) ||
      !std::isfinite(std::max({extent.x, extent.y, extent.z}) / t.grid.cell))
    return out;
  t.grid.origin = b.min - 1.0f * t.grid.cell - 0.3137f * t.grid.cell;
  for (int a = 0; a < 3; ++a)
    t.grid.points[a] = static_cast<int>(std::ceil(extent[a] / t.grid.cell)) + 4;
  t.inside.assign(static_cast<std::size_t>(t.grid.points.x) * t.grid.points.y * t.grid.points.z, 0);
  out.cell_size = t.grid.cell;

  // Step 2: the crossings and triangles.
  t.run();
  if (t.over_limit) {
    out.over_limit = true;
    return out;
  }

  // Step 3: each triangle to its primitive's material; vertices shared within a primitive's
  // smooth face only, with the primitive's exact normal (times its sign: a subtracted sphere's
  // dimple faces inwards).
  const glm::mat3 linear(solid.to_world);
  const bool mirrored = glm::determinant(linear) < 0.0f;
  std::map<int, int> surface_of_material;
  std::vector<std::map<std::tuple<std::uint32_t, int, int>, std::uint32_t>> vertex_of(0);
  for (const auto& tri : t.triangles) {
    const glm::vec3 centroid =
        (t.crossings[tri[0]] + t.crossings[tri[1]] + t.crossings[tri[2]]) / 3.0f;
    const int prim = owning_primitive(solid, centroid);
    const CsgPrimitive& p = solid.primitives[prim];
    const int face = primitive_face(p, centroid);
    auto [it, added] =
        surface_of_material.emplace(p.material, static_cast<int>(out.surfaces.size()));
    if (added) {
      out.surfaces.emplace_back();
      out.surfaces.back().material = p.material;
      vertex_of.emplace_back();
    }
    const int s = it->second;
    out.primitive_surface[prim] = s;
    Surface& surface = out.surfaces[s];
    glm::uvec3 indices;
    for (int v = 0; v < 3; ++v) {
      const auto key = std::make_tuple(tri[v], prim, face);
      auto [vit, fresh] =
          vertex_of[s].emplace(key, static_cast<std::uint32_t>(surface.positions.size()));
      if (fresh) {
        const glm::vec3 local = t.crossings[tri[v]];
        surface.positions.push_back(glm::vec3(solid.to_world * glm::vec4(local, 1.0f)));
        const glm::vec3 n = p.sign * primitive_normal(p, local);
        surface.normals.push_back(glm::normalize(solid.normal_to_world * n));
      }
      indices[v] = vit->second;
    }
    if (mirrored) std::swap(indices.y, indices.z);
    surface.triangles.push_back(indices);
  }
  // Primitives with no triangle of their own (a sliver under a cell) are shown by the
  // surface of their material if there is one.
  for (std::size_t i = 0; i < solid.primitives.size(); ++i) {
    if (out.primitive_surface[i] >= 0) continue;
    const auto it = surface_of_material.find(solid.primitives[i].material);
    if (it != surface_of_material.end()) out.primitive_surface[i] = it->second;
  }
  return out;
}

CsgAdded add_csg_solid(Scene* scene, CsgSolid solid, std::size_t max_triangles) {
  CsgTessellation t = tessellate_csg(solid, max_triangles);
  if (t.over_limit) return CsgAdded::over_limit;
  if (t.surfaces.empty()) return CsgAdded::empty;
  const int solid_index = static_cast<int>(scene->csg_solids.size());
  const int first = static_cast<int>(scene->surfaces.size());
  for (Surface& s : t.surfaces) {
    s.name =
        t.surfaces.size() == 1 ? solid.name : solid.name + "/" + scene->materials[s.material].name;
    s.csg_solid = solid_index;
    scene->surfaces.push_back(std::move(s));
  }
  solid.primitive_surface.resize(t.primitive_surface.size());
  for (std::size_t i = 0; i < t.primitive_surface.size(); ++i)
    solid.primitive_surface[i] =
        t.primitive_surface[i] < 0 ? first : first + t.primitive_surface[i];
  // A cell in world units: the longest a cell's edge becomes under the transform.
  const glm::mat3 linear(solid.to_world);
  const float stretch =
      std::max(glm::length(linear[0]), std::max(glm::length(linear[1]), glm::length(linear[2])));
  solid.cell_size = t.cell_size * stretch;
  scene->csg_solids.push_back(std::move(solid));
  return CsgAdded::added;
}

}  // namespace radlab
