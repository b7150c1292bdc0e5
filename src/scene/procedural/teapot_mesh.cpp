// The Newell teapot from its 32 bicubic Bézier patches: tessellated, welded, placed.

#include "scene/procedural/teapot_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>

#include "scene/procedural/teapot_patches.h"

namespace radlab {
namespace {

// ---------------------------------------------------------------------------------------------
// Triangles with area, by the loader's test (gltf_loader.cpp) with a hundredfold margin, so
// that whatever is generated survives a round trip through a file.

bool has_area(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
  const glm::dvec3 e1 = b - a, e2 = c - a;
  const double scale = std::max(glm::dot(e1, e1), glm::dot(e2, e2));
  const glm::dvec3 n = glm::cross(e1, e2);
  return scale > 0.0 && glm::dot(n, n) > 1e-12 * scale * scale;
}

// ---------------------------------------------------------------------------------------------
// The teapot.

double bernstein(int i, double t) {
  const double s = 1.0 - t;
  switch (i) {
    case 0:
      return s * s * s;
    case 1:
      return 3.0 * t * s * s;
    case 2:
      return 3.0 * t * t * s;
    default:
      return t * t * t;
  }
}

double bernstein_derivative(int i, double t) {
  const double s = 1.0 - t;
  switch (i) {
    case 0:
      return -3.0 * s * s;
    case 1:
      return 3.0 * s * s - 6.0 * t * s;
    case 2:
      return 6.0 * t * s - 3.0 * t * t;
    default:
      return 3.0 * t * t;
  }
}

struct PatchPoint {
  glm::dvec3 position, du, dv;  // du along a row (the column index), dv down the rows
};

PatchPoint evaluate_patch(int patch, double u, double v) {
  PatchPoint out{glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0)};
  for (int i = 0; i < 4; ++i) {
    const double bv = bernstein(i, v), dbv = bernstein_derivative(i, v);
    for (int j = 0; j < 4; ++j) {
      const float* c = kTeapotVertices[kTeapotPatches[patch][4 * i + j]];
      const glm::dvec3 p(c[0], c[1], c[2]);
      const double bu = bernstein(j, u), dbu = bernstein_derivative(j, u);
      out.position += bu * bv * p;
      out.du += dbu * bv * p;
      out.dv += bu * dbv * p;
    }
  }
  return out;
}

// The outward unit normal at (u, v). Where the patch collapses to a pole (the knob's top, the
// bottom's centre) the derivatives vanish or align, and the normal is taken a little inside the
// patch instead, which is where the tangent plane's limit is.
glm::dvec3 patch_normal(int patch, double u, double v) {
  constexpr double kNudge = 1e-3;
  for (int attempt = 0; attempt < 3; ++attempt) {
    double uu = u, vv = v;
    if (attempt >= 1) vv += v < 0.5 ? kNudge : -kNudge;
    if (attempt >= 2) uu += u < 0.5 ? kNudge : -kNudge;
    const PatchPoint p = evaluate_patch(patch, uu, vv);
    const glm::dvec3 n = glm::cross(p.du, p.dv);
    // Relative to the derivatives' size together: at a pole one of them is rounding noise.
    const double size = glm::dot(p.du, p.du) + glm::dot(p.dv, p.dv);
    if (size > 0.0 && glm::dot(n, n) > 1e-12 * size * size) return glm::normalize(n);
  }
  return glm::dvec3(0.0, 0.0, 1.0);  // not reached with the teapot's patches
}

// Merges vertices closer than `tolerance` whose normals agree (less than 90 degrees apart),
// summing their normals. Deterministic: the result depends only on the order of insertion.
class VertexWelder {
 public:
  explicit VertexWelder(double tolerance) : tolerance_(tolerance), cell_(4.0 * tolerance) {}

  unsigned add(const glm::dvec3& p, const glm::dvec3& n) {
    const glm::ivec3 c(static_cast<int>(std::floor(p.x / cell_)),
                       static_cast<int>(std::floor(p.y / cell_)),
                       static_cast<int>(std::floor(p.z / cell_)));
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (unsigned index : it->second) {
            if (glm::distance(positions_[index], p) <= tolerance_ &&
                glm::dot(first_normals_[index], n) > 0.0) {
              normal_sums_[index] += n;
              return index;
            }
          }
        }
      }
    }
    const auto index = static_cast<unsigned>(positions_.size());
    positions_.push_back(p);
    first_normals_.push_back(n);
    normal_sums_.push_back(n);
    cells_[key(c)].push_back(index);
    return index;
  }

  const std::vector<glm::dvec3>& positions() const { return positions_; }
  glm::dvec3 normal(unsigned index) const { return glm::normalize(normal_sums_[index]); }

 private:
  static std::uint64_t key(glm::ivec3 c) {
    constexpr std::int64_t kOffset = 1 << 20;  // cells of +-1M: coordinates within +-40 here
    const auto part = [](int v) { return static_cast<std::uint64_t>(v + kOffset) & 0x1FFFFF; };
    return part(c.x) << 42 | part(c.y) << 21 | part(c.z);
  }

  double tolerance_, cell_;
  std::vector<glm::dvec3> positions_, first_normals_, normal_sums_;
  std::unordered_map<std::uint64_t, std::vector<unsigned>> cells_;
};

}  // namespace

constexpr double kTeapotHeight = 3.15;  // the knob's top, in the data's units

TeapotMesh tessellate_teapot(int n) {
  n = std::max(n, 2);  // at 1, the spout's tip patches are flat: their corners are collinear
  VertexWelder welder(1e-5 * kTeapotHeight);
  std::vector<glm::uvec3> triangles;
  triangles.reserve(static_cast<std::size_t>(kTeapotPatchCount) * 2 * n * n);
  std::vector<unsigned> grid(static_cast<std::size_t>(n + 1) * (n + 1));
  const auto y_up = [](const glm::dvec3& v) { return glm::dvec3(v.x, v.z, -v.y); };
  for (int patch = 0; patch < kTeapotPatchCount; ++patch) {
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const double u = static_cast<double>(j) / n, v = static_cast<double>(i) / n;
        const glm::dvec3 p = evaluate_patch(patch, u, v).position;
        grid[static_cast<std::size_t>(i) * (n + 1) + j] =
            welder.add(y_up(p), y_up(patch_normal(patch, u, v)));
      }
    }
    const auto& pos = welder.positions();
    const auto try_add = [&](unsigned a, unsigned b, unsigned c) {
      if (a == b || b == c || a == c || !has_area(pos[a], pos[b], pos[c])) return;
      triangles.emplace_back(a, b, c);
    };
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        const unsigned a = grid[static_cast<std::size_t>(i) * (n + 1) + j];
        const unsigned b = grid[static_cast<std::size_t>(i) * (n + 1) + j + 1];
        const unsigned c = grid[static_cast<std::size_t>(i + 1) * (n + 1) + j + 1];
        const unsigned d = grid[static_cast<std::size_t>(i + 1) * (n + 1) + j];
        // Counter-clockwise about du x dv, the outward normal.
        try_add(a, b, c);
        try_add(a, c, d);
      }
    }
  }
  TeapotMesh mesh;
  mesh.positions = welder.positions();
  mesh.normals.resize(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
    mesh.normals[i] = welder.normal(static_cast<unsigned>(i));
  }
  mesh.triangles = std::move(triangles);
  return mesh;
}

Surface place_teapot(const TeapotMesh& mesh, std::string name, int material,
                     const TeapotPlacement& placement) {
  Surface s;
  s.name = std::move(name);
  s.material = material;
  const double scale = placement.height / kTeapotHeight;
  const double c = std::cos(placement.yaw), sn = std::sin(placement.yaw);
  const auto turn = [&](const glm::dvec3& v) {
    return glm::dvec3(c * v.x + sn * v.z, v.y, -sn * v.x + c * v.z);
  };
  const glm::dvec3 base(placement.base_centre);
  s.positions.resize(mesh.positions.size());
  s.normals.resize(mesh.normals.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    s.positions[i] = glm::vec3(base + scale * turn(mesh.positions[i]));
    s.normals[i] = glm::vec3(glm::normalize(turn(mesh.normals[i])));
  }
  s.triangles = mesh.triangles;
  return s;
}

}  // namespace radlab
