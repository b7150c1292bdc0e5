// Every way a file can be broken or hostile: the loader must throw radlab::Error naming the file,
// with a one-line message that says what is wrong, and must neither hang nor allocate wildly.

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/gltf_builder.h"

namespace radlab {
namespace {

namespace fs = std::filesystem;
using gltf_test::Bytes;
using gltf_test::GltfBuilder;
using gltf_test::kSquare;
using gltf_test::kSquareIndices;
using json = nlohmann::json;

// Loads `path`, expecting an Error about it whose one-line message contains `fragment`.
void expect_rejected(const std::string& path, const std::string& fragment,
                     const GltfLoadLimits& limits = {}) {
  SCOPED_TRACE(path);
  std::vector<std::string> warnings;
  try {
    load_gltf(path, &warnings, limits);
    ADD_FAILURE() << "loaded, expected an error containing \"" << fragment << "\"";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), path);

    EXPECT_CONTAINS(std::string(e.what()), fragment);
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_FALSE(std::string(e.what()).empty());
  } catch (const std::exception& e) {
    ADD_FAILURE() << "threw something other than radlab::Error: " << e.what();
  }
}

// A valid one-square scene, for tests to break.
GltfBuilder square_scene() {
  GltfBuilder b;
  b.add_triangles(kSquare, kSquareIndices, {{"name", "square"}});
  return b;
}

class GltfRejectionTest : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_ = gltf_test::fresh_test_dir();
};

TEST_F(GltfRejectionTest, TheValidSceneTheseTestsBreakLoads) {
  // Guards the others: each must fail for the reason it introduces, not a broken baseline.
  std::vector<std::string> warnings;
  const Scene scene = load_gltf(square_scene().write_embedded(path("ok.gltf")), &warnings);
  EXPECT_EQ(scene.surfaces.size(), 1u);
  EXPECT_TRUE(warnings.empty()) << gltf_test::joined(warnings);
  EXPECT_EQ(load_gltf(square_scene().write_glb(path("ok.glb")), nullptr).surfaces.size(), 1u);
  EXPECT_EQ(load_gltf(square_scene().write_external(path("ext.gltf")), nullptr).surfaces.size(),
            1u);
}

TEST_F(GltfRejectionTest, MissingFile) { expect_rejected(path("absent.gltf"), "cannot open"); }

TEST_F(GltfRejectionTest, EmptyFile) {
  gltf_test::write_file(path("empty.gltf"), std::string());
  expect_rejected(path("empty.gltf"), "empty");
}

TEST_F(GltfRejectionTest, RandomBytes) {
  std::mt19937 random(12345);
  Bytes bytes(4096);
  for (auto& b : bytes) b = static_cast<unsigned char>(random());
  bytes[0] = 0xFF;  // neither '{' nor the .glb magic
  gltf_test::write_file(path("noise.glb"), bytes);
  expect_rejected(path("noise.glb"), "not a glTF file");
}

TEST_F(GltfRejectionTest, TextThatIsNotGltf) {
  gltf_test::write_file(path("readme.gltf"), std::string("This is not a scene.\n"));
  expect_rejected(path("readme.gltf"), "not a glTF file");
  gltf_test::write_file(path("array.gltf"), std::string(" [1, 2, 3]"));
  expect_rejected(path("array.gltf"), "its JSON is not an object");
}

TEST_F(GltfRejectionTest, TruncatedJson) {
  const std::string text = square_scene().embedded_doc().dump(1);
  gltf_test::write_file(path("cut.gltf"), text.substr(0, text.size() / 2));
  expect_rejected(path("cut.gltf"), "invalid JSON");
}

TEST_F(GltfRejectionTest, MissingAsset) {
  GltfBuilder b = square_scene();
  b.doc.erase("asset");
  expect_rejected(b.write_embedded(path("no_asset.gltf")), "'asset'");
  b.doc["asset"] = {{"version", "1.0"}};
  expect_rejected(b.write_embedded(path("v1.gltf")), "version 1.0");
}

void put_u32(Bytes* bytes, std::size_t at, std::uint32_t value) {
  std::memcpy(bytes->data() + at, &value, 4);
}

TEST_F(GltfRejectionTest, TruncatedGlb) {
  const Bytes glb = square_scene().glb_bytes();
  gltf_test::write_file(path("half.glb"), Bytes(glb.begin(), glb.begin() + glb.size() / 2));
  expect_rejected(path("half.glb"), "truncated .glb");
  gltf_test::write_file(path("stub.glb"), Bytes(glb.begin(), glb.begin() + 14));
  expect_rejected(path("stub.glb"), "truncated .glb");
}

TEST_F(GltfRejectionTest, GlbHeaderLengthLongerThanTheFile) {
  Bytes glb = square_scene().glb_bytes();
  put_u32(&glb, 8, static_cast<std::uint32_t>(glb.size() + 100));
  gltf_test::write_file(path("long.glb"), glb);
  expect_rejected(path("long.glb"), "header says");
}

TEST_F(GltfRejectionTest, GlbChunkLengthsOverrunningTheFile) {
  const Bytes glb = square_scene().glb_bytes();
  Bytes json_overrun = glb;
  put_u32(&json_overrun, 12, static_cast<std::uint32_t>(glb.size()));
  gltf_test::write_file(path("json.glb"), json_overrun);
  expect_rejected(path("json.glb"), "JSON chunk");

  std::uint32_t json_length;
  std::memcpy(&json_length, glb.data() + 12, 4);
  Bytes bin_overrun = glb;
  put_u32(&bin_overrun, 20 + json_length, 0xFFFFFFF0u);
  gltf_test::write_file(path("bin.glb"), bin_overrun);
  expect_rejected(path("bin.glb"), "BIN chunk");
}

// Index, range and value problems inside an otherwise valid document: each case breaks the
// square scene one way.
struct Breakage {
  std::string name;
  std::function<void(GltfBuilder*)> apply;
  std::string fragment;
};

void PrintTo(const Breakage& b, std::ostream* os) { *os << b.name; }

class GltfBreakageTest : public GltfRejectionTest,
                         public ::testing::WithParamInterface<Breakage> {};

TEST_P(GltfBreakageTest, IsRejected) {
  GltfBuilder b = square_scene();
  GetParam().apply(&b);
  expect_rejected(b.write_embedded(path("broken.gltf")), GetParam().fragment);
  expect_rejected(b.write_glb(path("broken.glb")), GetParam().fragment);
}

// The square scene's layout: accessor 0 positions (view 0), accessor 1 indices (view 1).
void set_position_bits(GltfBuilder* b, std::uint32_t bits) {
  const std::size_t offset = b->doc["bufferViews"][0]["byteOffset"].get<std::size_t>() + 4;
  std::memcpy(b->blob.data() + offset, &bits, 4);  // vertex 0's y
}

const Breakage kBreakages[] = {
    {"AccessorOverrunsItsBufferView", [](GltfBuilder* b) { b->doc["accessors"][0]["count"] = 5; },
     "overrun bufferView"},
    {"AccessorOffsetOverrunsItsBufferView",
     [](GltfBuilder* b) { b->doc["accessors"][0]["byteOffset"] = 8; }, "overrun bufferView"},
    // Offsets near 2^64 would wrap the end-of-range sums around to small numbers.
    {"AccessorOffsetWrapsAround",
     [](GltfBuilder* b) { b->doc["accessors"][0]["byteOffset"] = 18446744073709551612ull; },
     "overrun bufferView"},
    {"BufferViewOffsetWrapsAround",
     [](GltfBuilder* b) { b->doc["bufferViews"][0]["byteOffset"] = 18446744073709551608ull; },
     "overruns buffer"},
    {"BufferViewOverrunsItsBuffer",
     [](GltfBuilder* b) { b->doc["bufferViews"][1]["byteLength"] = 400; }, "overruns buffer"},
    {"AccessorIndexOutOfRange",
     [](GltfBuilder* b) { b->doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9; },
     "accessor 9 out of range"},
    {"IndicesAccessorOutOfRange",
     [](GltfBuilder* b) { b->doc["meshes"][0]["primitives"][0]["indices"] = 7; },
     "indices accessor"},
    {"BufferViewIndexOutOfRange", [](GltfBuilder* b) { b->doc["accessors"][0]["bufferView"] = 5; },
     "bufferView 5 out of range"},
    {"BufferIndexOutOfRange", [](GltfBuilder* b) { b->doc["bufferViews"][0]["buffer"] = 3; },
     "buffer 3, out of range"},
    {"MaterialIndexOutOfRange",
     [](GltfBuilder* b) { b->doc["meshes"][0]["primitives"][0]["material"] = 4; },
     "material 4 out of range"},
    {"MeshIndexOutOfRange", [](GltfBuilder* b) { b->doc["nodes"][0]["mesh"] = 6; },
     "mesh 6 out of range"},
    {"SceneNodeOutOfRange", [](GltfBuilder* b) { b->doc["scenes"][0]["nodes"].push_back(8); },
     "node 8 out of range"},
    {"ChildNodeOutOfRange",
     [](GltfBuilder* b) { b->doc["nodes"][0]["children"] = json::array({11}); },
     "node 11 out of range"},
    {"CameraIndexOutOfRange",
     [](GltfBuilder* b) {
       b->add_node({{"camera", 2}});
     },
     "camera 2 out of range"},
    {"DefaultSceneOutOfRange", [](GltfBuilder* b) { b->doc["scene"] = 3; }, "scene 3 out of range"},
    {"IndexPastTheVertexCount",
     [](GltfBuilder* b) {
       const std::size_t at = b->doc["bufferViews"][1]["byteOffset"].get<std::size_t>() + 2;
       const std::uint16_t four = 4;
       std::memcpy(b->blob.data() + at, &four, 2);
     },
     "index 4 (at 1) is past the vertex count 4"},
    {"NanPosition", [](GltfBuilder* b) { set_position_bits(b, 0x7FC00000u); }, "not finite"},
    {"InfinitePosition", [](GltfBuilder* b) { set_position_bits(b, 0x7F800000u); }, "not finite"},
    {"NegativeInfinitePosition", [](GltfBuilder* b) { set_position_bits(b, 0xFF800000u); },
     "not finite"},
    {"UnsupportedRequiredExtension",
     [](GltfBuilder* b) {
       b->doc["extensionsUsed"] = {"KHR_materials_pbrSpecularGlossiness"};
       b->doc["extensionsRequired"] = {"KHR_materials_pbrSpecularGlossiness"};
     },
     "unsupported required extension KHR_materials_pbrSpecularGlossiness"},
    {"NodeCycle",
     [](GltfBuilder* b) {
       b->doc["nodes"][0]["children"] = json::array({1});
       b->add_node({{"children", json::array({0})}}, false);
     },
     "reached twice"},
    {"NodeIsItsOwnChild", [](GltfBuilder* b) { b->doc["nodes"][0]["children"] = json::array({0}); },
     "reached twice"},
    {"ZeroRotationQuaternion",
     [](GltfBuilder* b) {
       b->doc["nodes"][0]["rotation"] = {0, 0, 0, 0};
     },
     "rotation"},
    {"MissingPosition",
     [](GltfBuilder* b) { b->doc["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); },
     "no POSITION"},
    {"PositionsAsVec2", [](GltfBuilder* b) { b->doc["accessors"][0]["type"] = "VEC2"; },
     "expected 3 components"},
    {"FloatIndices",
     [](GltfBuilder* b) { b->doc["accessors"][1]["componentType"] = gltf_test::kFloat; },
     "unsigned byte, short or int"},
    {"ByteStrideSmallerThanAnElement",
     [](GltfBuilder* b) { b->doc["bufferViews"][0]["byteStride"] = 4; }, "byteStride"},
};

INSTANTIATE_TEST_SUITE_P(Gltf, GltfBreakageTest, ::testing::ValuesIn(kBreakages),
                         [](const auto& info) { return info.param.name; });

TEST_F(GltfRejectionTest, UrisThatLeaveTheScenesFolder) {
  const std::pair<std::string, std::string> cases[] = {
      {"/etc/passwd", "absolute path"},
      {"C:/Windows/win.ini", "absolute path"},
      {"\\\\server\\share\\a.bin", "absolute path"},
      {"../secret.bin", "leaves the scene's folder"},
      {"sub/../../secret.bin", "leaves the scene's folder"},
      {"..\\secret.bin", "leaves the scene's folder"},
      {"%2E%2E/x.bin", "leaves the scene's folder"},
      {"%2e%2e%2fx.bin", "leaves the scene's folder"},
      {"http://example.com/a.bin", "remote"},
      {"//example.com/a.bin", "remote"},
      {"", "empty"},
  };
  for (const auto& [uri, fragment] : cases) {
    SCOPED_TRACE(uri);
    GltfBuilder b = square_scene();
    b.doc["buffers"][0]["uri"] = uri;
    expect_rejected(b.write_embedded(path("uri.gltf")), fragment);
  }
  GltfBuilder b = square_scene();
  b.doc["images"] = {{{"uri", "../texture.png"}}};
  expect_rejected(b.write_embedded(path("image.gltf")), "images[0].uri");
}

TEST_F(GltfRejectionTest, SymlinkOutOfTheScenesFolderIsNotFollowed) {
  // The URI itself is harmless; the file it names resolves outside the folder.
  const GltfBuilder b = square_scene();
  fs::create_directories(path("inner"));
  b.write_external(path("outside.gltf"));  // writes outside.bin beside the folder "inner"
  fs::create_symlink("../outside.bin", path("inner/link.bin"));
  json doc = b.external_doc("link.bin");
  gltf_test::write_file(path("inner/scene.gltf"), doc.dump());
  expect_rejected(path("inner/scene.gltf"), "link.bin");
}

TEST_F(GltfRejectionTest, HugeDeclaredBufferLengthFailsQuickly) {
  const auto start = std::chrono::steady_clock::now();
  for (const char* kind : {"external", "embedded", "glb"}) {
    SCOPED_TRACE(kind);
    GltfBuilder b = square_scene();
    b.doc["buffers"][0]["byteLength"] = std::uint64_t{1'000'000'000'000};
    const std::string name = path(std::string("huge_") + kind);
    if (std::string(kind) == "external") {
      expect_rejected(b.write_external(name + ".gltf"), "size mismatch");
    }
    if (std::string(kind) == "embedded")
      expect_rejected(b.write_embedded(name + ".gltf"), "decode");
    if (std::string(kind) == "glb") expect_rejected(b.write_glb(name + ".glb"), "byteLength");
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 2.0) << "a declared length must not be allocated before it is checked";
}

TEST_F(GltfRejectionTest, MessageDoesNotQuoteALargeDataUri) {
  GltfBuilder b = square_scene();
  b.blob.resize(1 << 20, 0x55);
  b.doc["buffers"][0]["byteLength"] = (1 << 20) + 4;  // the data URI cannot be decoded to this
  const std::string file = b.write_embedded(path("big.gltf"));
  expect_rejected(file, "decode");
  try {
    load_gltf(file, nullptr);
  } catch (const Error& e) {
    EXPECT_LT(std::string(e.what()).size(), 500u) << "a message is one readable line";
  }
}

TEST_F(GltfRejectionTest, NodeCycleInAFileWithoutScenes) {
  // Without scenes every node that is nobody's child is a root; a cycle has none, and must
  // still be reported rather than silently dropped (or followed forever).
  GltfBuilder b = square_scene();
  b.doc.erase("scenes");
  b.doc.erase("scene");
  b.doc["nodes"][0]["children"] = json::array({1});
  b.add_node({{"children", json::array({0})}}, false);
  expect_rejected(b.write_embedded(path("cycle.gltf")), "cycle");
}

TEST_F(GltfRejectionTest, LimitsAreEnforced) {
  const std::string file = square_scene().write_embedded(path("square.gltf"));
  GltfLoadLimits small_file;
  small_file.max_file_bytes = 100;
  expect_rejected(file, "over the limit of 100 bytes", small_file);
  GltfLoadLimits one_triangle;
  one_triangle.max_triangles = 1;
  expect_rejected(file, "over the limit", one_triangle);
}

TEST_F(GltfRejectionTest, FromMemoryIsTheSameAsFromAFile) {
  // The fuzzer's way in must check exactly what the file path checks.
  const std::string file = square_scene().write_glb(path("square.glb"));
  const Scene from_file = load_gltf(file, nullptr);
  const Scene from_memory = load_gltf_from_memory(gltf_test::read_file(file), file, nullptr);
  ASSERT_EQ(from_memory.surfaces.size(), from_file.surfaces.size());
  EXPECT_EQ(from_memory.surfaces[0].positions, from_file.surfaces[0].positions);
  try {
    load_gltf_from_memory({}, "in-memory.gltf", nullptr);
    ADD_FAILURE() << "empty bytes loaded";
  } catch (const Error& e) {
    EXPECT_EQ(e.subject(), "in-memory.gltf");
    EXPECT_CONTAINS(std::string(e.what()), "empty");
  }
}

TEST_F(GltfRejectionTest, DeeplyNestedJsonIsRefusedBeforeParsing) {
  // tinygltf converts extras recursively: 100 000 levels overflowed the stack.
  std::string text = square_scene().embedded_doc().dump();
  text.insert(1, "\"extras\": " + std::string(100000, '[') + std::string(100000, ']') + ", ");
  gltf_test::write_file(path("deep.gltf"), text);
  expect_rejected(path("deep.gltf"), "JSON nests deeper than 256 levels");
  // A bracket inside a string is not nesting.
  text = square_scene().embedded_doc().dump();
  text.insert(1, "\"extras\": \"" + std::string(1000, '[') + "\", ");
  gltf_test::write_file(path("brackets.gltf"), text);
  EXPECT_EQ(load_gltf(path("brackets.gltf"), nullptr).surfaces.size(), 1u);
}

}  // namespace
}  // namespace radlab
