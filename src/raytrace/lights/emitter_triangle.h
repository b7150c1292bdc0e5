#pragma once

#include <glm/vec3.hpp>

namespace radlab {

// An emissive triangle, sampled as an area light.
struct EmitterTriangle {
  glm::vec3 a{0.0f}, b{0.0f}, c{0.0f};
  glm::vec3 normal{0.0f, 0.0f, 1.0f};  // it emits on this side only
  float area = 0.0f;
  glm::vec3 radiance{0.0f};  // W·sr⁻¹·m⁻²
};

}  // namespace radlab
