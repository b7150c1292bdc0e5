// Compressed glTF: Draco- and meshopt-compressed files load to the triangles of their
// uncompressed source, and broken compressed data is refused with a one-line error.

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/compressed_gltf.h"
#include "scene/gltf/gltf_loader.h"

namespace radlab {
namespace {

using gltf_test::GltfBuilder;
using json = nlohmann::json;

class GltfCompressionTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  Scene load(const std::string& file) {
    warnings_.clear();
    return load_gltf(file, &warnings_);
  }
  void expect_rejected(const std::string& file, const std::string& fragment) {
    SCOPED_TRACE(file);
    try {
      load_gltf(file, nullptr);
      ADD_FAILURE() << "loaded, expected an error containing \"" << fragment << "\"";
    } catch (const Error& e) {
      EXPECT_EQ(e.subject(), file);
      EXPECT_CONTAINS(std::string(e.what()), fragment);
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
  // The uncompressed source every test compares against.
  Scene plain() {
    GltfBuilder b;
    gltf_test::add_plain_mesh(&b, mesh_, "grid");
    return load(b.write_glb(path("plain.glb")));
  }
  const gltf_test::TestMesh mesh_ = gltf_test::bumpy_grid(8);
  std::string dir_ = gltf_test::fresh_test_dir();
  std::vector<std::string> warnings_;
};

GltfBuilder draco_scene(const gltf_test::TestMesh& mesh, int position_bits = 0) {
  GltfBuilder b;
  gltf_test::add_draco_mesh(&b, mesh, "grid", position_bits);
  return b;
}

TEST_F(GltfCompressionTest, DracoLoadsTheTrianglesOfItsSource) {
  const Scene source = plain();
  for (const std::string name : {"draco.glb", "draco.gltf"}) {
    SCOPED_TRACE(name);
    const GltfBuilder b = draco_scene(mesh_);
    const Scene scene =
        load(name == "draco.glb" ? b.write_glb(path(name)) : b.write_embedded(path(name)));
    EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
    ASSERT_EQ(scene.surfaces.size(), 1u);
    EXPECT_EQ(scene.surfaces[0].name, "grid");
    EXPECT_EQ(triangle_count(scene), mesh_.indices.size() / 3);
    // Lossless positions; Draco's normal coding keeps them within its octahedral precision.
    gltf_test::expect_same_triangles(scene, source, 0.0f, 2e-3f);
  }
  // Quantized positions: within half a step of 11 bits over the grid's extent.
  const Scene quantized = load(draco_scene(mesh_, 11).write_glb(path("quantized.glb")));
  gltf_test::expect_same_triangles(quantized, source, 1.0f / 2048, 2e-3f);
}

TEST_F(GltfCompressionTest, MeshoptLoadsTheTrianglesOfItsSource) {
  const Scene source = plain();
  GltfBuilder b;
  gltf_test::add_plain_mesh(&b, mesh_, "grid");
  const GltfBuilder compressed = gltf_test::meshopt_compressed(b);
  // The fallback buffer has no data: only the decoded views can be what loads.
  ASSERT_FALSE(compressed.doc["buffers"][1].contains("uri"));
  for (const std::string& file : {compressed.write_glb(path("meshopt.glb")),
                                  compressed.write_embedded(path("meshopt.gltf"))}) {
    SCOPED_TRACE(file);
    const Scene scene = load(file);
    EXPECT_TRUE(warnings_.empty()) << gltf_test::joined(warnings_);
    gltf_test::expect_same_triangles(scene, source, 0.0f, 0.0f);  // meshopt's codec is lossless
  }
  // Normals through the octahedral filter, as gltfpack writes them.
  GltfBuilder filtered = compressed;
  filtered.doc["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] =
      gltf_test::add_meshopt_octahedral_normals(&filtered, mesh_.normals);
  gltf_test::expect_same_triangles(load(filtered.write_glb(path("octahedral.glb"))), source, 0.0f,
                                   1e-4f);
}

TEST_F(GltfCompressionTest, BrokenDracoDataIsRefused) {
  const auto broken = [&](const std::string& name, auto edit, const std::string& fragment) {
    GltfBuilder b = draco_scene(mesh_);
    edit(&b);
    expect_rejected(b.write_glb(path(name + ".glb")), fragment);
  };
  broken(
      "truncated", [](GltfBuilder* b) { b->doc["bufferViews"][0]["byteLength"] = 40; },
      "mesh 0 primitive 0: the Draco buffer (bufferView 0) cannot be decoded");
  broken(
      "garbage", [](GltfBuilder* b) { std::fill(b->blob.begin() + 8, b->blob.end(), 0x5A); },
      "cannot be decoded");
  broken(
      "count", [](GltfBuilder* b) { b->doc["accessors"][0]["count"] = 80; },
      "mesh 0 primitive 0 POSITION: accessor 0 has 80 elements, Draco decoded 81 points");
  broken(
      "components", [](GltfBuilder* b) { b->doc["accessors"][1]["type"] = "VEC2"; },
      "NORMAL: accessor 1 has 2 components, the Draco attribute 3");
  broken(
      "indices", [](GltfBuilder* b) { b->doc["accessors"][2]["count"] = 7; },
      "indices accessor 2 has 7 elements, Draco decoded 128 triangles");
  broken(
      "attribute",
      [](GltfBuilder* b) {
        b->doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]
              ["attributes"]["NORMAL"] = 9;
      },
      "Draco attribute 9 is not in the buffer");
  broken(
      "view",
      [](GltfBuilder* b) {
        b->doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]
              ["bufferView"] = 5;
      },
      "bufferView 5 out of range");
  broken(
      "view_negative",
      [](GltfBuilder* b) {
        b->doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]
              ["bufferView"] = -1;
      },
      "bufferView is not a non-negative whole number");
  broken(
      "lines", [](GltfBuilder* b) { b->doc["meshes"][0]["primitives"][0]["mode"] = 1; },
      "a Draco primitive of mode 1 (only triangles are supported)");
}

TEST_F(GltfCompressionTest, BrokenMeshoptDataIsRefused) {
  GltfBuilder source;
  gltf_test::add_plain_mesh(&source, mesh_, "grid");
  const auto broken = [&](const std::string& name, auto edit, const std::string& fragment) {
    GltfBuilder b = gltf_test::meshopt_compressed(source);
    edit(&b);
    expect_rejected(b.write_glb(path(name + ".glb")), fragment);
  };
  const auto ext = [](GltfBuilder* b, int view) -> json& {
    return b->doc["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
  };
  broken(
      "garbage", [&](GltfBuilder* b) { std::fill(b->blob.begin(), b->blob.begin() + 64, 0x33); },
      "bufferView 0 (EXT_meshopt_compression): the compressed data cannot be decoded");
  broken(
      "short", [&](GltfBuilder* b) { ext(b, 0)["byteLength"] = 20; }, "cannot be decoded");
  broken(
      "stride", [&](GltfBuilder* b) { ext(b, 0)["byteStride"] = 6; },
      "byteStride 6 is not supported in mode ATTRIBUTES");
  broken(
      "index_stride", [&](GltfBuilder* b) { ext(b, 2)["byteStride"] = 1; },
      "byteStride 1 is not supported in mode TRIANGLES");
  broken(
      "size", [&](GltfBuilder* b) { ext(b, 0)["count"] = 80; },
      "count x byteStride = 960 bytes differs from the bufferView's byteLength 972");
  broken(
      "ratio",
      [&](GltfBuilder* b) {
        ext(b, 0)["count"] = 10'000'000;
        b->doc["bufferViews"][0]["byteLength"] = 120'000'000;
      },
      "120000000 bytes cannot come out of");
  broken(
      "filter", [&](GltfBuilder* b) { ext(b, 0)["filter"] = "QUATERNION"; },
      "filter 'QUATERNION' does not fit mode ATTRIBUTES and byteStride 12");
  broken(
      "mode", [&](GltfBuilder* b) { ext(b, 0)["mode"] = "POINTS"; }, "unknown mode 'POINTS'");
  broken(
      "buffer", [&](GltfBuilder* b) { ext(b, 0)["buffer"] = 7; }, "buffer 7 out of range");
  broken(
      "overrun", [&](GltfBuilder* b) { ext(b, 1)["byteOffset"] = 1 << 20; }, "overrun buffer 0");
  broken(
      "count_zero", [&](GltfBuilder* b) { ext(b, 0)["count"] = 0; }, "count is 0");
  broken(
      "triangles", [&](GltfBuilder* b) { ext(b, 2)["count"] = 383; },
      "count 383 is not a multiple of 3");
  broken(
      "not_number", [&](GltfBuilder* b) { ext(b, 0)["byteStride"] = 12.5; },
      "byteStride is not a non-negative whole number");
}

}  // namespace
}  // namespace radlab
