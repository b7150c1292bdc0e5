#pragma once
// The loaders' one test for numbers a file gives: NaN and infinity are refused at the boundary.
#include <cmath>

#include <glm/vec3.hpp>

namespace radlab {

// True when no component of v is NaN or infinite.
inline bool all_finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace radlab
