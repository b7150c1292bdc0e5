#include "scene/scene.h"

#include <limits>

#include <glm/geometric.hpp>

namespace radlab {

float Bounds::radius() const { return 0.5f * glm::length(max - min); }

Bounds scene_bounds(const Scene& scene) {
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  bool any = false;
  for (const Surface& s : scene.surfaces) {
    for (const glm::vec3& p : s.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
      any = true;
    }
  }
  if (!any) return Bounds{glm::vec3(-1.0f), glm::vec3(1.0f)};
  return Bounds{lo, hi};
}

size_t triangle_count(const Scene& scene) {
  size_t n = 0;
  for (const Surface& s : scene.surfaces) n += s.triangles.size();
  return n;
}

double surface_area(const Surface& surface) {
  double area = 0.0;
  for (const glm::uvec3& t : surface.triangles) {
    const glm::vec3 e1 = surface.positions[t.y] - surface.positions[t.x];
    const glm::vec3 e2 = surface.positions[t.z] - surface.positions[t.x];
    area += 0.5 * glm::length(glm::cross(e1, e2));
  }
  return area;
}

glm::vec2 surface_uv(const Surface& surface, const TextureRef& ref, std::size_t triangle,
                     glm::vec2 bary) {
  const auto& uv = surface.texcoords[ref.texcoord == 1 ? 1 : 0];
  if (uv.size() != surface.positions.size() || triangle >= surface.triangles.size()) {
    return ref.transform.apply(glm::vec2(0.0f));
  }
  const glm::uvec3 t = surface.triangles[triangle];
  return ref.transform.apply((1.0f - bary.x - bary.y) * uv[t.x] + bary.x * uv[t.y] +
                             bary.y * uv[t.z]);
}

namespace {

glm::vec3 texture_factor(const Scene& scene, const Surface& surface, const TextureRef& ref,
                         std::size_t triangle, glm::vec2 bary) {
  if (!ref.used() || static_cast<std::size_t>(ref.texture) >= scene.textures.size()) {
    return glm::vec3(1.0f);
  }
  return sample_texture(scene.textures[ref.texture], surface_uv(surface, ref, triangle, bary));
}

}  // namespace

glm::vec3 albedo_texture_factor(const Scene& scene, const Surface& surface, std::size_t triangle,
                                glm::vec2 bary) {
  return texture_factor(scene, surface, scene.materials[surface.material].base_color_texture,
                        triangle, bary);
}

glm::vec3 emission_texture_factor(const Scene& scene, const Surface& surface, std::size_t triangle,
                                  glm::vec2 bary) {
  return texture_factor(scene, surface, scene.materials[surface.material].emissive_texture,
                        triangle, bary);
}

}  // namespace radlab
