#pragma once

// Builds glTF 2.0 documents in memory for the loader's tests and writes them in each of glTF's
// three packagings. `doc` is public so that hostile tests can break anything they like before
// writing; buffer 0 gets its byteLength and uri filled in only where a test left them unset.

#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <glm/vec3.hpp>
#include <nlohmann/json.hpp>

#include "scene/scene.h"

namespace radlab::gltf_test {

// glTF's numeric enums, spelled out so that tests need not include tinygltf.
inline constexpr int kByte = 5120;
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kUnsignedInt = 5125;
inline constexpr int kFloat = 5126;
inline constexpr int kArrayBuffer = 34962;
inline constexpr int kElementArrayBuffer = 34963;
inline constexpr int kModePoints = 0;
inline constexpr int kModeLines = 1;
inline constexpr int kModeTriangles = 4;
inline constexpr int kModeTriangleStrip = 5;
inline constexpr int kModeTriangleFan = 6;

using Bytes = std::vector<unsigned char>;

// The raw little-endian bytes of a run of trivially copyable values.
template <typename T>
Bytes bytes_of(const std::vector<T>& values) {
  Bytes out(values.size() * sizeof(T));
  if (!out.empty()) std::memcpy(out.data(), values.data(), out.size());
  return out;
}

std::string base64_encode(const Bytes& bytes);
Bytes base64_decode(const std::string& text);  // ignores anything outside the alphabet

class GltfBuilder {
 public:
  GltfBuilder();  // asset 2.0 and one empty default scene

  nlohmann::json doc;
  Bytes blob;  // buffer 0

  // Appends bytes at a 4-byte aligned offset of buffer 0; target 0 leaves it unset.
  int add_buffer_view(const Bytes& bytes, int byte_stride = 0, int target = 0);
  int add_accessor(int view, int component_type, int count, const std::string& type,
                   int byte_offset = 0);
  // Float VEC3 accessors, each in its own buffer view. Positions carry min and max.
  int add_positions(const std::vector<glm::vec3>& positions);
  int add_normals(const std::vector<glm::vec3>& normals);
  template <typename T>
  int add_indices(const std::vector<T>& indices);

  // A primitive's JSON; -1 leaves the optional parts out.
  static nlohmann::json primitive(int positions, int indices = -1, int material = -1,
                                  int normals = -1, int mode = kModeTriangles);
  int add_mesh(const nlohmann::json& primitives, const std::string& name = "");
  // A root node showing a new mesh of these primitives (an array, or one primitive).
  int add_mesh_node(const nlohmann::json& primitives,
                    const nlohmann::json& node = nlohmann::json::object());
  // Adds a node, listed in scene 0 when root.
  int add_node(const nlohmann::json& node, bool root = true);
  int add_material(const nlohmann::json& material);
  int add_camera(const nlohmann::json& camera);
  int add_light(const nlohmann::json& light);  // KHR_lights_punctual

  // Shortcut: a mesh of one triangle primitive (positions, u16 indices, normals when given)
  // on a root node, whose other properties `node` gives; returns the node.
  int add_triangles(const std::vector<glm::vec3>& positions,
                    const std::vector<std::uint16_t>& indices,
                    const nlohmann::json& node = nlohmann::json::object(), int material = -1,
                    const std::vector<glm::vec3>& normals = {});

  // The document as it is written: buffer 0 completed for that packaging.
  nlohmann::json embedded_doc() const;
  nlohmann::json external_doc(const std::string& bin_name) const;
  nlohmann::json glb_doc() const;
  Bytes glb_bytes() const;

  // Each writes `path` (and, for external, "<stem>.bin" beside it) and returns path.
  std::string write_embedded(const std::string& path) const;
  std::string write_external(const std::string& path) const;
  std::string write_glb(const std::string& path) const;

 private:
  nlohmann::json with_buffer(const nlohmann::json& uri) const;
};

template <typename T>
int GltfBuilder::add_indices(const std::vector<T>& indices) {
  static_assert(sizeof(T) == 1 || sizeof(T) == 2 || sizeof(T) == 4);
  const int type = sizeof(T) == 1 ? kUnsignedByte : sizeof(T) == 2 ? kUnsignedShort : kUnsignedInt;
  const int view = add_buffer_view(bytes_of(indices), 0, kElementArrayBuffer);
  return add_accessor(view, type, static_cast<int>(indices.size()), "SCALAR");
}

// √½: a quaternion component of a 90° turn.
inline const float kHalfSqrt2 = 0.70710678f;
// The unit square in z = 0, counter-clockwise seen from +z, as two triangles.
inline const std::vector<glm::vec3> kSquare = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
inline const std::vector<std::uint16_t> kSquareIndices = {0, 1, 2, 0, 2, 3};
inline const std::vector<glm::vec3> kSquareNormals(4, glm::vec3(0, 0, 1));
inline const std::vector<glm::uvec3> kSquareTriangles = {{0, 1, 2}, {0, 2, 3}};

// EXPECT that `haystack` (a string) contains `needle`.
#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_PRED_FORMAT2(::testing::IsSubstring, needle, haystack)

// Test helpers over loaded scenes.
::testing::AssertionResult vec3_near(glm::vec3 actual, glm::vec3 expected, float tolerance);
const Surface* find_surface(const Scene& scene, const std::string& name);
std::vector<std::string> surface_names(const Scene& scene);
// Unnormalised cross product of triangle t's edges: the right-hand-rule normal.
glm::vec3 geometric_normal(const Surface& surface, std::size_t t);
bool any_contains(const std::vector<std::string>& lines, const std::string& fragment);
std::string joined(const std::vector<std::string>& lines);  // for failure messages

// A fresh, empty folder for the running test under RADLAB_TEST_OUTPUT_DIR, named after it.
std::string fresh_test_dir();

void write_file(const std::string& path, const Bytes& bytes);
void write_file(const std::string& path, const std::string& text);
Bytes read_file(const std::string& path);

}  // namespace radlab::gltf_test

// Readable failure messages for glm vectors in EXPECT_EQ and matchers.
namespace glm {
inline void PrintTo(const vec3& v, std::ostream* os) {
  *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
inline void PrintTo(const uvec3& v, std::ostream* os) {
  *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
}  // namespace glm
