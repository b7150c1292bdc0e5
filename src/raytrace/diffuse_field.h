#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace radlab {

// Outgoing diffuse radiance (W·m⁻²·sr⁻¹) known at the vertices of a triangle mesh laid over the
// scene's surfaces (a radiosity solution, typically), linearly interpolated over each triangle.
// Each triangle names the scene surface it lies on, so that a ray hit looks the field up on
// its own surface only.
struct DiffuseField {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
  std::vector<int> triangle_surface;       // per triangle: index into Scene::surfaces
  std::vector<glm::vec3> vertex_radiance;  // per position
  // Optional, per triangle: the radiance of the element it belongs to, unsmoothed. A final
  // gather reads this piecewise-constant solution, which is what the radiosity system solved
  // for and keeps its energy; the vertex averages shift light across corners and edges.
  std::vector<glm::vec3> triangle_radiance;
  // Optional, per triangle: it lies on the back of a translucent surface, the side its
  // winding faces away from (a translucent surface has a radiance on each side; the field
  // gives each side's triangles their own look-up).
  std::vector<unsigned char> triangle_back;
  // Optional, per triangle: read triangle_radiance even where a look-up interpolates the
  // vertices. An element whose edges cross other geometry (a ceiling element the partition
  // under it cuts in two) has vertices on both sides of it, and blending them carries the
  // light of one side through to the other.
  std::vector<unsigned char> triangle_flat;

  bool empty() const { return triangles.empty(); }
};

}  // namespace radlab
