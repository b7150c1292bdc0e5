// The scenes radlab ships (assets/) and three real-world Khronos samples (tests/data) load as
// their sources describe.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "scene/csg/csg.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/gltf_builder.h"
#include "scene/material.h"
#include "scene/scene.h"

namespace radlab {
namespace {

using gltf_test::vec3_near;

std::string asset(const std::string& name) { return std::string(RADLAB_ASSETS_DIR) + "/" + name; }
std::string sample(const std::string& name) {
  return std::string(RADLAB_TEST_DATA_DIR) + "/" + name;
}

// Loads a file that must load cleanly.
Scene load_clean(const std::string& path) {
  std::vector<std::string> warnings;
  Scene scene = load_gltf(path, &warnings);
  EXPECT_TRUE(warnings.empty()) << path << gltf_test::joined(warnings);
  return scene;
}

const Surface& asset_surface(const Scene& scene, const std::string& name) {
  const Surface* s = gltf_test::find_surface(scene, name);
  if (s == nullptr) throw std::runtime_error("no surface " + name);
  return *s;
}

const Material& material_of(const Scene& scene, const std::string& name) {
  return scene.materials.at(asset_surface(scene, name).material);
}

::testing::AssertionResult relative_near(glm::vec3 actual, glm::vec3 expected, float rel) {
  return vec3_near(actual, expected, rel * glm::length(expected));
}

// Signed volume of a closed triangle mesh (divergence theorem); negative when it faces inwards.
double signed_volume(const Scene& scene) {
  double v = 0.0;
  for (const Surface& s : scene.surfaces) {
    for (const glm::uvec3& t : s.triangles) {
      const glm::dvec3 a = s.positions[t.x], b = s.positions[t.y], c = s.positions[t.z];
      v += glm::dot(a, glm::cross(b, c)) / 6.0;
    }
  }
  return v;
}

TEST(CornellBoxAsset, HasTheMeasuredSurfacesAndCamera) {
  const Scene scene = load_clean(asset("cornell_box.gltf"));
  EXPECT_EQ(gltf_test::surface_names(scene),
            (std::vector<std::string>{"light", "floor", "ceiling", "back_wall", "green_wall",
                                      "red_wall", "short_block", "tall_block"}));
  ASSERT_EQ(scene.cameras.size(), 1u);
  const Camera& c = scene.cameras[0];
  EXPECT_TRUE(vec3_near(c.eye, glm::vec3(0.278f, 0.273f, -0.8f), 1e-6f));
  EXPECT_NEAR(c.yfov, 2.0 * std::atan(0.0125 / 0.035), 1e-6);
  EXPECT_TRUE(vec3_near(glm::normalize(c.target - c.eye), glm::vec3(0, 0, 1), 1e-6f));
  EXPECT_TRUE(vec3_near(c.up, glm::vec3(0, 1, 0), 1e-6f));
  // The target sits at the depth of the box's centre (z = 0.2796 m).
  EXPECT_NEAR(c.target.z, 0.2796f, 1e-4f);
  EXPECT_TRUE(scene.lights.empty());
}

TEST(CornellBoxAsset, MaterialsMatchTheReference) {
  const Scene scene = load_clean(asset("cornell_box.gltf"));
  const Material& light = material_of(scene, "light");
  // emissiveFactor (1, 0.760716, 0.367302) × emissive strength 18.387.
  EXPECT_TRUE(relative_near(light.emission, glm::vec3(18.387f, 13.9873f, 6.75357f), 1e-3f));
  EXPECT_TRUE(light.emits());
  for (const char* name : {"floor", "ceiling", "back_wall", "short_block", "tall_block"}) {
    SCOPED_TRACE(name);
    const Material& white = material_of(scene, name);
    EXPECT_EQ(white.name, "white");
    EXPECT_TRUE(vec3_near(white.reflectance, glm::vec3(0.885809f, 0.698859f, 0.666422f), 1e-6f));
    EXPECT_FALSE(white.emits());
  }
  EXPECT_TRUE(vec3_near(material_of(scene, "red_wall").reflectance,
                        glm::vec3(0.570068f, 0.0430135f, 0.0443706f), 1e-6f));
  EXPECT_TRUE(vec3_near(material_of(scene, "green_wall").reflectance,
                        glm::vec3(0.105421f, 0.37798f, 0.076425f), 1e-6f));
}

TEST(CornellBoxAsset, GeometryMatchesTheReference) {
  const Scene scene = load_clean(asset("cornell_box.gltf"));
  for (const glm::vec3& n : asset_surface(scene, "light").normals) {
    EXPECT_TRUE(vec3_near(n, glm::vec3(0, -1, 0), 1e-6f));
  }
  // The floor quad (552.8,0,0) (0,0,0) (0,0,559.2) (549.6,0,559.2) mm is a trapezoid with
  // parallel sides 552.8 and 549.6 mm, 559.2 mm apart.
  const double floor_area = 0.5 * (0.5528 + 0.5496) * 0.5592;
  EXPECT_NEAR(surface_area(asset_surface(scene, "floor")), floor_area, 1e-6 * floor_area);
  // The light: 130 × 105 mm; five block faces each.
  EXPECT_NEAR(surface_area(asset_surface(scene, "light")), 0.130 * 0.105, 1e-8);
  EXPECT_EQ(asset_surface(scene, "short_block").triangles.size(), 10u);
  EXPECT_EQ(asset_surface(scene, "tall_block").triangles.size(), 10u);
  const Bounds b = scene_bounds(scene);
  EXPECT_TRUE(vec3_near(b.min, glm::vec3(0, 0, 0), 1e-7f));
  EXPECT_TRUE(vec3_near(b.max, glm::vec3(0.556f, 0.5488f, 0.5592f), 1e-6f));
  // Every room surface faces the middle of the room.
  const glm::vec3 centre = b.center();
  for (const char* name : {"floor", "ceiling", "back_wall", "green_wall", "red_wall"}) {
    const Surface& s = asset_surface(scene, name);
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
      const glm::vec3 towards = centre - s.positions[s.triangles[t].x];
      EXPECT_GT(glm::dot(gltf_test::geometric_normal(s, t), towards), 0.0f) << name << " " << t;
    }
  }
}

TEST(FurnaceAsset, IsAClosedInwardFacingGreyEmitter) {
  const Scene scene = load_clean(asset("furnace.gltf"));
  ASSERT_EQ(scene.surfaces.size(), 6u);
  // Closed: every directed edge is matched by its reverse in some other (or the same) surface.
  std::map<std::tuple<float, float, float, float, float, float>, int> edges;
  for (const Surface& s : scene.surfaces) {
    EXPECT_EQ(scene.materials.at(s.material).reflectance, glm::vec3(0.5f)) << s.name;
    EXPECT_EQ(scene.materials.at(s.material).emission, glm::vec3(1.0f)) << s.name;
    for (const glm::uvec3& t : s.triangles) {
      const unsigned v[3] = {t.x, t.y, t.z};
      for (int k = 0; k < 3; ++k) {
        const glm::vec3 a = s.positions[v[k]], b = s.positions[v[(k + 1) % 3]];
        ++edges[{a.x, a.y, a.z, b.x, b.y, b.z}];
      }
    }
  }
  for (const auto& [e, count] : edges) {
    const auto [ax, ay, az, bx, by, bz] = e;
    auto reverse = edges.find({bx, by, bz, ax, ay, az});
    EXPECT_EQ(count, 1);
    EXPECT_TRUE(reverse != edges.end() && reverse->second == 1)
        << "open edge (" << ax << ", " << ay << ", " << az << ") -> (" << bx << ", " << by << ", "
        << bz << ")";
  }
  EXPECT_NEAR(signed_volume(scene), -1.0, 1e-9);  // the unit cube, faces pointing in
  ASSERT_EQ(scene.cameras.size(), 1u);
  EXPECT_TRUE(vec3_near(scene.cameras[0].eye, glm::vec3(0.5f, 0.5f, 0.05f), 1e-7f));
}

TEST(AnalyticAssets, CarryTheirClosedFormRadianceInNodeExtras) {
  std::vector<std::string> warnings;
  const Scene plates = load_gltf(asset("parallel_plates.gltf"), &warnings);
  ASSERT_EQ(plates.surfaces.size(), 2u);
  for (const Surface& s : plates.surfaces) {
    ASSERT_TRUE(s.analytic_radiance.has_value()) << s.name;
    // Howell C-11, X = Y = 1: F = 0.1998243; ρ = 0.5; the emitter's radiance is 1.
    const float expected = s.name == "receiver" ? 0.5f * 0.1998243f : 1.0f;
    EXPECT_FLOAT_EQ(s.analytic_radiance->x, expected) << s.name;
  }
  const Scene furnace = load_gltf(asset("furnace.gltf"), &warnings);
  for (const Surface& s : furnace.surfaces) {
    ASSERT_TRUE(s.analytic_radiance.has_value());
    EXPECT_FLOAT_EQ(s.analytic_radiance->y, 2.0f);  // Le / (1 − ρ) = 1 / 0.5
  }
  const Scene cornell = load_gltf(asset("cornell_box.gltf"), &warnings);
  for (const Surface& s : cornell.surfaces) EXPECT_FALSE(s.analytic_radiance.has_value());
}

TEST(CornellMirrorGlassAsset, MirrorAndGlassHaveNoDiffuseReflectance) {
  const Scene scene = load_clean(asset("cornell_mirror_glass.gltf"));
  const Material& mirror = material_of(scene, "tall_block");
  EXPECT_EQ(mirror.name, "mirror");
  EXPECT_EQ(mirror.metallic, 1.0f);
  EXPECT_EQ(mirror.roughness, 0.0f);
  EXPECT_EQ(mirror.reflectance, glm::vec3(0.0f));
  const Material& glass = material_of(scene, "glass_sphere");
  EXPECT_EQ(glass.name, "glass");
  EXPECT_EQ(glass.transmission, 1.0f);
  EXPECT_FLOAT_EQ(glass.ior, 1.5f);
  EXPECT_EQ(glass.reflectance, glm::vec3(0.0f));
  // The sphere rests on the short block's top (y = 0.165 m) and is 0.18 m across.
  const Surface& sphere = asset_surface(scene, "glass_sphere");
  float lo = 1e9f, hi = -1e9f;
  for (const glm::vec3& p : sphere.positions) {
    lo = std::min(lo, p.y);
    hi = std::max(hi, p.y);
  }
  EXPECT_NEAR(lo, 0.165f, 1e-6f);
  EXPECT_NEAR(hi, 0.345f, 1e-6f);
}

// The die and the lens are CSG solids (extras.radlab.csg): the die's faces carry its pips (1 to 6,
// opposite faces adding up to seven), the lens is glass and as thick as two 25 cm spheres
// 2.4 cm apart leave it.
TEST(CornellCsgAsset, HasADieWithTwentyOnePipsAndAGlassLens) {
  const Scene scene = load_clean(asset("cornell_csg.gltf"));
  ASSERT_EQ(scene.csg_solids.size(), 2u);
  const CsgSolid& die = scene.csg_solids[0];
  const CsgSolid& lens = scene.csg_solids[1];
  EXPECT_EQ(die.name, "die");
  EXPECT_EQ(lens.name, "lens");
  const auto pips = std::count_if(die.primitives.begin(), die.primitives.end(), [&](const auto& p) {
    return scene.materials.at(p.material).name == "pips";
  });
  EXPECT_EQ(pips, 21);
  // The die's centre is solid, the centre of its top face (the one pip) is dimpled.
  const glm::vec3 centre = glm::vec3(die.to_local * glm::vec4(0.186f, 0.205f, 0.169f, 1.0f));
  EXPECT_TRUE(csg_contains(die, centre));
  EXPECT_FALSE(csg_contains(die, centre + glm::vec3(0.0f, 0.48f, 0.0f)));
  EXPECT_TRUE(csg_contains(die, centre + glm::vec3(0.25f, 0.48f, 0.0f)));
  // The lens: solid on its axis to ±1.2 cm, hollow past; glass.
  const glm::vec3 axis = glm::vec3(lens.to_local * glm::vec4(0.40f, 0.0785f, 0.16f, 1.0f));
  EXPECT_TRUE(csg_contains(lens, axis + glm::vec3(0.0f, 0.0f, 0.0115f)));
  EXPECT_FALSE(csg_contains(lens, axis + glm::vec3(0.0f, 0.0f, 0.0125f)));
  for (const Surface& s : scene.surfaces) {
    if (s.csg_solid != 1) continue;
    EXPECT_EQ(scene.materials.at(s.material).transmission, 1.0f);
    EXPECT_FALSE(s.triangles.empty());  // the tessellation radiosity meshes
  }
}

// KHR_materials_diffuse_transmission as its spec splits the paper's diffuse light: ρ = base ×
// (1 − 0.6), τ = 0.6 × the transmission colour (no base colour in it); the shade's five faces
// turn their fronts out, away from the light they hang round.
TEST(CornellLampshadeAsset, PaperReflectsAndTransmitsAsTheExtensionSplitsIt) {
  const Scene scene = load_clean(asset("cornell_lampshade.gltf"));
  const Material& paper = material_of(scene, "lampshade");
  EXPECT_EQ(paper.name, "paper");
  EXPECT_TRUE(relative_near(paper.reflectance, 0.4f * glm::vec3(0.9f, 0.88f, 0.82f), 1e-6f));
  EXPECT_TRUE(relative_near(paper.transmittance, 0.6f * glm::vec3(1.0f, 0.82f, 0.55f), 1e-6f));
  const Surface& shade = asset_surface(scene, "lampshade");
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const glm::vec3& p : shade.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
  const glm::vec3 centre = 0.5f * (lo + hi);
  ASSERT_EQ(shade.triangles.size(), 10u);
  for (const glm::uvec3& t : shade.triangles) {
    const glm::vec3 a = shade.positions[t.x], b = shade.positions[t.y], c = shade.positions[t.z];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - a), (a + b + c) / 3.0f - centre), 0.0f);
  }
  EXPECT_NEAR(hi.y, 0.5488f, 1e-4f);  // hung from the ceiling
}

TEST(KhronosSamples, BoxAppliesItsRootNodeMatrix) {
  const Scene box = load_clean(sample("Box.gltf"));
  ASSERT_EQ(box.surfaces.size(), 1u);
  const Surface& s = box.surfaces[0];
  EXPECT_EQ(s.name, "node1");
  EXPECT_EQ(s.triangles.size(), 12u);
  EXPECT_EQ(s.positions.size(), 24u);
  EXPECT_TRUE(vec3_near(box.materials.at(s.material).base_color, glm::vec3(0.8f, 0, 0), 1e-7f));
  const Bounds b = scene_bounds(box);
  EXPECT_TRUE(vec3_near(b.min, glm::vec3(-0.5f), 0.0f));
  EXPECT_TRUE(vec3_near(b.max, glm::vec3(0.5f), 0.0f));

  // The same file with an identity root matrix: the −90° turn about x maps (x, y, z) to
  // (x, z, −y), vertex by vertex, normals too.
  nlohmann::json doc = nlohmann::json::parse(gltf_test::read_file(sample("Box.gltf")));
  doc["nodes"][0]["matrix"] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  const std::string unturned_path = gltf_test::fresh_test_dir() + "/Box_unturned.gltf";
  gltf_test::write_file(unturned_path, doc.dump());
  const Scene unturned = load_clean(unturned_path);
  ASSERT_EQ(unturned.surfaces.size(), 1u);
  const Surface& u = unturned.surfaces[0];
  ASSERT_EQ(u.positions.size(), s.positions.size());
  for (std::size_t i = 0; i < u.positions.size(); ++i) {
    const glm::vec3 p = u.positions[i], n = u.normals[i];
    EXPECT_TRUE(vec3_near(s.positions[i], glm::vec3(p.x, p.z, -p.y), 1e-7f)) << i;
    EXPECT_TRUE(vec3_near(s.normals[i], glm::vec3(n.x, n.z, -n.y), 1e-7f)) << i;
  }
  EXPECT_EQ(s.triangles, u.triangles);  // a rotation keeps the winding
}

TEST(KhronosSamples, CamerasLoadsItsPerspectiveCameraAndDefaultMaterial) {
  std::vector<std::string> warnings;
  const Scene scene = load_gltf(sample("Cameras.gltf"), &warnings);
  ASSERT_EQ(warnings.size(), 1u) << gltf_test::joined(warnings);
  EXPECT_CONTAINS(warnings[0], "orthographic");
  EXPECT_CONTAINS(warnings[0], "skipped");

  ASSERT_EQ(scene.cameras.size(), 1u);
  const Camera& c = scene.cameras[0];
  EXPECT_EQ(c.eye, glm::vec3(0.5f, 0.5f, 3.0f));
  EXPECT_FLOAT_EQ(c.yfov, 0.7f);
  EXPECT_TRUE(vec3_near(glm::normalize(c.target - c.eye), glm::vec3(0, 0, -1), 1e-6f));

  ASSERT_EQ(scene.surfaces.size(), 1u);
  const Surface& s = scene.surfaces[0];
  const Material& m = scene.materials.at(s.material);
  EXPECT_EQ(m.metallic, 1.0f);
  EXPECT_EQ(m.base_color, glm::vec3(1.0f));
  EXPECT_EQ(m.reflectance, glm::vec3(0.0f));
  // No NORMAL: flat normals, the unit square's +z turned by the node's quaternion (≈ −45°
  // about x).
  const glm::quat q = glm::normalize(glm::quat(0.924f, -0.383f, 0.0f, 0.0f));
  const glm::vec3 expected = q * glm::vec3(0, 0, 1);
  EXPECT_GT(expected.y, 0.7f);
  ASSERT_EQ(s.triangles.size(), 2u);
  ASSERT_EQ(s.positions.size(), 6u);
  for (const glm::vec3& n : s.normals) EXPECT_TRUE(vec3_near(n, expected, 1e-6f));
  EXPECT_NEAR(surface_area(s), 1.0, 1e-6);
}

TEST(KhronosSamples, SimpleSparseAccessorDisplacesThreeVertices) {
  // Read the expectation from the file itself: the base positions with the sparse values
  // substituted at the sparse indices (SAMPLES.md: three vertices).
  const nlohmann::json doc =
      nlohmann::json::parse(gltf_test::read_file(sample("SimpleSparseAccessor.gltf")));
  const std::string uri = doc["buffers"][0]["uri"];
  const gltf_test::Bytes buffer = gltf_test::base64_decode(uri.substr(uri.find(',') + 1));
  auto view_data = [&](int view) {
    return buffer.data() + doc["bufferViews"][view].value("byteOffset", 0);
  };
  const nlohmann::json& positions = doc["accessors"][1];
  const nlohmann::json& sparse = positions["sparse"];
  ASSERT_EQ(sparse["count"], 3);
  ASSERT_EQ(sparse["indices"]["componentType"], gltf_test::kUnsignedShort);
  std::vector<glm::vec3> expected(positions["count"].get<int>());
  std::memcpy(expected.data(), view_data(positions["bufferView"]), expected.size() * 12);
  std::vector<std::uint16_t> displaced(3);
  std::memcpy(displaced.data(), view_data(sparse["indices"]["bufferView"]), 6);
  std::vector<glm::vec3> values(3);
  std::memcpy(values.data(), view_data(sparse["values"]["bufferView"]), 36);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NE(expected[displaced[k]], values[k]);  // the substitution changes something
    expected[displaced[k]] = values[k];
  }
  std::vector<std::uint16_t> indices(doc["accessors"][0]["count"].get<int>());
  std::memcpy(indices.data(), view_data(doc["accessors"][0]["bufferView"]), indices.size() * 2);

  const Scene scene = load_clean(sample("SimpleSparseAccessor.gltf"));
  ASSERT_EQ(scene.surfaces.size(), 1u);
  const Surface& s = scene.surfaces[0];
  ASSERT_EQ(s.triangles.size(), indices.size() / 3);  // no triangle became degenerate
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    EXPECT_EQ(s.positions[s.triangles[t].x], expected[indices[3 * t]]) << t;
    EXPECT_EQ(s.positions[s.triangles[t].y], expected[indices[3 * t + 1]]) << t;
    EXPECT_EQ(s.positions[s.triangles[t].z], expected[indices[3 * t + 2]]) << t;
  }
  EXPECT_EQ(scene_bounds(scene).max, glm::vec3(6, 4, 0));  // y up to 4 only once displaced
}

}  // namespace
}  // namespace radlab
