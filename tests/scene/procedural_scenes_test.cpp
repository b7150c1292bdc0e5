// The generated test scenes (scene/procedural/procedural_scenes.h): their triangle counts,
// geometry, lights and determinism, and their round trip through write_scene_gltf and load_gltf.

#include "scene/procedural/procedural_scenes.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "core/error.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/gltf/gltf_writer.h"
#include "scene/gltf_builder.h"
#include "scene/material.h"
#include "scene/scene.h"

namespace radlab {
namespace {

using gltf_test::vec3_near;

const Surface& surface(const Scene& scene, const std::string& name) {
  const Surface* s = gltf_test::find_surface(scene, name);
  EXPECT_NE(s, nullptr) << name;
  static const Surface none;
  return s != nullptr ? *s : none;
}

std::vector<std::string> emitter_names(const Scene& scene) {
  std::vector<std::string> names;
  for (const Surface& s : scene.surfaces) {
    if (scene.materials.at(s.material).emits()) names.push_back(s.name);
  }
  return names;
}

// What every generated scene promises: unique names, valid indices, unit normals, triangles
// with area, faces wound as their normals say, reflectance at most 0.8, a camera.
void expect_well_formed(const Scene& scene) {
  SCOPED_TRACE(scene.source);
  EXPECT_EQ(scene.source.rfind("generated:", 0), 0u);
  std::set<std::string> names;
  for (const Surface& s : scene.surfaces) {
    EXPECT_TRUE(names.insert(s.name).second) << "repeated name " << s.name;
    EXPECT_FALSE(s.name.empty());
    ASSERT_GE(s.material, 0);
    ASSERT_LT(static_cast<std::size_t>(s.material), scene.materials.size());
    ASSERT_EQ(s.normals.size(), s.positions.size()) << s.name;
    for (const glm::vec3& n : s.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-5f) << s.name;
    std::size_t agreeing = 0;
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
      const glm::uvec3 tri = s.triangles[t];
      ASSERT_LT(std::max({tri.x, tri.y, tri.z}), s.positions.size()) << s.name;
      const glm::vec3 face = gltf_test::geometric_normal(s, t);
      const glm::vec3 e1 = s.positions[tri.y] - s.positions[tri.x];
      const glm::vec3 e2 = s.positions[tri.z] - s.positions[tri.x];
      const float scale = std::max(glm::dot(e1, e1), glm::dot(e2, e2));
      ASSERT_GT(glm::dot(face, face), 1e-14f * scale * scale) << s.name << " triangle " << t;
      const glm::vec3 mean = s.normals[tri.x] + s.normals[tri.y] + s.normals[tri.z];
      if (glm::dot(face, mean) > 0.0f) ++agreeing;
    }
    EXPECT_EQ(agreeing, s.triangles.size()) << s.name << ": faces wound against their normals";
  }
  for (const Material& m : scene.materials) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_LE(m.reflectance[c], 0.8f) << m.name;
      EXPECT_GE(m.reflectance[c], 0.0f) << m.name;
    }
    EXPECT_EQ(m.reflectance, unclamped_diffuse_reflectance(m)) << m.name;
  }
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_EQ(scene.cameras[0].name, "camera");
  EXPECT_TRUE(scene.lights.empty());
}

// The walls of the open box face its inside; the light faces down, just under the ceiling.
void expect_open_box(const Scene& scene, float width, float height, float light_red = 16.0f) {
  const glm::vec3 centre(0.0f, 0.5f * height, -0.5f * width);
  for (const char* name : {"floor", "ceiling", "back_wall", "left_wall", "right_wall"}) {
    const Surface& s = surface(scene, name);
    ASSERT_EQ(s.triangles.size(), 2u) << name;
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
      EXPECT_GT(glm::dot(s.normals[i], centre - s.positions[i]), 0.0f) << name;
    }
  }
  const Surface& light = surface(scene, "light");
  ASSERT_EQ(light.triangles.size(), 2u);
  for (std::size_t i = 0; i < light.positions.size(); ++i) {
    EXPECT_TRUE(vec3_near(light.normals[i], glm::vec3(0, -1, 0), 1e-6f));
    EXPECT_LT(light.positions[i].y, height);
    EXPECT_GT(light.positions[i].y, 0.99f * height);
  }
  EXPECT_EQ(emitter_names(scene), std::vector<std::string>{"light"});
  const Material& m = scene.materials[light.material];
  EXPECT_NEAR(m.emission.x, light_red, 1e-5f * light_red);
  EXPECT_GT(m.emission.y, 0.6f * light_red);
}

// Surfaces' positions in one list, for comparing two scenes bit for bit.
std::vector<glm::vec3> all_positions(const Scene& scene) {
  std::vector<glm::vec3> out;
  for (const Surface& s : scene.surfaces)
    out.insert(out.end(), s.positions.begin(), s.positions.end());
  return out;
}

TEST(ProceduralScenes, SphereBoxHasTheSphereOnTheFloorOfTheBox) {
  const Scene scene = make_sphere_box(64);
  expect_well_formed(scene);
  expect_open_box(scene, 1.0f, 1.0f);
  EXPECT_EQ(uv_sphere_triangle_count(64), 8064u);
  EXPECT_EQ(triangle_count(scene), 12u + 8064u);
  const Surface& sphere = surface(scene, "sphere");
  EXPECT_EQ(sphere.triangles.size(), 8064u);
  EXPECT_EQ(sphere.positions.size(), 64u * 63u + 2u);  // shared vertices, one a pole
  const Bounds b = scene_bounds(Scene{"", {}, {sphere}, {}, {}});
  EXPECT_NEAR(b.min.y, 0.0f, 1e-6f);  // standing on the floor
  EXPECT_NEAR(b.max.y - b.min.y, 0.5f, 1e-5f);
  // Smooth normals: each points away from the centre.
  const glm::vec3 centre = b.center();
  for (std::size_t i = 0; i < sphere.positions.size(); ++i) {
    EXPECT_TRUE(vec3_near(sphere.normals[i], glm::normalize(sphere.positions[i] - centre), 1e-5f));
  }
  // The camera looks into the open front, from outside.
  const Camera& c = scene.cameras[0];
  EXPECT_GT(c.eye.z, 0.0f);
  EXPECT_TRUE(vec3_near(glm::normalize(c.target - c.eye), glm::vec3(0, 0, -1), 1e-6f));
}

TEST(ProceduralScenes, SphereAreaConvergesToFourPiRSquared) {
  const float r = 0.7f;
  const double exact = 4.0 * M_PI * r * r;
  const double area_64 = surface_area(make_uv_sphere("s", 0, glm::vec3(1, 2, 3), r, 64));
  const double area_256 = surface_area(make_uv_sphere("s", 0, glm::vec3(1, 2, 3), r, 256));
  EXPECT_NEAR(area_64 / exact, 1.0, 0.01);
  EXPECT_NEAR(area_256 / exact, 1.0, 0.001);
  EXPECT_LT(area_64, exact);  // inscribed
  EXPECT_GT(area_256, area_64);
  EXPECT_EQ(make_uv_sphere("s", 0, glm::vec3(0), 1.0f, 1).triangles.size(),
            uv_sphere_triangle_count(3));  // at least 3 segments
}

TEST(ProceduralScenes, TeapotHasTwoTrianglesAQuadButAtItsPoles) {
  for (int n : {2, 3, 7, 10, 16}) {
    const Surface s = make_teapot("teapot", 0, n, {});
    EXPECT_EQ(s.triangles.size(), teapot_triangle_count(n)) << n;
    EXPECT_EQ(teapot_triangle_count(n), 32u * 2u * n * n - 8u * n) << n;
  }
  EXPECT_EQ(teapot_triangle_count(10), 6320u);
  const Scene scene = make_teapot_box(10);
  expect_well_formed(scene);
  expect_open_box(scene, 1.0f, 1.0f);
  EXPECT_EQ(triangle_count(scene), 12u + 6320u);
  // On the floor (1 mm above it), 0.32 m tall, inside the box.
  const Bounds b = scene_bounds(Scene{"", {}, {surface(scene, "teapot")}, {}, {}});
  EXPECT_NEAR(b.min.y, 0.001f, 1e-5f);
  EXPECT_NEAR(b.max.y - b.min.y, 0.32f, 1e-4f);
  EXPECT_GT(b.min.x, -0.5f);
  EXPECT_LT(b.max.x, 0.5f);
  EXPECT_GT(b.min.z, -1.0f);
  EXPECT_LT(b.max.z, 0.0f);
}

// Edges used by one triangle only: with the seams welded, only the teapot's open rims are left.
std::size_t boundary_edges(const Surface& s) {
  std::map<std::pair<unsigned, unsigned>, int> uses;
  for (const glm::uvec3& t : s.triangles) {
    for (auto [a, b] : {std::pair{t.x, t.y}, std::pair{t.y, t.z}, std::pair{t.z, t.x}}) {
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  }
  std::size_t n = 0;
  for (const auto& [edge, count] : uses) n += count == 1;
  return n;
}

TEST(ProceduralScenes, TeapotIsOneWeldedSmoothSurface) {
  const int n = 10;
  TeapotPlacement placement;
  placement.height = 0.28f;
  const Surface s = make_teapot("teapot", 0, n, placement);
  // No two vertices within 1e-6 m, but for the one point where the handle's lower end touches
  // the body, whose normals point apart.
  std::vector<std::size_t> order(s.positions.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return s.positions[a].x < s.positions[b].x; });
  int coincident = 0, creases = 0;
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t j = i + 1; j < order.size(); ++j) {
      const glm::vec3 p = s.positions[order[i]], q = s.positions[order[j]];
      if (q.x - p.x > 1e-6f) break;
      if (glm::distance(p, q) <= 1e-6f) {
        ++coincident;
        if (glm::dot(s.normals[order[i]], s.normals[order[j]]) < 0.0f) ++creases;
      }
    }
  }
  EXPECT_EQ(coincident, 1);
  EXPECT_EQ(creases, 1);
  // Every seam is welded: the open edges are the lid's rim and the body's (4 patches each), the
  // handle's two ends and the spout's two (2 patches each), N edges a patch.
  EXPECT_EQ(boundary_edges(s), static_cast<std::size_t>(16 * n));
  // Smooth normals: unit, and close to the faces around them (the seams are smooth too).
  std::size_t close = 0, total = 0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const glm::vec3 face = glm::normalize(gltf_test::geometric_normal(s, t));
    for (int k = 0; k < 3; ++k) {
      const glm::vec3 normal = s.normals[s.triangles[t][k]];
      EXPECT_NEAR(glm::length(normal), 1.0f, 1e-5f);
      close += glm::dot(face, normal) > 0.7f;
      ++total;
    }
  }
  EXPECT_GT(static_cast<double>(close) / total, 0.99);
}

TEST(ProceduralScenes, FurnishedRoomIsClosedLitTwiceAndFull) {
  const Scene scene = make_furnished_room();
  expect_well_formed(scene);
  const std::size_t triangles = triangle_count(scene);
  EXPECT_GE(triangles, 20000u);
  EXPECT_LE(triangles, 60000u);
  EXPECT_EQ(emitter_names(scene), (std::vector<std::string>{"light_1", "light_2"}));
  EXPECT_GE(scene.surfaces.size(), 100u);  // many separate boxes and objects
  for (const char* name :
       {"floor", "ceiling", "table_top", "teapot", "ball", "crate", "chair_4_back", "book_1",
        "shelf_board_6", "sofa_base", "vase", "lamp_shade"}) {
    EXPECT_NE(gltf_test::find_surface(scene, name), nullptr) << name;
  }
  // Closed: everything inside the room's walls, the camera too.
  const Bounds b = scene_bounds(scene);
  EXPECT_TRUE(vec3_near(b.min, glm::vec3(0.0f), 1e-6f));
  EXPECT_TRUE(vec3_near(b.max, glm::vec3(5.0f, 2.6f, 4.0f), 1e-6f));
  const Camera& c = scene.cameras[0];
  EXPECT_TRUE(glm::all(glm::greaterThan(c.eye, b.min)) && glm::all(glm::lessThan(c.eye, b.max)));
  // The ball and the crate are under the table top.
  const Bounds top = scene_bounds(Scene{"", {}, {surface(scene, "table_top")}, {}, {}});
  for (const char* name : {"ball", "crate"}) {
    const Bounds o = scene_bounds(Scene{"", {}, {surface(scene, name)}, {}, {}});
    EXPECT_LT(o.max.y, top.min.y) << name;
    EXPECT_GT(o.min.x, top.min.x) << name;
    EXPECT_LT(o.max.x, top.max.x) << name;
  }
  // Detail scales the tessellated objects.
  EXPECT_LT(triangle_count(make_furnished_room(1)), triangles / 10);
}

TEST(ProceduralScenes, ObjectGridReachesItsTarget) {
  for (std::size_t target :
       {std::size_t{100}, std::size_t{1000}, std::size_t{10000}, std::size_t{123456}}) {
    const Scene scene = make_object_grid(target);
    const double n = static_cast<double>(triangle_count(scene));
    EXPECT_NEAR(n / target, 1.0, 0.1) << target;
    EXPECT_EQ(emitter_names(scene), std::vector<std::string>{"light"}) << target;
  }
  // The rounding is taken up as the objects are made: close to any target.
  for (double target = 100; target < 300000; target *= 1.6) {
    const auto n = static_cast<double>(triangle_count(make_object_grid(std::size_t(target))));
    EXPECT_NEAR(n / std::size_t(target), 1.0, target < 1000 ? 0.03 : 0.01) << target;
  }
  const Scene small = make_object_grid(20000);
  expect_well_formed(small);
  EXPECT_EQ(make_object_grid(0).surfaces.size(), 7u);  // the box, its light and one sphere
}

TEST(ProceduralScenes, ObjectGridOfAMillionTrianglesIsQuick) {
  const auto start = std::chrono::steady_clock::now();
  const Scene scene = make_object_grid(1'000'000);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double n = static_cast<double>(triangle_count(scene));
  EXPECT_NEAR(n / 1e6, 1.0, 0.1);
  EXPECT_NEAR(n / 1e6, 1.0, 0.01);  // in fact within a per cent
  EXPECT_EQ(emitter_names(scene), std::vector<std::string>{"light"});
  std::size_t teapots = 0, spheres = 0;
  for (const Surface& s : scene.surfaces) {
    teapots += s.name.rfind("teapot_", 0) == 0;
    spheres += s.name.rfind("sphere_", 0) == 0;
  }
  EXPECT_GT(teapots, 50u);
  EXPECT_GT(spheres, 50u);
  EXPECT_LT(seconds, 2.0);  // about 0.03 s in Release
}

TEST(ProceduralScenes, SameArgumentsGiveTheSameScene) {
  EXPECT_EQ(all_positions(make_sphere_box(24)), all_positions(make_sphere_box(24)));
  EXPECT_EQ(all_positions(make_teapot_box(6)), all_positions(make_teapot_box(6)));
  EXPECT_EQ(all_positions(make_furnished_room(2)), all_positions(make_furnished_room(2)));
  const Scene a = make_object_grid(50000), b = make_object_grid(50000);
  EXPECT_EQ(all_positions(a), all_positions(b));
  EXPECT_EQ(gltf_test::surface_names(a), gltf_test::surface_names(b));
}

// `path` holds `scene`: it loads cleanly with the same surfaces, materials and camera.
// Positions equal bit for bit, or within `tolerance` (m) where another build made the file.
void expect_file_holds(const std::string& path, const Scene& scene, float tolerance = 0.0f) {
  SCOPED_TRACE(path);
  std::vector<std::string> warnings;
  const Scene loaded = load_gltf(path, &warnings);
  EXPECT_TRUE(warnings.empty()) << gltf_test::joined(warnings);
  EXPECT_EQ(triangle_count(loaded), triangle_count(scene));
  ASSERT_EQ(gltf_test::surface_names(loaded), gltf_test::surface_names(scene));
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    const Surface& a = scene.surfaces[i];
    const Surface& b = loaded.surfaces[i];
    EXPECT_EQ(b.triangles, a.triangles) << a.name;
    if (tolerance == 0.0f) {
      EXPECT_EQ(b.positions, a.positions) << a.name;
    } else {
      ASSERT_EQ(b.positions.size(), a.positions.size()) << a.name;
      for (std::size_t k = 0; k < a.positions.size(); ++k) {
        ASSERT_TRUE(vec3_near(b.positions[k], a.positions[k], tolerance)) << a.name;
      }
    }
    ASSERT_EQ(b.normals.size(), a.normals.size()) << a.name;
    for (std::size_t k = 0; k < a.normals.size(); ++k) {
      ASSERT_TRUE(vec3_near(b.normals[k], a.normals[k], 1e-6f)) << a.name;
    }
    EXPECT_EQ(b.sphere, a.sphere);
    EXPECT_EQ(loaded.materials.at(b.material).name, scene.materials.at(a.material).name);
  }
  ASSERT_EQ(loaded.materials.size(), scene.materials.size());
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& a = scene.materials[i];
    const Material& b = loaded.materials[i];
    EXPECT_EQ(b.name, a.name);
    EXPECT_EQ(b.base_color, a.base_color) << a.name;
    EXPECT_EQ(b.metallic, a.metallic) << a.name;
    EXPECT_EQ(b.roughness, a.roughness) << a.name;
    EXPECT_EQ(b.reflectance, a.reflectance) << a.name;
    EXPECT_EQ(b.transmission, a.transmission) << a.name;
    EXPECT_FLOAT_EQ(b.ior, a.ior) << a.name;
    EXPECT_FLOAT_EQ(b.dispersion, a.dispersion) << a.name;
    EXPECT_TRUE(vec3_near(b.emission, a.emission, 1e-6f * glm::length(a.emission))) << a.name;
  }
  ASSERT_EQ(loaded.cameras.size(), 1u);
  const Camera& a = scene.cameras[0];
  const Camera& b = loaded.cameras[0];
  EXPECT_EQ(b.name, a.name);
  EXPECT_FLOAT_EQ(b.yfov, a.yfov);
  EXPECT_TRUE(vec3_near(b.eye, a.eye, 1e-6f));
  EXPECT_TRUE(vec3_near(b.target, a.target, 1e-5f));
  EXPECT_TRUE(vec3_near(b.up, a.up, 1e-6f));
}

// A generated scene written and loaded back is the same scene.
void expect_round_trip(const Scene& scene, const std::string& path) {
  write_scene_gltf(scene, path);
  expect_file_holds(path, scene);
}

TEST(ProceduralScenes, GltfRoundTripKeepsTrianglesMaterialsAndCamera) {
  const std::string dir = gltf_test::fresh_test_dir();
  expect_round_trip(make_sphere_box(16), dir + "/sphere_box.glb");
  expect_round_trip(make_teapot_box(4), dir + "/teapot_box.gltf");
  expect_round_trip(make_teapot_box(10), dir + "/teapot_box.glb");
  expect_round_trip(make_furnished_room(2), dir + "/furnished_room.glb");
  expect_round_trip(make_object_grid(30000), dir + "/object_grid.glb");
  // A water sphere: KHR_materials_transmission, _ior and _dispersion.
  Scene water = make_sphere_box(16);
  Material& sphere = water.materials.at(surface(water, "sphere").material);
  sphere.transmission = 1.0f;
  sphere.reflectance = glm::vec3(0.0f);
  sphere.ior = 1.333f;
  sphere.dispersion = 20.0f / 55.7f;
  expect_round_trip(water, dir + "/water_sphere_box.gltf");
  // 32-bit indices past 65535 vertices.
  Scene big = make_sphere_box(300);
  ASSERT_GT(surface(big, "sphere").positions.size(), 65535u);
  expect_round_trip(big, dir + "/big_sphere_box.glb");
}

// assets/ ships what `radlab generate KIND -o assets/KIND.glb` writes (with '_' for '-'): rerun
// it after changing the generator.
TEST(ProceduralScenes, ShippedScenesAreWhatGenerateWrites) {
  const std::string dir = RADLAB_ASSETS_DIR;
  const std::pair<std::string, Scene> shipped[] = {{"sphere_box.glb", make_sphere_box()},
                                                   {"teapot_box.glb", make_teapot_box()},
                                                   {"furnished_room.glb", make_furnished_room()},
                                                   {"occluded_box.glb", make_occluded_box()}};
  for (const auto& [name, scene] : shipped) {
    expect_file_holds(dir + "/" + name, scene, 1e-6f);
    EXPECT_LT(std::filesystem::file_size(dir + "/" + name), 1u << 20) << name;
  }
}

// Strong occlusion: the light hangs over the back room; a point on the front floor sees it only
// through the doorway. Checked with the partition's geometry, ray against its boxes' planes.
TEST(ProceduralScenes, OccludedBoxHidesItsLightBehindThePartition) {
  const Scene scene = make_occluded_box();
  expect_well_formed(scene);
  expect_open_box(scene, 1.0f, 1.0f, 12.0f * 16.0f);  // 12 times the other boxes' light
  EXPECT_EQ(emitter_names(scene), std::vector<std::string>{"light"});
  const Bounds light = scene_bounds(Scene{"", {}, {surface(scene, "light")}, {}, {}});
  EXPECT_LT(light.max.z, -0.51f);  // wholly behind the partition
  EXPECT_NEAR(light.max.x - light.min.x, 0.08f, 1e-5f);
  const Bounds left = scene_bounds(Scene{"", {}, {surface(scene, "partition_left")}, {}, {}});
  const Bounds right = scene_bounds(Scene{"", {}, {surface(scene, "partition_right")}, {}, {}});
  const Bounds lintel = scene_bounds(Scene{"", {}, {surface(scene, "lintel")}, {}, {}});
  // Floor to ceiling but for the doorway.
  EXPECT_NEAR(left.min.x, -0.5f, 1e-6f);
  EXPECT_NEAR(right.max.x, 0.5f, 1e-6f);
  EXPECT_NEAR(left.max.x, lintel.min.x, 1e-6f);
  EXPECT_NEAR(right.min.x, lintel.max.x, 1e-6f);
  EXPECT_NEAR(lintel.max.y, 1.0f, 1e-6f);
  // From a point on the front floor left of the door, the light's centre passes the partition's
  // plane at a height under the lintel only inside the doorway: here it hits the wall.
  const glm::vec3 p(-0.3f, 0.0f, -0.1f), l = light.center();
  const float t = (-0.5f - p.z) / (l.z - p.z);
  const glm::vec3 crossing = p + t * (l - p);
  EXPECT_LT(crossing.x, left.max.x);
  EXPECT_TRUE(surface(scene, "ball").triangles.size() > 100u);
}

TEST(ProceduralScenes, WritingWhereNoFileCanBeThrows) {
  const std::string dir = gltf_test::fresh_test_dir();
  for (const char* name : {"/no/such/folder/x.glb", "/no/such/folder/x.gltf"}) {
    EXPECT_THROW(write_scene_gltf(make_sphere_box(8), dir + name), Error) << name;
  }
}

TEST(ProceduralScenes, GltfRoundTripKeepsExtrasAndLights) {
  Scene scene = make_sphere_box(12);
  scene.surfaces.back().sphere = true;
  scene.surfaces[1].analytic_radiance = glm::vec3(0.25f, 0.5f, 1.0f);
  Light spot;
  spot.name = "spot";
  spot.type = Light::Type::spot;
  spot.position = glm::vec3(0.1f, 0.9f, -0.5f);
  spot.direction = glm::normalize(glm::vec3(0.2f, -1.0f, 0.1f));
  spot.color = glm::vec3(1.0f, 0.5f, 0.25f);
  spot.intensity = 3.0f;
  spot.inner_cone = 0.2f;
  spot.outer_cone = 0.5f;
  scene.lights.push_back(spot);
  scene.materials[0].transmission = 0.5f;
  scene.materials[0].ior = 1.33f;
  scene.materials[0].reflectance = unclamped_diffuse_reflectance(scene.materials[0]);
  const std::string path = gltf_test::fresh_test_dir() + "/extras.gltf";
  write_scene_gltf(scene, path);
  std::vector<std::string> warnings;
  const Scene loaded = load_gltf(path, &warnings);
  EXPECT_TRUE(warnings.empty()) << gltf_test::joined(warnings);
  EXPECT_TRUE(loaded.surfaces.back().sphere);
  ASSERT_TRUE(loaded.surfaces[1].analytic_radiance.has_value());
  EXPECT_EQ(*loaded.surfaces[1].analytic_radiance, glm::vec3(0.25f, 0.5f, 1.0f));
  EXPECT_FLOAT_EQ(loaded.materials[0].transmission, 0.5f);
  EXPECT_FLOAT_EQ(loaded.materials[0].ior, 1.33f);
  ASSERT_EQ(loaded.lights.size(), 1u);
  const Light& l = loaded.lights[0];
  EXPECT_EQ(l.name, "spot");
  EXPECT_EQ(l.type, Light::Type::spot);
  EXPECT_TRUE(vec3_near(l.position, spot.position, 1e-6f));
  EXPECT_TRUE(vec3_near(l.direction, spot.direction, 1e-5f));
  EXPECT_EQ(l.color, spot.color);
  EXPECT_FLOAT_EQ(l.intensity, 3.0f);
  EXPECT_FLOAT_EQ(l.inner_cone, 0.2f);
  EXPECT_FLOAT_EQ(l.outer_cone, 0.5f);
}

}  // namespace
}  // namespace radlab
