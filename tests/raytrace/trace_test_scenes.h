#pragma once

// Small scenes built in code for the ray-tracer tests, with answers known in closed form.

#include <string>

#include <glm/vec3.hpp>

#include "radiosity/radiosity_test_scenes.h"
#include "raytrace/diffuse_field.h"
#include "scene/scene.h"

namespace radlab::testing {

inline int add_mirror(Scene* scene, glm::vec3 base) {
  Material m;
  m.name = "mirror";
  m.base_color = base;
  m.metallic = 1.0f;
  m.roughness = 0.0f;
  m.reflectance = glm::vec3(0.0f);
  scene->materials.push_back(m);
  return static_cast<int>(scene->materials.size()) - 1;
}

inline int add_glass(Scene* scene, float ior) {
  Material m;
  m.name = "glass";
  m.base_color = glm::vec3(1.0f);
  m.metallic = 0.0f;
  m.roughness = 0.0f;
  m.transmission = 1.0f;
  m.ior = ior;
  m.reflectance = glm::vec3(0.0f);
  scene->materials.push_back(m);
  return static_cast<int>(scene->materials.size()) - 1;
}

// The closed box [lo, hi] with outward normals (a solid: a glass slab, a block).
inline void add_solid_box(Scene* scene, const std::string& name, int material, glm::vec3 lo,
                          glm::vec3 hi) {
  const glm::vec3 c[8] = {{lo.x, lo.y, lo.z}, {hi.x, lo.y, lo.z}, {hi.x, hi.y, lo.z},
                          {lo.x, hi.y, lo.z}, {lo.x, lo.y, hi.z}, {hi.x, lo.y, hi.z},
                          {hi.x, hi.y, hi.z}, {lo.x, hi.y, hi.z}};
  Surface s;
  s.name = name;
  s.material = material;
  // Each face counter-clockwise seen from outside.
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& f : faces) {
    const auto base = static_cast<unsigned>(s.positions.size());
    const glm::vec3 n = glm::normalize(glm::cross(c[f[1]] - c[f[0]], c[f[2]] - c[f[0]]));
    for (int k = 0; k < 4; ++k) {
      s.positions.push_back(c[f[k]]);
      s.normals.push_back(n);
    }
    s.triangles.emplace_back(base, base + 1, base + 2);
    s.triangles.emplace_back(base, base + 2, base + 3);
  }
  scene->surfaces.push_back(s);
}

inline Camera looking(glm::vec3 eye, glm::vec3 target, glm::vec3 up, float yfov) {
  Camera c;
  c.name = "test";
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.yfov = yfov;
  return c;
}

// The unit cube seen from inside: floor z = 0, ceiling z = 1 (radiance `ceiling_radiance`, if
// any), four walls; every face is its own surface and faces in. ρ = 0.5 but the ceiling's 0.
inline Scene unit_room(float ceiling_radiance) {
  Scene scene;
  const int grey = add_material(&scene, glm::vec3(0.5f));
  const int lamp = add_material(&scene, glm::vec3(0.0f), glm::vec3(ceiling_radiance));
  add_quad(&scene, "floor", grey, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "ceiling", lamp, {0, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 1});
  add_quad(&scene, "wall_y0", grey, {0, 0, 0}, {0, 0, 1}, {1, 0, 1}, {1, 0, 0});
  add_quad(&scene, "wall_y1", grey, {0, 1, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1, 1});
  add_quad(&scene, "wall_x0", grey, {0, 0, 0}, {0, 1, 0}, {0, 1, 1}, {0, 0, 1});
  add_quad(&scene, "wall_x1", grey, {1, 0, 0}, {1, 0, 1}, {1, 1, 1}, {1, 1, 0});
  return scene;
}

// A field laid over the scene's own triangles: `wall_radiance` on the four walls, 0 elsewhere.
inline DiffuseField wall_field(const Scene& scene, float wall_radiance) {
  DiffuseField field;
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    const Surface& surface = scene.surfaces[s];
    const bool wall = surface.name.rfind("wall", 0) == 0;
    const auto base = static_cast<unsigned>(field.positions.size());
    for (const glm::vec3& p : surface.positions) {
      field.positions.push_back(p);
      field.vertex_radiance.push_back(glm::vec3(wall ? wall_radiance : 0.0f));
    }
    for (const glm::uvec3& t : surface.triangles) {
      field.triangles.push_back(t + base);
      field.triangle_surface.push_back(static_cast<int>(s));
      field.triangle_radiance.push_back(glm::vec3(wall ? wall_radiance : 0.0f));
    }
  }
  return field;
}

}  // namespace radlab::testing
