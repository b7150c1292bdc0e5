#pragma once

#include <glm/vec3.hpp>

namespace radlab {

// An axis-aligned box.
struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const;  // half the diagonal
};

}  // namespace radlab
