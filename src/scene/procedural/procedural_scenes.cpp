#include "scene/procedural/procedural_scenes.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "scene/procedural/teapot_mesh.h"

namespace radlab {
namespace {

constexpr double kPi = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------------
// Materials, quads and the camera.

int add_material(Scene* scene, const std::string& name, glm::vec3 rgb,
                 glm::vec3 emission = glm::vec3(0.0f)) {
  Material m;
  m.name = name;
  m.base_color = rgb;
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  m.emission = emission;
  m.reflectance = unclamped_diffuse_reflectance(m);
  scene->materials.push_back(m);
  return static_cast<int>(scene->materials.size()) - 1;
}

// Appends the quad corner, corner + u, corner + u + v, corner + v, facing u x v, to `s`.
void append_quad(Surface* s, glm::vec3 corner, glm::vec3 u, glm::vec3 v) {
  const glm::vec3 n = glm::normalize(glm::cross(u, v));
  const auto base = static_cast<unsigned>(s->positions.size());
  s->positions.insert(s->positions.end(), {corner, corner + u, corner + u + v, corner + v});
  s->normals.insert(s->normals.end(), {n, n, n, n});
  s->triangles.emplace_back(base, base + 1, base + 2);
  s->triangles.emplace_back(base, base + 2, base + 3);
}

Surface make_quad(std::string name, int material, glm::vec3 corner, glm::vec3 u, glm::vec3 v) {
  Surface s;
  s.name = std::move(name);
  s.material = material;
  append_quad(&s, corner, u, v);
  return s;
}

// The camera as the loader leaves it: the target at the depth of the scene's centre along the
// view direction, so that a written and reloaded scene has the same camera.
void add_camera(Scene* scene, glm::vec3 eye, glm::vec3 look_at, float yfov) {
  Camera c;
  c.name = "camera";
  c.eye = eye;
  c.yfov = yfov;
  const glm::vec3 forward = glm::normalize(look_at - eye);
  // Up at right angles to the view direction, as the loader reads it from the node's rotation.
  const glm::vec3 right = glm::normalize(glm::cross(forward, glm::vec3(0.0f, 1.0f, 0.0f)));
  c.up = glm::cross(right, forward);
  const Bounds bounds = scene_bounds(*scene);
  const float depth = glm::dot(bounds.center() - eye, forward);
  c.target = eye + forward * std::max(depth, 0.1f * std::max(bounds.radius(), 1e-6f));
  scene->cameras.push_back(c);
}

// The Cornell box's light spectrum (assets/make_assets.py) at a radiance of 16 in red.
const glm::vec3 kBoxLightRadiance = 16.0f * glm::vec3(1.0f, 0.760716f, 0.367302f);
const glm::vec3 kWhite(0.73f, 0.73f, 0.73f);
const glm::vec3 kRed(0.63f, 0.065f, 0.05f);
const glm::vec3 kGreen(0.14f, 0.45f, 0.091f);
const glm::vec3 kLightBase(0.78f, 0.78f, 0.78f);

// A box closed but for the front (z = 0): x in [-w/2, w/2], y in [0, h], z in [-d, 0], its
// faces facing in, and a square light of side `light` under the ceiling, centred at
// (light_x, light_z) (by default the ceiling's centre).
void add_open_box(Scene* scene, float w, float h, float d, float light, float light_x = 0.0f,
                  float light_z = std::numeric_limits<float>::quiet_NaN()) {
  if (std::isnan(light_z)) light_z = -0.5f * d;
  const int white = add_material(scene, "white", kWhite);
  const int red = add_material(scene, "red", kRed);
  const int green = add_material(scene, "green", kGreen);
  const int emitter = add_material(scene, "light", kLightBase, kBoxLightRadiance);
  const float x0 = -0.5f * w, x1 = 0.5f * w;
  auto& s = scene->surfaces;
  // Lowered by a thousandth of the height, as the Cornell light is lowered 0.1 mm.
  const float ly = h - 0.001f * h;
  s.push_back(make_quad("light", emitter,
                        glm::vec3(light_x - 0.5f * light, ly, light_z - 0.5f * light),
                        glm::vec3(light, 0, 0), glm::vec3(0, 0, light)));
  s.push_back(
      make_quad("floor", white, glm::vec3(x0, 0, -d), glm::vec3(0, 0, d), glm::vec3(w, 0, 0)));
  s.push_back(
      make_quad("ceiling", white, glm::vec3(x0, h, -d), glm::vec3(w, 0, 0), glm::vec3(0, 0, d)));
  s.push_back(
      make_quad("back_wall", white, glm::vec3(x0, 0, -d), glm::vec3(w, 0, 0), glm::vec3(0, h, 0)));
  s.push_back(
      make_quad("left_wall", red, glm::vec3(x0, 0, -d), glm::vec3(0, h, 0), glm::vec3(0, 0, d)));
  s.push_back(
      make_quad("right_wall", green, glm::vec3(x1, 0, -d), glm::vec3(0, 0, d), glm::vec3(0, h, 0)));
}

// The 35 mm lens on 25 mm film of the Cornell box's camera: 39.3 degrees.
const float kBoxFov = static_cast<float>(2.0 * std::atan(0.0125 / 0.035));

// The camera in front of a 1 m open box, its opening filling the view.
void add_box_camera(Scene* scene) {
  add_camera(scene, glm::vec3(0.0f, 0.5f, 1.45f), glm::vec3(0.0f, 0.5f, -0.5f), kBoxFov);
}

// ---------------------------------------------------------------------------------------------
// Tessellations for a triangle budget.

// The tessellation of `count` triangles nearest to `budget`, at least `lowest`.
template <typename Count>
int nearest_tessellation(double budget, int lowest, double estimate, Count count) {
  const int guess = std::max(lowest, static_cast<int>(std::floor(estimate)));
  int best = guess;
  double best_error = std::abs(static_cast<double>(count(guess)) - budget);
  for (int k = std::max(lowest, guess - 1); k <= guess + 2; ++k) {
    const double error = std::abs(static_cast<double>(count(k)) - budget);
    if (error < best_error) {
      best = k;
      best_error = error;
    }
  }
  return best;
}

int sphere_segments_for(double budget) {  // 2 S^2 - 2 S = b
  return nearest_tessellation(budget, 3, 0.5 * (1.0 + std::sqrt(1.0 + 2.0 * std::max(budget, 0.0))),
                              [](int n) { return uv_sphere_triangle_count(n); });
}

int teapot_tessellation_for(double budget) {  // 64 N^2 - 8 N = b
  return nearest_tessellation(budget, 2,
                              (8.0 + std::sqrt(64.0 + 256.0 * std::max(budget, 0.0))) / 128.0,
                              teapot_triangle_count);
}

// A deterministic pseudo-random sequence (a 32-bit LCG), the same on every platform.
class Sequence {
 public:
  explicit Sequence(std::uint32_t seed) : state_(seed) {}
  float uniform(float lo, float hi) {
    state_ = state_ * 1664525u + 1013904223u;
    return lo + (hi - lo) * static_cast<float>(state_ >> 8) / 16777216.0f;
  }

 private:
  std::uint32_t state_;
};

}  // namespace

// ---------------------------------------------------------------------------------------------
// Building blocks.

std::size_t uv_sphere_triangle_count(int segments, int bands) {
  const auto n = static_cast<std::size_t>(std::max(segments, 3));
  const auto m = static_cast<std::size_t>(bands > 0 ? std::max(bands, 2) : n);
  return 2 * n * (m - 1);
}

Surface make_uv_sphere(std::string name, int material, glm::vec3 centre, float radius, int segments,
                       int bands) {
  const int n = std::max(segments, 3);
  const int m = bands > 0 ? std::max(bands, 2) : n;
  Surface s;
  s.name = std::move(name);
  s.material = material;
  s.positions.reserve(static_cast<std::size_t>(n) * (m - 1) + 2);
  s.normals.reserve(s.positions.capacity());
  s.triangles.reserve(uv_sphere_triangle_count(n, m));
  const glm::dvec3 c(centre);
  const auto add = [&](const glm::dvec3& unit) {
    s.positions.push_back(glm::vec3(c + static_cast<double>(radius) * unit));
    s.normals.push_back(glm::vec3(unit));
  };
  // p(theta, phi) = (sin theta cos phi, cos theta, sin theta sin phi): the outward normal is
  // dp/dphi x dp/dtheta.
  add(glm::dvec3(0.0, 1.0, 0.0));  // 0: the top pole
  for (int k = 1; k < m; ++k) {
    const double theta = kPi * k / m;
    for (int j = 0; j < n; ++j) {
      const double phi = 2.0 * kPi * j / n;
      add(glm::dvec3(std::sin(theta) * std::cos(phi), std::cos(theta),
                     std::sin(theta) * std::sin(phi)));
    }
  }
  add(glm::dvec3(0.0, -1.0, 0.0));  // the bottom pole
  const unsigned bottom = static_cast<unsigned>(s.positions.size()) - 1;
  const auto ring = [n](int k, int j) { return 1u + static_cast<unsigned>((k - 1) * n + j % n); };
  for (int j = 0; j < n; ++j) s.triangles.emplace_back(0u, ring(1, j + 1), ring(1, j));
  for (int k = 1; k + 1 < m; ++k) {
    for (int j = 0; j < n; ++j) {
      s.triangles.emplace_back(ring(k, j), ring(k, j + 1), ring(k + 1, j + 1));
      s.triangles.emplace_back(ring(k, j), ring(k + 1, j + 1), ring(k + 1, j));
    }
  }
  for (int j = 0; j < n; ++j) s.triangles.emplace_back(ring(m - 1, j), ring(m - 1, j + 1), bottom);
  return s;
}

std::size_t teapot_triangle_count(int tessellation) {
  const auto n = static_cast<std::size_t>(std::max(tessellation, 2));
  return 64 * n * n - 8 * n;
}

Surface make_teapot(std::string name, int material, int tessellation,
                    const TeapotPlacement& placement) {
  return place_teapot(tessellate_teapot(tessellation), std::move(name), material, placement);
}

Surface make_box(std::string name, int material, glm::vec3 min, glm::vec3 max, bool bottom) {
  Surface s;
  s.name = std::move(name);
  s.material = material;
  const glm::vec3 d = max - min;
  const glm::vec3 dx(d.x, 0, 0), dy(0, d.y, 0), dz(0, 0, d.z);
  append_quad(&s, glm::vec3(max.x, min.y, min.z), dy, dz);  // +x
  append_quad(&s, min, dz, dy);                             // -x
  append_quad(&s, glm::vec3(min.x, max.y, min.z), dz, dx);  // +y
  if (bottom) append_quad(&s, min, dx, dz);                 // -y
  append_quad(&s, glm::vec3(min.x, min.y, max.z), dx, dy);  // +z
  append_quad(&s, min, dy, dx);                             // -z
  return s;
}

Surface make_cylinder(std::string name, int material, glm::vec3 base_centre, float radius,
                      float height, int segments, int rings, bool bottom) {
  const int n = std::max(segments, 3), r = std::max(rings, 1);
  Surface s;
  s.name = std::move(name);
  s.material = material;
  const glm::dvec3 b(base_centre);
  std::vector<glm::dvec3> around(n);
  for (int j = 0; j < n; ++j) {
    const double phi = 2.0 * kPi * j / n;
    around[j] = glm::dvec3(std::cos(phi), 0.0, std::sin(phi));
  }
  // The side: vertex (k, j) at height k / r, angle j; outward is dp/dy x dp/dphi.
  for (int k = 0; k <= r; ++k) {
    const double y = static_cast<double>(height) * k / r;
    for (int j = 0; j < n; ++j) {
      s.positions.push_back(glm::vec3(b + glm::dvec3(0.0, y, 0.0) + double(radius) * around[j]));
      s.normals.push_back(glm::vec3(around[j]));
    }
  }
  const auto side = [n](int k, int j) { return static_cast<unsigned>(k * n + j % n); };
  for (int k = 0; k < r; ++k) {
    for (int j = 0; j < n; ++j) {
      s.triangles.emplace_back(side(k, j), side(k + 1, j), side(k + 1, j + 1));
      s.triangles.emplace_back(side(k, j), side(k + 1, j + 1), side(k, j + 1));
    }
  }
  const auto cap = [&](double y, double facing) {
    const auto centre = static_cast<unsigned>(s.positions.size());
    const glm::vec3 normal(0.0f, static_cast<float>(facing), 0.0f);
    s.positions.push_back(glm::vec3(b + glm::dvec3(0.0, y, 0.0)));
    s.normals.push_back(normal);
    for (int j = 0; j < n; ++j) {
      s.positions.push_back(glm::vec3(b + glm::dvec3(0.0, y, 0.0) + double(radius) * around[j]));
      s.normals.push_back(normal);
    }
    for (int j = 0; j < n; ++j) {
      const unsigned p = centre + 1 + j, q = centre + 1 + (j + 1) % n;
      if (facing > 0.0)
        s.triangles.emplace_back(centre, q, p);
      else
        s.triangles.emplace_back(centre, p, q);
    }
  };
  cap(height, 1.0);
  if (bottom) cap(0.0, -1.0);
  return s;
}

// ---------------------------------------------------------------------------------------------
// Scenes.

Scene make_sphere_box(int segments) {
  Scene scene;
  scene.source = "generated:sphere-box";
  add_open_box(&scene, 1.0f, 1.0f, 1.0f, 0.25f);
  const int material = add_material(&scene, "sphere", glm::vec3(0.7f, 0.7f, 0.72f));
  scene.surfaces.push_back(
      make_uv_sphere("sphere", material, glm::vec3(0.0f, 0.25f, -0.55f), 0.25f, segments));
  add_box_camera(&scene);
  return scene;
}

Scene make_occluded_box(int detail) {
  Scene scene;
  scene.source = "generated:occluded-box";
  // The light, 8 cm square, over the back room's centre: the partition hides it from the front.
  add_open_box(&scene, 1.0f, 1.0f, 1.0f, 0.08f, 0.0f, -0.75f);
  // 12 times the box light's radiance: the front room, lit only by what the doorway lets
  // through, is then about as bright as the other boxes.
  for (Material& m : scene.materials) m.emission *= 12.0f;
  const int white = add_material(&scene, "partition", kWhite);
  // The partition at z = -0.5, 2 cm thick, with a doorway 0.3 m wide and 0.6 m tall.
  const float z0 = -0.51f, z1 = -0.49f, door_x0 = 0.05f, door_x1 = 0.35f, door_y = 0.6f;
  auto& s = scene.surfaces;
  s.push_back(make_box("partition_left", white, glm::vec3(-0.5f, 0, z0),
                       glm::vec3(door_x0, 1.0f, z1), false));
  s.push_back(make_box("partition_right", white, glm::vec3(door_x1, 0, z0),
                       glm::vec3(0.5f, 1.0f, z1), false));
  s.push_back(make_box("lintel", white, glm::vec3(door_x0, door_y, z0),
                       glm::vec3(door_x1, 1.0f, z1), true));
  // In the front room, lit only through the doorway: a block and a ball for contact shadows.
  const int grey = add_material(&scene, "objects", glm::vec3(0.7f, 0.7f, 0.72f));
  s.push_back(
      make_box("block", grey, glm::vec3(-0.35f, 0, -0.4f), glm::vec3(-0.1f, 0.3f, -0.15f), false));
  s.push_back(
      make_uv_sphere("ball", grey, glm::vec3(0.2f, 0.12f, -0.25f), 0.12f, std::max(6, 8 * detail)));
  add_box_camera(&scene);
  return scene;
}

Scene make_teapot_box(int tessellation) {
  Scene scene;
  scene.source = "generated:teapot-box";
  add_open_box(&scene, 1.0f, 1.0f, 1.0f, 0.25f);
  const int material = add_material(&scene, "porcelain", glm::vec3(0.78f, 0.74f, 0.66f));
  // Spout to the right and a little towards the camera; lifted 1 mm off the floor so that its
  // flat bottom does not lie in the floor's plane.
  TeapotPlacement placement;
  placement.base_centre = glm::vec3(-0.03f, 0.001f, -0.55f);
  placement.height = 0.32f;
  placement.yaw = -0.5f;
  scene.surfaces.push_back(make_teapot("teapot", material, tessellation, placement));
  add_box_camera(&scene);
  return scene;
}

Scene make_furnished_room(int detail) {
  const int d = std::max(detail, 1);
  const int sphere_segments = 8 * d, teapot_n = 2 * d, cyl_segments = 8 * d, cyl_rings = 2 * d;
  Scene scene;
  scene.source = "generated:furnished-room";
  auto& s = scene.surfaces;
  const auto box = [&](const std::string& name, int material, glm::vec3 lo, glm::vec3 hi,
                       bool bottom = true) {
    s.push_back(make_box(name, material, lo, hi, bottom));
  };
  const auto sphere = [&](const std::string& name, int material, glm::vec3 c, float radius) {
    s.push_back(make_uv_sphere(name, material, c, radius, sphere_segments));
  };
  const auto cylinder = [&](const std::string& name, int material, glm::vec3 base, float radius,
                            float height, bool bottom = false) {
    s.push_back(
        make_cylinder(name, material, base, radius, height, cyl_segments, cyl_rings, bottom));
  };

  // The room: x in [0, 5], y in [0, 2.6], z in [0, 4], every face facing in.
  const float w = 5.0f, h = 2.6f, dp = 4.0f;
  const int wall = add_material(&scene, "wall", glm::vec3(0.75f, 0.73f, 0.68f));
  const int parquet = add_material(&scene, "parquet", glm::vec3(0.45f, 0.3f, 0.18f));
  const int ceiling = add_material(&scene, "ceiling", glm::vec3(0.78f, 0.78f, 0.78f));
  const int lamp_light = add_material(&scene, "light", kLightBase, glm::vec3(12.0f, 10.8f, 9.0f));
  s.push_back(make_quad("floor", parquet, glm::vec3(0), glm::vec3(0, 0, dp), glm::vec3(w, 0, 0)));
  s.push_back(
      make_quad("ceiling", ceiling, glm::vec3(0, h, 0), glm::vec3(w, 0, 0), glm::vec3(0, 0, dp)));
  s.push_back(make_quad("wall_back", wall, glm::vec3(0), glm::vec3(w, 0, 0), glm::vec3(0, h, 0)));
  s.push_back(
      make_quad("wall_front", wall, glm::vec3(0, 0, dp), glm::vec3(0, h, 0), glm::vec3(w, 0, 0)));
  s.push_back(make_quad("wall_left", wall, glm::vec3(0), glm::vec3(0, h, 0), glm::vec3(0, 0, dp)));
  s.push_back(
      make_quad("wall_right", wall, glm::vec3(w, 0, 0), glm::vec3(0, 0, dp), glm::vec3(0, h, 0)));
  for (int i = 0; i < 2; ++i) {
    const float x = 1.2f + 2.0f * i;
    s.push_back(make_quad("light_" + std::to_string(i + 1), lamp_light,
                          glm::vec3(x, h - 0.001f, 1.7f), glm::vec3(0.6f, 0, 0),
                          glm::vec3(0, 0, 0.6f)));
  }

  // The table and four chairs.
  const int oak = add_material(&scene, "oak", glm::vec3(0.55f, 0.38f, 0.22f));
  const int beech = add_material(&scene, "beech", glm::vec3(0.65f, 0.5f, 0.32f));
  box("table_top", oak, glm::vec3(1.7f, 0.72f, 1.55f), glm::vec3(3.3f, 0.76f, 2.45f));
  int leg = 0;
  for (float x : {1.75f, 3.19f}) {
    for (float z : {1.6f, 2.34f}) {
      box("table_leg_" + std::to_string(++leg), oak, glm::vec3(x, 0.0f, z),
          glm::vec3(x + 0.06f, 0.72f, z + 0.06f), false);
    }
  }
  int chair = 0;
  for (float cz : {1.25f, 2.75f}) {
    for (float cx : {2.1f, 2.9f}) {
      const std::string name = "chair_" + std::to_string(++chair);
      box(name + "_seat", beech, glm::vec3(cx - 0.22f, 0.44f, cz - 0.22f),
          glm::vec3(cx + 0.22f, 0.48f, cz + 0.22f));
      int k = 0;
      for (float x : {cx - 0.2f, cx + 0.16f}) {
        for (float z : {cz - 0.2f, cz + 0.16f}) {
          box(name + "_leg_" + std::to_string(++k), beech, glm::vec3(x, 0.0f, z),
              glm::vec3(x + 0.04f, 0.44f, z + 0.04f), false);
        }
      }
      // The backrest on the side away from the table.
      const float bz = cz < 2.0f ? cz - 0.22f : cz + 0.18f;
      box(name + "_back", beech, glm::vec3(cx - 0.22f, 0.48f, bz),
          glm::vec3(cx + 0.22f, 0.95f, bz + 0.04f));
    }
  }

  // Under the table: a ball and a crate, in the table's and the chairs' shadows.
  const int rubber = add_material(&scene, "rubber", glm::vec3(0.7f, 0.1f, 0.08f));
  const int pine = add_material(&scene, "pine", glm::vec3(0.5f, 0.4f, 0.25f));
  sphere("ball", rubber, glm::vec3(2.3f, 0.15f, 2.05f), 0.15f);
  box("crate", pine, glm::vec3(2.75f, 0.0f, 1.75f), glm::vec3(3.05f, 0.3f, 2.05f), false);

  // On the table.
  const int porcelain = add_material(&scene, "porcelain", glm::vec3(0.78f, 0.74f, 0.66f));
  const int orange = add_material(&scene, "orange", glm::vec3(0.8f, 0.4f, 0.05f));
  const int apple = add_material(&scene, "apple", glm::vec3(0.3f, 0.6f, 0.1f));
  const int glaze = add_material(&scene, "blue_glaze", glm::vec3(0.12f, 0.22f, 0.55f));
  TeapotPlacement teapot;
  teapot.base_centre = glm::vec3(2.25f, 0.76f, 1.9f);
  teapot.height = 0.2f;
  teapot.yaw = 0.6f;
  s.push_back(make_teapot("teapot", porcelain, teapot_n, teapot));
  sphere("fruit_1", orange, glm::vec3(2.85f, 0.805f, 2.15f), 0.045f);
  sphere("fruit_2", apple, glm::vec3(2.96f, 0.805f, 2.2f), 0.045f);
  sphere("fruit_3", orange, glm::vec3(2.9f, 0.805f, 2.05f), 0.045f);
  cylinder("cup_1", porcelain, glm::vec3(2.6f, 0.76f, 2.25f), 0.04f, 0.09f);
  cylinder("cup_2", porcelain, glm::vec3(2.0f, 0.76f, 1.7f), 0.04f, 0.09f);
  cylinder("vase", glaze, glm::vec3(3.05f, 0.76f, 1.75f), 0.06f, 0.25f);

  // The bookshelf against the left wall, full of books.
  const int walnut = add_material(&scene, "walnut", glm::vec3(0.3f, 0.2f, 0.12f));
  box("shelf_side_1", walnut, glm::vec3(0.02f, 0.0f, 0.8f), glm::vec3(0.37f, 2.0f, 0.83f), false);
  box("shelf_side_2", walnut, glm::vec3(0.02f, 0.0f, 1.97f), glm::vec3(0.37f, 2.0f, 2.0f), false);
  box("shelf_back", walnut, glm::vec3(0.02f, 0.0f, 0.83f), glm::vec3(0.04f, 2.0f, 1.97f), false);
  for (int k = 0; k < 6; ++k) {
    const float y = k < 5 ? 0.4f * k : 1.97f;
    box("shelf_board_" + std::to_string(k + 1), walnut, glm::vec3(0.04f, y, 0.83f),
        glm::vec3(0.37f, y + 0.03f, 1.97f), k > 0);
  }
  const glm::vec3 book_colours[] = {{0.55f, 0.1f, 0.1f}, {0.1f, 0.2f, 0.45f}, {0.15f, 0.4f, 0.2f},
                                    {0.7f, 0.6f, 0.35f}, {0.2f, 0.2f, 0.22f}, {0.6f, 0.35f, 0.5f}};
  int book_materials[6];
  for (int k = 0; k < 6; ++k) {
    book_materials[k] = add_material(&scene, "book_" + std::to_string(k + 1), book_colours[k]);
  }
  Sequence random(20240601u);
  int book = 0;
  for (int shelf = 0; shelf < 5; ++shelf) {
    const float y = 0.4f * shelf + 0.03f;
    float z = 0.85f;
    for (;;) {
      const float thickness = random.uniform(0.025f, 0.06f);
      const float height = random.uniform(0.2f, 0.33f);
      const float depth = random.uniform(0.2f, 0.3f);
      const int colour = static_cast<int>(random.uniform(0.0f, 5.999f));
      if (z + thickness > 1.95f) break;
      if (random.uniform(0.0f, 1.0f) < 0.08f) {  // now and then a gap
        z += thickness;
        continue;
      }
      box("book_" + std::to_string(++book), book_materials[colour], glm::vec3(0.06f, y, z),
          glm::vec3(0.06f + depth, y + height, z + thickness), false);
      z += thickness + 0.002f;
    }
  }
  const int brass = add_material(&scene, "brass", glm::vec3(0.6f, 0.5f, 0.25f));
  const int globe_blue = add_material(&scene, "globe", glm::vec3(0.2f, 0.4f, 0.6f));
  cylinder("globe_stand", brass, glm::vec3(0.2f, 2.0f, 1.4f), 0.05f, 0.08f);
  sphere("globe", globe_blue, glm::vec3(0.2f, 2.2f, 1.4f), 0.12f);

  // The sofa against the right wall, a rug before it.
  const int velvet = add_material(&scene, "velvet", glm::vec3(0.15f, 0.25f, 0.55f));
  const int wool = add_material(&scene, "wool", glm::vec3(0.5f, 0.15f, 0.15f));
  box("sofa_base", velvet, glm::vec3(4.1f, 0.0f, 1.2f), glm::vec3(4.95f, 0.42f, 3.0f), false);
  box("sofa_back", velvet, glm::vec3(4.75f, 0.42f, 1.2f), glm::vec3(4.95f, 0.9f, 3.0f));
  box("sofa_arm_1", velvet, glm::vec3(4.1f, 0.42f, 1.2f), glm::vec3(4.75f, 0.62f, 1.4f));
  box("sofa_arm_2", velvet, glm::vec3(4.1f, 0.42f, 2.8f), glm::vec3(4.75f, 0.62f, 3.0f));
  for (int k = 0; k < 3; ++k) {
    const float z0 = 1.4f + 0.4667f * k;
    box("sofa_cushion_" + std::to_string(k + 1), velvet, glm::vec3(4.15f, 0.42f, z0 + 0.005f),
        glm::vec3(4.73f, 0.52f, z0 + 0.4617f));
  }
  box("rug", wool, glm::vec3(3.4f, 0.0f, 1.3f), glm::vec3(4.05f, 0.01f, 2.9f), false);

  // The sideboard against the back wall with a screen on it.
  const int lacquer = add_material(&scene, "lacquer", glm::vec3(0.6f, 0.6f, 0.62f));
  const int screen = add_material(&scene, "screen", glm::vec3(0.04f, 0.04f, 0.05f));
  box("sideboard", lacquer, glm::vec3(1.5f, 0.0f, 0.02f), glm::vec3(3.5f, 0.8f, 0.47f), false);
  box("screen", screen, glm::vec3(2.0f, 0.8f, 0.15f), glm::vec3(3.0f, 1.4f, 0.2f));

  // A floor lamp (switched off) in the corner and a plant in the other.
  const int steel = add_material(&scene, "steel", glm::vec3(0.5f, 0.5f, 0.52f));
  const int shade = add_material(&scene, "lampshade", glm::vec3(0.8f, 0.75f, 0.6f));
  const int terracotta = add_material(&scene, "terracotta", glm::vec3(0.6f, 0.3f, 0.2f));
  const int leaves = add_material(&scene, "leaves", glm::vec3(0.1f, 0.4f, 0.1f));
  cylinder("lamp_base", steel, glm::vec3(4.6f, 0.0f, 0.4f), 0.15f, 0.03f);
  cylinder("lamp_pole", steel, glm::vec3(4.6f, 0.03f, 0.4f), 0.015f, 1.47f);
  sphere("lamp_shade", shade, glm::vec3(4.6f, 1.68f, 0.4f), 0.18f);
  cylinder("plant_pot", terracotta, glm::vec3(0.5f, 0.0f, 3.5f), 0.15f, 0.3f);
  sphere("plant", leaves, glm::vec3(0.5f, 0.52f, 3.5f), 0.25f);

  add_camera(&scene, glm::vec3(4.5f, 1.65f, 3.75f), glm::vec3(2.3f, 0.6f, 1.5f),
             static_cast<float>(kPi / 3.0));
  return scene;
}

Scene make_object_grid(std::size_t target_triangles) {
  constexpr std::size_t kBoxTriangles = 12;
  constexpr float kCell = 0.3f, kMargin = 0.3f;
  const double budget = target_triangles > kBoxTriangles
                            ? static_cast<double>(target_triangles - kBoxTriangles)
                            : 0.0;
  // About 4000 triangles an object: a 16 x 16 grid for a million.
  const int g = std::clamp(static_cast<int>(std::lround(std::sqrt(budget / 4000.0))), 1, 4096);

  Scene scene;
  scene.source = "generated:object-grid";
  const float w = g * kCell + 2.0f * kMargin;
  const float h = std::max(1.0f, 0.5f * w);
  add_open_box(&scene, w, h, w, 0.3f * w);
  const glm::vec3 palette[] = {
      {0.7f, 0.7f, 0.72f}, {0.75f, 0.55f, 0.3f}, {0.3f, 0.45f, 0.65f}, {0.6f, 0.25f, 0.2f}};
  int materials[4];
  for (int k = 0; k < 4; ++k) {
    materials[k] = add_material(&scene, "object_" + std::to_string(k + 1), palette[k]);
  }

  std::map<int, TeapotMesh> teapots;  // one tessellation each, placed many times
  const int count = g * g;
  scene.surfaces.reserve(scene.surfaces.size() + count);
  double remaining = budget;
  for (int index = 0; index < count; ++index) {
    const int row = index / g, col = index % g;
    const glm::vec3 centre(-0.5f * g * kCell + (col + 0.5f) * kCell, 0.0f,
                           -w + kMargin + (row + 0.5f) * kCell);
    const double share = remaining / (count - index);
    const int material = materials[index % 4];
    const std::string place = std::to_string(row) + "_" + std::to_string(col);
    std::size_t made = 0;
    // A checkerboard of teapots and spheres; the last object, a sphere, takes up the rounding.
    if ((row + col) % 2 == 1) {
      const int n = teapot_tessellation_for(share);
      auto it = teapots.find(n);
      if (it == teapots.end()) it = teapots.emplace(n, tessellate_teapot(n)).first;
      TeapotPlacement placement;
      placement.base_centre = centre + glm::vec3(0.0f, 0.001f, 0.0f);
      placement.height = 0.16f;
      placement.yaw = static_cast<float>(std::fmod(0.7 * index, 2.0 * kPi));
      scene.surfaces.push_back(place_teapot(it->second, "teapot_" + place, material, placement));
      made = scene.surfaces.back().triangles.size();
    } else {
      int segments = sphere_segments_for(share), bands = segments;
      if (index + 1 == count) {
        // The last object takes up the rounding: bands and segments a little apart hit the
        // remaining budget closer than a round sphere can.
        const int around = segments;
        for (int n = std::max(3, around - 3); n <= around + 3; ++n) {
          for (int m = std::max(2, around - 3); m <= around + 3; ++m) {
            const auto error = [&](int a, int b) {
              return std::abs(static_cast<double>(uv_sphere_triangle_count(a, b)) - share);
            };
            if (error(n, m) < error(segments, bands)) {
              segments = n;
              bands = m;
            }
          }
        }
      }
      scene.surfaces.push_back(make_uv_sphere("sphere_" + place, material,
                                              centre + glm::vec3(0.0f, 0.1f, 0.0f), 0.1f, segments,
                                              bands));
      made = scene.surfaces.back().triangles.size();
    }
    remaining = std::max(0.0, remaining - static_cast<double>(made));
  }
  add_camera(&scene, glm::vec3(0.0f, 0.5f * w, 0.25f * w), glm::vec3(0.0f, 0.0f, -0.45f * w),
             static_cast<float>(50.0 * kPi / 180.0));
  return scene;
}

}  // namespace radlab
