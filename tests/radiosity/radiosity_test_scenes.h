#pragma once

// Small scenes built in code for the radiosity tests, with exact answers known in closed form.

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "scene/procedural/procedural_scenes.h"
#include "scene/scene.h"

namespace radlab::testing {

inline int add_material(Scene* scene, glm::vec3 reflectance, glm::vec3 radiance = glm::vec3(0.0f)) {
  Material m;
  m.name = "m" + std::to_string(scene->materials.size());
  m.metallic = 0.0f;
  m.base_color = reflectance;
  m.reflectance = reflectance;
  m.emission = radiance;
  scene->materials.push_back(m);
  return static_cast<int>(scene->materials.size()) - 1;
}

// A planar quad a, b, c, d (counter-clockwise seen from its front) as two triangles.
inline void add_quad(Scene* scene, const std::string& name, int material, glm::vec3 a, glm::vec3 b,
                     glm::vec3 c, glm::vec3 d) {
  Surface s;
  s.name = name;
  s.material = material;
  s.positions = {a, b, c, d};
  const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
  s.normals = {n, n, n, n};
  s.triangles = {glm::uvec3(0, 1, 2), glm::uvec3(0, 2, 3)};
  scene->surfaces.push_back(s);
}

// A disk of radius r centred at `center` in the plane z = center.z, facing +z or −z, as a
// polygon of `sides` sides whose area equals πr² (so the form factor's area is exact).
inline void add_disk(Scene* scene, const std::string& name, int material, glm::vec3 center, float r,
                     bool facing_up, int sides = 96) {
  const double pi = std::numbers::pi;
  const double scale = std::sqrt(2.0 * pi / (sides * std::sin(2.0 * pi / sides)));
  Surface s;
  s.name = name;
  s.material = material;
  s.positions.push_back(center);
  for (int i = 0; i < sides; ++i) {
    const double phi = 2.0 * pi * i / sides;
    s.positions.push_back(center + glm::vec3(static_cast<float>(r * scale * std::cos(phi)),
                                             static_cast<float>(r * scale * std::sin(phi)), 0.0f));
  }
  s.normals.assign(s.positions.size(), glm::vec3(0.0f, 0.0f, facing_up ? 1.0f : -1.0f));
  for (int i = 0; i < sides; ++i) {
    const unsigned a = 1 + i, b = 1 + (i + 1) % sides;
    s.triangles.push_back(facing_up ? glm::uvec3(0, a, b) : glm::uvec3(0, b, a));
  }
  scene->surfaces.push_back(s);
}

// The inside of the box [0, size]³: six faces whose normals point in.
inline void add_closed_box(Scene* scene, int material, float size, int emitting_material = -1) {
  const float s = size;
  const glm::vec3 p000(0, 0, 0), p100(s, 0, 0), p010(0, s, 0), p001(0, 0, s), p110(s, s, 0),
      p101(s, 0, s), p011(0, s, s), p111(s, s, s);
  add_quad(scene, "floor", material, p000, p001, p101, p100);  // normal +y
  add_quad(scene, "ceiling", emitting_material >= 0 ? emitting_material : material, p010, p110,
           p111, p011);                                     // normal −y
  add_quad(scene, "x0", material, p000, p010, p011, p001);  // normal +x
  add_quad(scene, "x1", material, p100, p101, p111, p110);  // normal −x
  add_quad(scene, "z0", material, p000, p100, p110, p010);  // normal +z
  add_quad(scene, "z1", material, p001, p011, p111, p101);  // normal −z
}

// The closed unit box, its ceiling emitting, with four shelves stacked in it (x, z in
// [0.1, 0.9], both sides): unoccluded, the floor sees all four shelves and the ceiling at once.
inline Scene stacked_shelves() {
  Scene scene;
  const int white = add_material(&scene, glm::vec3(0.9f));
  const int light = add_material(&scene, glm::vec3(0.9f), glm::vec3(1.0f));
  testing::add_closed_box(&scene, white, 1.0f, light);
  for (int k = 1; k <= 4; ++k) {
    const float y = 0.2f * k;
    add_quad(&scene, "shelf_top_" + std::to_string(k), white, {0.1f, y, 0.1f}, {0.1f, y, 0.9f},
             {0.9f, y, 0.9f}, {0.9f, y, 0.1f});
    add_quad(&scene, "shelf_bottom_" + std::to_string(k), white, {0.1f, y, 0.1f}, {0.9f, y, 0.1f},
             {0.9f, y, 0.9f}, {0.1f, y, 0.9f});
  }
  return scene;
}

// The closed unit box, its wall x = 0 emitting L_e = 1, with a white box `name` from `lo` to
// `hi` standing on its floor (no bottom face).
inline Scene lit_box_holding(const std::string& name, glm::vec3 lo, glm::vec3 hi) {
  Scene scene;
  const int white = add_material(&scene, glm::vec3(0.7f));
  const int light = add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));
  add_closed_box(&scene, white, 1.0f);
  scene.surfaces[2].material = light;  // x0
  scene.surfaces.push_back(make_box(name, white, lo, hi, false));
  return scene;
}

// Two rooms: lit_box_holding a partition 2 cm thick at x = 0.26 … 0.28 that closes the lit
// room off from the dark one. On 0.25 m elements, those of the floor, the ceiling and the
// walls z = 0 and z = 1 between x = 0.25 and 0.5 straddle it.
inline Scene partitioned_box() {
  return lit_box_holding("partition", glm::vec3(0.26f, 0, 0), glm::vec3(0.28f, 1, 1));
}

}  // namespace radlab::testing
