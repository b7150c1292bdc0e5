#pragma once
// The loaders' one test for numbers a file gives: NaN and infinity are refused at the boundary.
#include <cmath>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace radlab {

// True when no component of v is NaN or infinite.
inline bool all_finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// True when no entry of m is NaN or infinite.
template <int C, int R>
bool all_finite(const glm::mat<C, R, float, glm::defaultp>& m) {
  for (int c = 0; c < C; ++c)
    for (int r = 0; r < R; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

}  // namespace radlab
