#pragma once

#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "raytrace/lights/emitter_triangle.h"

namespace radlab {

// Emissive triangles of one surface that lie in one plane, taken together as one area light:
// Lambert's contour integral then runs over the outline alone (the edges the triangles share
// cancel), and one stratified pattern of shadow rays covers the whole light. For the Cornell
// light, a quad of two triangles, that is 4 edges and 1 shadow ray where it was 6 and 2.
struct AreaLight {
  std::vector<int> triangles;  // indices into TraceScene::emitters()
  std::vector<float> cdf;      // by area, normalised, one per triangle
  // The outline as one closed loop, counter-clockwise seen from the front; empty when the
  // triangles' outline is not a single loop (a light with holes, or in pieces), in which case
  // the triangles are taken one by one.
  std::vector<glm::vec3> outline;
  glm::vec3 normal{0.0f, 0.0f, 1.0f};
  glm::vec3 radiance{0.0f};
  float area = 0.0f;
};

// Groups `emitters` (each tagged with its surface in `surface_of`) into planar area lights.
std::vector<AreaLight> group_area_lights(const std::vector<EmitterTriangle>& emitters,
                                         const std::vector<int>& surface_of);

// Lambert's formula over the light's outline clipped to the point's horizon (or over each
// triangle, clipped, when there is no single outline). Exact; no occlusion.
glm::vec3 area_light_irradiance(const AreaLight& light,
                                const std::vector<EmitterTriangle>& emitters,
                                const glm::vec3& point, const glm::vec3& normal);

// Lambert's formula over a planar polygon of uniform radiance that emits on light_normal's side
// (an outline of any number of corners, convex or not), clipped to the point's horizon. Exact; no
// occlusion. The Gouraud view's per-pixel direct light (DisplayMesh::Light) uses it too.
glm::vec3 polygon_irradiance(std::span<const glm::vec3> outline, const glm::vec3& light_normal,
                             const glm::vec3& radiance, const glm::vec3& point,
                             const glm::vec3& normal);

// A point on the light from (u1, u2) in the unit square, uniform by area: u1 picks the
// triangle and is stretched back to [0, 1) within it, so a stratified pattern stays stratified.
glm::vec3 area_light_point(const AreaLight& light, const std::vector<EmitterTriangle>& emitters,
                           float u1, float u2);

}  // namespace radlab
