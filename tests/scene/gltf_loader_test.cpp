// What the glTF loader accepts and what it makes of it: packagings, index types, vertex
// layouts, node transforms, naming, primitive modes, materials and sparse accessors. Cameras
// and lights are in camera_test.cpp.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/geometric.hpp>

#include "scene/gltf/gltf_loader.h"
#include "scene/gltf_builder.h"
#include "scene/material.h"
#include "scene/scene.h"

namespace radlab {
namespace {

using gltf_test::GltfBuilder;
using gltf_test::kSquare;
using gltf_test::kSquareIndices;
using gltf_test::kSquareNormals;
using gltf_test::kSquareTriangles;
using gltf_test::vec3_near;
using json = nlohmann::json;

class GltfLoaderTest : public ::testing::Test {
 protected:
  Scene load(const GltfBuilder& b) {
    return load_gltf(b.write_embedded(dir_ + "/scene.gltf"), &warnings_);
  }
  // The one surface a test expects, in world space.
  static Surface only_surface(const Scene& scene) {
    EXPECT_EQ(scene.surfaces.size(), 1u);
    if (scene.surfaces.empty()) throw std::runtime_error("no surface");
    return scene.surfaces[0];
  }

  std::string dir_ = gltf_test::fresh_test_dir();
  std::vector<std::string> warnings_;
};

void expect_same_surfaces(const Scene& a, const Scene& b) {
  ASSERT_EQ(a.surfaces.size(), b.surfaces.size());
  for (std::size_t i = 0; i < a.surfaces.size(); ++i) {
    EXPECT_EQ(a.surfaces[i].name, b.surfaces[i].name);
    EXPECT_EQ(a.surfaces[i].material, b.surfaces[i].material);
    EXPECT_EQ(a.surfaces[i].positions, b.surfaces[i].positions);
    EXPECT_EQ(a.surfaces[i].normals, b.surfaces[i].normals);
    EXPECT_EQ(a.surfaces[i].triangles, b.surfaces[i].triangles);
  }
}

TEST_F(GltfLoaderTest, EmbeddedExternalAndGlbGiveTheSameScene) {
  GltfBuilder b;
  const int red =
      b.add_material({{"name", "red"},
                      {"pbrMetallicRoughness",
                       {{"baseColorFactor", {0.5, 0.0, 0.0, 1.0}}, {"metallicFactor", 0.0}}}});
  b.add_triangles(kSquare, kSquareIndices, {{"name", "square"}, {"translation", {1.0, 2.0, 3.0}}},
                  red, kSquareNormals);
  b.add_triangles(kSquare, {0, 1, 2}, {{"name", "half"}}, -1);

  std::vector<std::string> warnings[3];
  const Scene embedded = load_gltf(b.write_embedded(dir_ + "/embedded.gltf"), &warnings[0]);
  const Scene external = load_gltf(b.write_external(dir_ + "/external.gltf"), &warnings[1]);
  const Scene binary = load_gltf(b.write_glb(dir_ + "/binary.glb"), &warnings[2]);
  for (const auto& w : warnings) EXPECT_TRUE(w.empty()) << gltf_test::joined(w);
  // The external file really is read from beside the .gltf.
  const gltf_test::Bytes external_json = gltf_test::read_file(dir_ + "/external.gltf");
  EXPECT_EQ(std::string(external_json.begin(), external_json.end()).find("data:"),
            std::string::npos);

  ASSERT_EQ(embedded.surfaces.size(), 2u);
  const Surface& square = embedded.surfaces[0];
  EXPECT_EQ(square.name, "square");
  EXPECT_EQ(square.positions[2], glm::vec3(2.0f, 3.0f, 3.0f));
  EXPECT_EQ(square.triangles, kSquareTriangles);
  EXPECT_EQ(embedded.materials.at(square.material).name, "red");
  EXPECT_EQ(embedded.materials.at(embedded.surfaces[1].material).name, "default");
  expect_same_surfaces(embedded, external);
  expect_same_surfaces(embedded, binary);
  EXPECT_EQ(binary.materials.size(), embedded.materials.size());
}

TEST_F(GltfLoaderTest, ByteShortAndIntIndicesAndNoIndicesGiveTheSameTriangles) {
  GltfBuilder b;
  const int pos = b.add_positions(kSquare);
  const int nrm = b.add_normals(kSquareNormals);
  const std::vector<glm::vec3> unrolled = {kSquare[0], kSquare[1], kSquare[2],
                                           kSquare[0], kSquare[2], kSquare[3]};
  const int flat_pos = b.add_positions(unrolled);
  const int flat_nrm = b.add_normals(std::vector<glm::vec3>(6, glm::vec3(0, 0, 1)));
  const std::vector<int> index_accessors = {
      b.add_indices(std::vector<std::uint8_t>{0, 1, 2, 0, 2, 3}),
      b.add_indices(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}),
      b.add_indices(std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3})};
  for (std::size_t i = 0; i < index_accessors.size(); ++i) {
    b.add_mesh_node(GltfBuilder::primitive(pos, index_accessors[i], -1, nrm),
                    {{"name", "indexed" + std::to_string(i)}});
  }
  b.add_mesh_node(GltfBuilder::primitive(flat_pos, -1, -1, flat_nrm), {{"name", "unindexed"}});

  const Scene scene = load(b);
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  ASSERT_EQ(scene.surfaces.size(), 4u);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE(scene.surfaces[i].name);
    EXPECT_EQ(scene.surfaces[i].positions, kSquare);
    EXPECT_EQ(scene.surfaces[i].triangles, kSquareTriangles);
  }
  EXPECT_EQ(scene.surfaces[3].positions, unrolled);
  EXPECT_EQ(scene.surfaces[3].triangles,
            (std::vector<glm::uvec3>{glm::uvec3(0, 1, 2), glm::uvec3(3, 4, 5)}));
}

TEST_F(GltfLoaderTest, InterleavedPositionsAndNormalsFollowTheByteStride) {
  // Each vertex: position, then a normal that differs per vertex, 24 bytes apart.
  const std::vector<glm::vec3> normals = {
      {0, 0, 1}, {0, 0.6f, 0.8f}, {0.6f, 0, 0.8f}, {0, -0.6f, 0.8f}};
  std::vector<float> interleaved;
  for (int i = 0; i < 4; ++i) {
    interleaved.insert(interleaved.end(), {kSquare[i].x, kSquare[i].y, kSquare[i].z});
    interleaved.insert(interleaved.end(), {normals[i].x, normals[i].y, normals[i].z});
  }
  GltfBuilder b;
  const int view = b.add_buffer_view(gltf_test::bytes_of(interleaved), 24, gltf_test::kArrayBuffer);
  const int pos = b.add_accessor(view, gltf_test::kFloat, 4, "VEC3", 0);
  const int nrm = b.add_accessor(view, gltf_test::kFloat, 4, "VEC3", 12);
  const int idx = b.add_indices(kSquareIndices);
  b.add_mesh_node(GltfBuilder::primitive(pos, idx, -1, nrm));

  const Surface& s = only_surface(load(b));
  EXPECT_EQ(s.positions, kSquare);
  ASSERT_EQ(s.normals.size(), 4u);
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(vec3_near(s.normals[i], normals[i], 1e-6f)) << i;
}

TEST_F(GltfLoaderTest, NodeMatrixIsColumnMajor) {
  GltfBuilder b;
  // x scaled by 2, y and z swapped, then translated by (5, 6, 7).
  b.add_triangles(kSquare, kSquareIndices,
                  {{"matrix", {2, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 5, 6, 7, 1}}}, -1,
                  kSquareNormals);
  const Surface& s = only_surface(load(b));
  EXPECT_EQ(s.positions[0], glm::vec3(5, 6, 7));
  EXPECT_EQ(s.positions[2], glm::vec3(7, 6, 8));  // (1, 1, 0) -> (2, 0, 1) + t
  EXPECT_TRUE(vec3_near(s.normals[0], glm::vec3(0, 1, 0), 1e-6f));
}

TEST_F(GltfLoaderTest, NodeTrsScalesThenRotatesThenTranslates) {
  GltfBuilder b;
  // 90° about +z: (x, y, z) -> (-y, x, z).
  b.add_triangles({{1, 1, 1}, {2, 1, 1}, {1, 2, 1}}, {0, 1, 2},
                  {{"translation", {10, 20, 30}},
                   {"rotation", {0, 0, gltf_test::kHalfSqrt2, gltf_test::kHalfSqrt2}},
                   {"scale", {2, 3, 4}}});
  const Surface& s = only_surface(load(b));
  // Flat normals, so three vertices in order: scale (2,3,4), rotate, translate.
  ASSERT_EQ(s.positions.size(), 3u);
  EXPECT_TRUE(vec3_near(s.positions[0], glm::vec3(7, 22, 34), 1e-5f));
  EXPECT_TRUE(vec3_near(s.positions[1], glm::vec3(7, 24, 34), 1e-5f));
  EXPECT_TRUE(vec3_near(s.positions[2], glm::vec3(4, 22, 34), 1e-5f));
  EXPECT_TRUE(vec3_near(s.normals[0], glm::vec3(0, 0, 1), 1e-6f));
}

TEST_F(GltfLoaderTest, NormalsTransformByTheInverseTranspose) {
  // A triangle in the plane x + y = 1 with its true normal; stretching x by 2 tilts the plane
  // to x/2 + y = 1, whose normal is along (1/2, 1, 0), not along the stretched (2, 1, 0).
  const glm::vec3 n = glm::normalize(glm::vec3(1, 1, 0));
  GltfBuilder b;
  b.add_triangles({{1, 0, 0}, {0, 1, 0}, {1, 0, 1}}, {0, 1, 2}, {{"scale", {2, 1, 1}}}, -1,
                  {n, n, n});
  const Surface& s = only_surface(load(b));
  const glm::vec3 expected = glm::normalize(glm::vec3(0.5f, 1, 0));
  for (const glm::vec3& normal : s.normals) EXPECT_TRUE(vec3_near(normal, expected, 1e-6f));
  EXPECT_GT(glm::dot(gltf_test::geometric_normal(s, 0), expected), 0.0f);
}

TEST_F(GltfLoaderTest, ChildTransformComposesWithItsParent) {
  GltfBuilder b;
  const int child =
      b.add_triangles(kSquare, kSquareIndices, {{"translation", {0, 1, 0}}}, -1, kSquareNormals);
  b.doc["scenes"][0]["nodes"] = json::array();
  b.add_node(
      {{"translation", {1, 0, 0}}, {"scale", {2, 2, 2}}, {"children", json::array({child})}});
  const Surface& s = only_surface(load(b));
  // parent(child(p)) = 2 (p + (0, 1, 0)) + (1, 0, 0); the other order would give 2p + (1, 1, 0).
  EXPECT_EQ(s.positions[0], glm::vec3(1, 2, 0));
  EXPECT_EQ(s.positions[2], glm::vec3(3, 4, 0));
}

TEST_F(GltfLoaderTest, MirroringNodeFlipsTheWindingBack) {
  GltfBuilder b;
  b.add_triangles(kSquare, kSquareIndices, {{"scale", {-1, 1, 1}}}, -1, kSquareNormals);
  b.add_triangles(kSquare, kSquareIndices, {{"scale", {1, 1, -1}}});  // flat normals
  const Scene scene = load(b);
  ASSERT_EQ(scene.surfaces.size(), 2u);
  for (const Surface& s : scene.surfaces) {
    for (std::size_t t = 0; t < s.triangles.size(); ++t) {
      const glm::vec3 g = gltf_test::geometric_normal(s, t);
      EXPECT_GT(glm::dot(g, s.normals[s.triangles[t].x]), 0.0f) << s.name << " triangle " << t;
    }
  }
  // x mirrored: the normal stays +z and the winding seen from +z stays counter-clockwise.
  EXPECT_EQ(scene.surfaces[0].positions[1], glm::vec3(-1, 0, 0));
  EXPECT_TRUE(vec3_near(scene.surfaces[0].normals[0], glm::vec3(0, 0, 1), 1e-6f));
  EXPECT_GT(gltf_test::geometric_normal(scene.surfaces[0], 0).z, 0.0f);
  // z mirrored, normals computed: the front face now looks down -z.
  EXPECT_TRUE(vec3_near(scene.surfaces[1].normals[0], glm::vec3(0, 0, -1), 1e-6f));
}

TEST_F(GltfLoaderTest, SurfacesAreNamedAfterNodesAndPrimitives) {
  GltfBuilder b;
  const int pos = b.add_positions(kSquare);
  const int idx = b.add_indices(kSquareIndices);
  const int two = b.add_mesh(
      json::array({GltfBuilder::primitive(pos, idx), GltfBuilder::primitive(pos, idx)}), "mesh");
  const int one = b.add_mesh(json::array({GltfBuilder::primitive(pos, idx)}), "ignored_mesh_name");
  b.add_node({{"name", "pair"}, {"mesh", two}});
  b.add_node({{"name", "x"}, {"mesh", one}});
  b.add_node({{"mesh", one}});  // node 2, unnamed
  b.add_node({{"name", "x"}, {"mesh", one}});
  b.add_node({{"name", "x"}, {"mesh", one}});
  const Scene scene = load(b);
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  EXPECT_EQ(gltf_test::surface_names(scene),
            (std::vector<std::string>{"pair/0", "pair/1", "x", "node2", "x#2", "x#3"}));
}

TEST_F(GltfLoaderTest, MissingNormalsBecomeFlatUnitNormals) {
  // Two faces of a tetrahedron that share an edge: shared vertices must be split.
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  GltfBuilder b;
  b.add_triangles(p, {0, 2, 1, 0, 1, 3});
  const Surface& s = only_surface(load(b));
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  ASSERT_EQ(s.triangles.size(), 2u);
  ASSERT_EQ(s.positions.size(), 6u);
  ASSERT_EQ(s.normals.size(), 6u);
  const glm::vec3 expected[2] = {{0, 0, -1}, {0, -1, 0}};
  for (std::size_t t = 0; t < 2; ++t) {
    const glm::uvec3 tri = s.triangles[t];
    for (unsigned v : {tri.x, tri.y, tri.z}) {
      EXPECT_TRUE(vec3_near(s.normals[v], expected[t], 1e-6f)) << "triangle " << t;
    }
    const glm::vec3 g = gltf_test::geometric_normal(s, t);
    EXPECT_NEAR(glm::length(s.normals[tri.x]), 1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(glm::cross(g, s.normals[tri.x])), 0.0f, 1e-6f);
    EXPECT_GT(glm::dot(g, s.normals[tri.x]), 0.0f);
  }
  EXPECT_EQ(s.positions[s.triangles[1].z], p[3]);
}

TEST_F(GltfLoaderTest, NormalsAreNormalisedAndBrokenOnesReplacedByFlatOnes) {
  GltfBuilder b;
  b.add_triangles(kSquare, kSquareIndices, {{"name", "long"}}, -1,
                  std::vector<glm::vec3>(4, glm::vec3(0, 0, 2.5f)));
  b.add_triangles(kSquare, kSquareIndices, {{"name", "broken"}}, -1,
                  {{0, 0, 1}, {0, 0, 0}, {0, 0, 1}, {0, 0, 1}});
  const Scene scene = load(b);
  ASSERT_EQ(scene.surfaces.size(), 2u);
  EXPECT_EQ(scene.surfaces[0].normals, kSquareNormals);
  EXPECT_EQ(scene.surfaces[1].positions.size(), 6u);  // flat: vertices split per triangle
  for (const glm::vec3& n : scene.surfaces[1].normals) {
    EXPECT_TRUE(vec3_near(n, glm::vec3(0, 0, 1), 1e-6f));
  }
  ASSERT_EQ(warnings_.size(), 1u) << gltf_test::joined(warnings_);
  EXPECT_CONTAINS(warnings_[0], "'broken': zero or non-finite normals");
}

// Triangle t, rotated so that its smallest index comes first (winding unchanged).
glm::uvec3 canonical(glm::uvec3 t) {
  while (t.x > t.y || t.x > t.z) t = glm::uvec3(t.y, t.z, t.x);
  return t;
}

TEST_F(GltfLoaderTest, TriangleStripKeepsOneWinding) {
  std::vector<glm::vec3> p;  // a ladder up the y axis: (0, k) and (1, k)
  for (int k = 0; k < 4; ++k) p.insert(p.end(), {{0.0f, float(k), 0.0f}, {1.0f, float(k), 0.0f}});
  GltfBuilder b;
  const int pos = b.add_positions(p);
  const int nrm = b.add_normals(std::vector<glm::vec3>(p.size(), glm::vec3(0, 0, 1)));
  b.add_mesh_node(GltfBuilder::primitive(pos, -1, -1, nrm, gltf_test::kModeTriangleStrip));
  const Surface& s = only_surface(load(b));
  ASSERT_EQ(s.triangles.size(), 6u);
  for (unsigned i = 0; i < 6; ++i) {
    // glTF 2.0 §3.7.2.1: triangle i is (i, i + 1 + i % 2, i + 2 - i % 2).
    EXPECT_EQ(canonical(s.triangles[i]), canonical(glm::uvec3(i, i + 1 + i % 2, i + 2 - i % 2)));
    EXPECT_TRUE(vec3_near(gltf_test::geometric_normal(s, i), glm::vec3(0, 0, 1), 1e-6f)) << i;
  }
  EXPECT_NEAR(surface_area(s), 3.0, 1e-9);
}

TEST_F(GltfLoaderTest, TriangleFanTurnsAboutItsFirstVertex) {
  const std::vector<glm::vec3> p = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {-1, 1, 0}};
  GltfBuilder b;
  const int pos = b.add_positions(p);
  const int nrm = b.add_normals(std::vector<glm::vec3>(p.size(), glm::vec3(0, 0, 1)));
  const int idx = b.add_indices(std::vector<std::uint8_t>{0, 1, 2, 3, 4});
  b.add_mesh_node(GltfBuilder::primitive(pos, idx, -1, nrm, gltf_test::kModeTriangleFan));
  const Surface& s = only_surface(load(b));
  ASSERT_EQ(s.triangles.size(), 3u);
  for (unsigned i = 0; i < 3; ++i) {
    EXPECT_EQ(canonical(s.triangles[i]), glm::uvec3(0, i + 1, i + 2));
    EXPECT_TRUE(vec3_near(gltf_test::geometric_normal(s, i), glm::vec3(0, 0, 1), 1e-6f)) << i;
  }
}

TEST_F(GltfLoaderTest, PointsAndLinesAreSkippedWithAWarning) {
  GltfBuilder b;
  const int pos = b.add_positions(kSquare);
  const int idx = b.add_indices(kSquareIndices);
  b.add_node({{"name", "mixed"},
              {"mesh", b.add_mesh(json::array(
                           {GltfBuilder::primitive(pos, -1, -1, -1, gltf_test::kModePoints),
                            GltfBuilder::primitive(pos, idx, -1, -1, gltf_test::kModeLines),
                            GltfBuilder::primitive(pos, idx)}))}});
  const Scene scene = load(b);
  EXPECT_EQ(gltf_test::surface_names(scene), (std::vector<std::string>{"mixed/2"}));
  ASSERT_EQ(warnings_.size(), 2u) << gltf_test::joined(warnings_);
  EXPECT_CONTAINS(warnings_[0], "points or lines");
  EXPECT_CONTAINS(warnings_[1], "points or lines");
}

TEST_F(GltfLoaderTest, DegenerateTrianglesAreDroppedWithAWarning) {
  GltfBuilder b;
  // Triangle 1 has collinear corners, triangle 2 a repeated one.
  b.add_triangles({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {2, 0, 0}}, {0, 1, 2, 0, 1, 3, 0, 2, 2},
                  {{"name", "thin"}}, -1, {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}});
  const Surface& s = only_surface(load(b));
  EXPECT_EQ(s.triangles, (std::vector<glm::uvec3>{glm::uvec3(0, 1, 2)}));
  ASSERT_EQ(warnings_.size(), 1u) << gltf_test::joined(warnings_);
  EXPECT_CONTAINS(warnings_[0], "'thin'");
  EXPECT_CONTAINS(warnings_[0], "dropped 2 degenerate");
}

TEST_F(GltfLoaderTest, ZeroScaleNodeIsSkippedWithAWarning) {
  GltfBuilder b;
  b.add_triangles(kSquare, kSquareIndices, {{"name", "gone"}, {"scale", {0, 0, 0}}}, -1,
                  kSquareNormals);
  b.add_triangles(kSquare, kSquareIndices, {{"name", "kept"}});
  const Scene scene = load(b);
  EXPECT_EQ(gltf_test::surface_names(scene), (std::vector<std::string>{"kept"}));
  EXPECT_TRUE(gltf_test::any_contains(warnings_, "'gone': no triangle with area"))
      << gltf_test::joined(warnings_);
}

json material_json(const std::string& name, glm::vec3 base, double metallic) {
  return {{"name", name},
          {"pbrMetallicRoughness",
           {{"baseColorFactor", {base.x, base.y, base.z, 1.0}}, {"metallicFactor", metallic}}}};
}

TEST_F(GltfLoaderTest, MaterialSplitsBaseColourIntoDiffuseReflectance) {
  GltfBuilder b;
  json m = material_json("split", {0.8f, 0.4f, 0.2f}, 0.25);
  m["pbrMetallicRoughness"]["roughnessFactor"] = 0.5;
  m["emissiveFactor"] = {0.5, 0.25, 1.0};
  m["extensions"] = {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4.0}}},
                     {"KHR_materials_transmission", {{"transmissionFactor", 0.5}}},
                     {"KHR_materials_ior", {{"ior", 1.3}}}};
  b.doc["extensionsUsed"] = {"KHR_materials_emissive_strength", "KHR_materials_transmission",
                             "KHR_materials_ior"};
  b.add_triangles(kSquare, kSquareIndices, json::object(), b.add_material(m));
  const Scene scene = load(b);
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  ASSERT_EQ(scene.materials.size(), 1u);
  const Material& mat = scene.materials[only_surface(scene).material];
  EXPECT_EQ(mat.name, "split");
  // ρ = base × (1 − metallic) × (1 − transmission) = base × 0.75 × 0.5.
  EXPECT_TRUE(vec3_near(mat.reflectance, glm::vec3(0.3f, 0.15f, 0.075f), 1e-6f));
  EXPECT_EQ(mat.emission, glm::vec3(2.0f, 1.0f, 4.0f));
  EXPECT_TRUE(mat.emits());
  EXPECT_FLOAT_EQ(mat.transmission, 0.5f);
  EXPECT_FLOAT_EQ(mat.ior, 1.3f);
  EXPECT_FLOAT_EQ(mat.metallic, 0.25f);
  EXPECT_FLOAT_EQ(mat.roughness, 0.5f);
  EXPECT_TRUE(vec3_near(mat.base_color, glm::vec3(0.8f, 0.4f, 0.2f), 0.0f));
}

TEST_F(GltfLoaderTest, DispersionIsReadAndDefaultsToNone) {
  GltfBuilder b;
  json water = material_json("water", {1.0f, 1.0f, 1.0f}, 0.0);
  water["extensions"] = {{"KHR_materials_transmission", {{"transmissionFactor", 1.0}}},
                         {"KHR_materials_ior", {{"ior", 1.333}}},
                         {"KHR_materials_dispersion", {{"dispersion", 20.0 / 55.7}}}};
  b.doc["extensionsUsed"] = {"KHR_materials_transmission", "KHR_materials_ior",
                             "KHR_materials_dispersion"};
  b.add_triangles(kSquare, kSquareIndices, json::object(), b.add_material(water));
  b.add_triangles(kSquare, kSquareIndices, json::object(),
                  b.add_material(material_json("plain", {0.5f, 0.5f, 0.5f}, 0.0)));
  const Scene scene = load(b);
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_FLOAT_EQ(scene.materials[0].dispersion, static_cast<float>(20.0 / 55.7));
  EXPECT_EQ(scene.materials[1].dispersion, 0.0f);
}

TEST_F(GltfLoaderTest, ReflectanceAndEmissionOutOfRangeAreClampedWithWarnings) {
  GltfBuilder b;
  json dark = material_json("dark", {0.5f, 0.5f, 0.5f}, 0.0);
  dark["emissiveFactor"] = {-1.0, 0.5, 0.0};
  b.add_triangles(kSquare, kSquareIndices, json::object(),
                  b.add_material(material_json("white", {1.0f, 0.5f, 1.0f}, 0.0)));
  b.add_triangles(kSquare, kSquareIndices, json::object(), b.add_material(dark));
  const Scene scene = load(b);
  EXPECT_EQ(scene.materials.at(0).reflectance, glm::vec3(kMaxReflectance, 0.5f, kMaxReflectance));
  EXPECT_EQ(scene.materials.at(1).emission, glm::vec3(0.0f, 0.5f, 0.0f));
  ASSERT_EQ(warnings_.size(), 2u) << gltf_test::joined(warnings_);
  EXPECT_CONTAINS(warnings_[0], "'white'");
  EXPECT_CONTAINS(warnings_[0], "clamped");
  EXPECT_CONTAINS(warnings_[1], "'dark': negative emission");
}

TEST_F(GltfLoaderTest, PrimitiveWithoutMaterialGetsGltfsDefault) {
  GltfBuilder b;
  b.add_material(material_json("unused", {0.5f, 0.5f, 0.5f}, 0.0));
  b.add_triangles(kSquare, kSquareIndices);
  b.add_triangles(kSquare, kSquareIndices);
  const Scene scene = load(b);
  ASSERT_EQ(scene.surfaces.size(), 2u);
  ASSERT_EQ(scene.materials.size(), 2u);  // glTF material 0 keeps index 0; one default added
  EXPECT_EQ(scene.surfaces[0].material, 1);
  EXPECT_EQ(scene.surfaces[1].material, 1);
  const Material& m = scene.materials[1];
  EXPECT_EQ(m.base_color, glm::vec3(1.0f));
  EXPECT_EQ(m.metallic, 1.0f);
  EXPECT_EQ(m.roughness, 1.0f);
  EXPECT_EQ(m.reflectance, glm::vec3(0.0f));
  EXPECT_FALSE(m.emits());
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
}

TEST_F(GltfLoaderTest, SparseAccessorDisplacesVerticesOfItsBaseView) {
  GltfBuilder b;
  const int pos = b.add_positions(kSquare);
  const int indices = b.add_buffer_view(gltf_test::bytes_of(std::vector<std::uint16_t>{2, 3}));
  const int values = b.add_buffer_view(gltf_test::bytes_of(std::vector<float>{3, 3, 0, 0, 3, 0}));
  b.doc["accessors"][pos]["sparse"] = {
      {"count", 2},
      {"indices", {{"bufferView", indices}, {"componentType", gltf_test::kUnsignedShort}}},
      {"values", {{"bufferView", values}}}};
  b.doc["accessors"][pos]["max"] = {3, 3, 0};
  const int nrm = b.add_normals(kSquareNormals);
  const int idx = b.add_indices(kSquareIndices);
  b.add_mesh_node(GltfBuilder::primitive(pos, idx, -1, nrm));
  const Surface& s = only_surface(load(b));
  EXPECT_EQ(s.positions, (std::vector<glm::vec3>{glm::vec3(0, 0, 0), glm::vec3(1, 0, 0),
                                                 glm::vec3(3, 3, 0), glm::vec3(0, 3, 0)}));
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
}

TEST_F(GltfLoaderTest, SparseAccessorWithoutBaseViewStartsFromZeros) {
  GltfBuilder b;
  const int pos = b.add_accessor(-1, gltf_test::kFloat, 4, "VEC3");
  const int indices = b.add_buffer_view(gltf_test::bytes_of(std::vector<std::uint8_t>{3, 1, 2}));
  const int values =
      b.add_buffer_view(gltf_test::bytes_of(std::vector<float>{0, 1, 0, 1, 0, 0, 1, 1, 0}));
  b.doc["accessors"][pos]["sparse"] = {
      {"count", 3},
      {"indices", {{"bufferView", indices}, {"componentType", gltf_test::kUnsignedByte}}},
      {"values", {{"bufferView", values}}}};
  b.doc["accessors"][pos]["min"] = {0, 0, 0};
  b.doc["accessors"][pos]["max"] = {1, 1, 0};
  const int nrm = b.add_normals(kSquareNormals);
  const int idx = b.add_indices(kSquareIndices);
  b.add_mesh_node(GltfBuilder::primitive(pos, idx, -1, nrm));
  const Surface& s = only_surface(load(b));
  EXPECT_EQ(s.positions, kSquare);
  EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
}

}  // namespace
}  // namespace radlab
