#pragma once

#include <memory>
#include <vector>

#include <glm/vec3.hpp>

namespace radlab {

struct RayHit {
  float t = 0.0f;
  int surface = -1;                  // index into Scene::surfaces
  int triangle = -1;                 // index into that surface's triangles
  glm::vec3 geometric_normal{0.0f};  // unit, on the side the triangle's winding calls front
};

// Ray queries against a scene's surfaces, behind a narrow seam so that the radiosity solver
// and the ray tracer share one acceleration structure without either knowing what builds it
// (Embree, in src/raytrace). Implementations are safe to call from many threads at once.
class RayQueries {
 public:
  virtual ~RayQueries() = default;
  // Whether anything lies on origin + t·direction for t in (t_min, t_max).
  virtual bool occluded(const glm::vec3& origin, const glm::vec3& direction, float t_min,
                        float t_max) const = 0;
  // The nearest hit in (t_min, t_max), if any.
  virtual bool intersect(const glm::vec3& origin, const glm::vec3& direction, float t_min,
                         float t_max, RayHit* hit) const = 0;
  // Every surface crossed in (t_min, t_max), coincident ones included (which the nearest hit
  // cannot tell apart), in no particular order, each triangle once.
  virtual void all_hits(const glm::vec3& origin, const glm::vec3& direction, float t_min,
                        float t_max, std::vector<RayHit>* hits) const = 0;
};

}  // namespace radlab
