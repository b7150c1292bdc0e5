#pragma once

#include <cstdint>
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
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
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
