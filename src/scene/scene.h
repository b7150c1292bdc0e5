#pragma once

#include <optional>
#include <string>
#include <vector>

#include <array>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "scene/bounds.h"
#include "scene/csg/csg.h"
#include "scene/material.h"
#include "scene/sky.h"

namespace radlab {

// One glTF primitive instanced by one node, in world space. Surfaces are named by their node:
// `name` (or `node<i>`), `name/<k>` when the mesh has several primitives, and `#2`, `#3` appended
// to repeated names.
struct Surface {
  std::string name;
  int material = 0;  // index into Scene::materials
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // unit length, one per position
  // Counter-clockwise seen from the side the normals point to (glTF's front face).
  std::vector<glm::uvec3> triangles;
  // TEXCOORD_0 and TEXCOORD_1, one per position each, or empty (the file has none).
  std::array<std::vector<glm::vec2>, 2> texcoords;
  // The node's extras say {"radlab": {"sphere": true}}: the ray tracer traces an exact sphere
  // fitted to the mesh, while radiosity keeps using the triangles.
  bool sphere = false;
  // The node's extras say {"radlab": {"analytic_radiance": [r, g, b]}}: the surface's exact
  // mean radiance, known in closed form, which `radlab bench` measures error against.
  std::optional<glm::vec3> analytic_radiance;
  // A tessellation of the CSG solid Scene::csg_solids[csg_solid] (its part of one material):
  // the tracers intersect the solid exactly instead, radiosity and the raster view use this.
  int csg_solid = -1;
};

struct Camera {
  std::string name;
  glm::vec3 eye{0.0f};
  glm::vec3 target{0.0f, 0.0f, -1.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float yfov = 0.8f;  // vertical field of view, radians
};

struct Light {
  enum class Type { point, spot, directional };
  std::string name;
  Type type = Type::point;
  glm::vec3 position{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // spot and directional lights shine along this
  glm::vec3 color{1.0f};
  float intensity = 1.0f;  // candela (point, spot) or lux (directional), as glTF defines
  float range = 0.0f;      // 0 = infinite
  float inner_cone = 0.0f;
  float outer_cone = 0.785398f;  // π/4, glTF's default
};

struct Scene {
  std::string source;  // the file it came from, for messages
  std::vector<Material> materials;
  std::vector<Surface> surfaces;
  std::vector<Camera> cameras;
  std::vector<Light> lights;
  // Light from outside: a sky and a sun (scene/sky.h). glTF files carry none; the commands set
  // it from --sky and --sun (by default a uniform sky when nothing in the scene emits).
  Sky sky;
  std::vector<Texture> textures;  // what materials' TextureRefs index
  // Solids declared by constructive solid geometry (scene/csg.h); their surfaces are among
  // `surfaces`, marked with csg_solid.
  std::vector<CsgSolid> csg_solids;
};

Bounds scene_bounds(const Scene& scene);
size_t triangle_count(const Scene& scene);
// Area-weighted sum over a surface's triangles.
double surface_area(const Surface& surface);

// The texture coordinate `ref` reads at barycentric (b1, b2) of the surface's triangle (the
// point (1 − b1 − b2) a + b1 b + b2 c), after its transform; (0, 0) where the set is missing.
glm::vec2 surface_uv(const Surface& surface, const TextureRef& ref, std::size_t triangle,
                     glm::vec2 bary);
// What the surface's textures multiply ρ and the emission by at that point: 1 where its
// material has none.
glm::vec3 albedo_texture_factor(const Scene& scene, const Surface& surface, std::size_t triangle,
                                glm::vec2 bary);
glm::vec3 emission_texture_factor(const Scene& scene, const Surface& surface, std::size_t triangle,
                                  glm::vec2 bary);

}  // namespace radlab
