#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace radlab {

// Vertex welding: one vertex for coincident points of one surface, unless a crease divides
// them.

constexpr float kCreaseCosine = 0.866f;  // cos 30°: sharper edges keep separate vertices

class VertexWelder {
 public:
  VertexWelder(std::vector<glm::vec3>* positions, float tolerance)
      : positions_(positions), tolerance_(tolerance), cell_(tolerance * 4.0f) {}

  void start_surface() { cells_.clear(); }

  std::uint32_t add(const glm::vec3& p, const glm::vec3& face_normal) {
    const glm::ivec3 c = cell_of(p);
    // A cell is 4 tolerances wide: a neighbour cell can hold a match only where p lies within
    // a tolerance of the face between them, so on each axis the search spans the cell and at
    // most one neighbour (about 3 cells of the 27 on average; the meshing of a 350 000-triangle
    // room welds a million corners). The cells keep their order, and so the first match.
    // The offset into the cell carries float error where the coordinates are large against
    // the tolerance: a slack of a few of their ulps (all 27 cells where that is most of one).
    const glm::vec3 offset = p - glm::vec3(c) * cell_;
    const float scale = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
    const float slack = tolerance_ + 8.0f * std::numeric_limits<float>::epsilon() * scale;
    glm::ivec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
      lo[a] = offset[a] <= slack ? -1 : 0;
      hi[a] = offset[a] >= cell_ - slack ? 1 : 0;
    }
    for (int dx = lo.x; dx <= hi.x; ++dx) {
      for (int dy = lo.y; dy <= hi.y; ++dy) {
        for (int dz = lo.z; dz <= hi.z; ++dz) {
          auto it = cells_.find(key(c + glm::ivec3(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const Entry& e : it->second) {
            if (glm::length((*positions_)[e.vertex] - p) <= tolerance_ &&
                glm::dot(e.normal, face_normal) >= kCreaseCosine) {
              return e.vertex;
            }
          }
        }
      }
    }
    const auto index = static_cast<std::uint32_t>(positions_->size());
    positions_->push_back(p);
    cells_[key(c)].push_back(Entry{index, face_normal});
    return index;
  }

 private:
  struct Entry {
    std::uint32_t vertex;
    glm::vec3 normal;
  };
  glm::ivec3 cell_of(const glm::vec3& p) const { return glm::ivec3(glm::floor(p / cell_)); }
  static std::uint64_t key(const glm::ivec3& c) {
    const auto h = [](int v) { return static_cast<std::uint64_t>(static_cast<std::uint32_t>(v)); };
    return h(c.x) * 0x9E3779B97F4A7C15ull ^ h(c.y) * 0xC2B2AE3D27D4EB4Full ^ h(c.z);
  }

  std::vector<glm::vec3>* positions_;
  float tolerance_;
  float cell_;
  std::unordered_map<std::uint64_t, std::vector<Entry>> cells_;
};

}  // namespace radlab
