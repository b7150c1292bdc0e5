#pragma once

// Compressed glTF for the loader's tests, made at test time with the libraries' own encoders:
// KHR_draco_mesh_compression primitives (Draco's encoder) and EXT_meshopt_compression buffer
// views (meshoptimizer's), each beside the same mesh uncompressed.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/gltf_builder.h"

namespace radlab::gltf_test {

struct TestMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;  // unit length, one a position
  std::vector<std::uint32_t> indices;
};

// An n × n grid of quads over the unit square, bent into a bump (non-trivial coordinates and
// normals), counter-clockwise seen from +z.
TestMesh bumpy_grid(int n);

// The mesh as one uncompressed primitive (float positions and normals, u16 indices) on a new
// root node named `name`; returns the node.
int add_plain_mesh(GltfBuilder* b, const TestMesh& mesh, const std::string& name);

// The mesh as one Draco-compressed primitive: accessors without buffer views, the extension
// pointing at one buffer view of Draco data. position_bits 0 keeps positions lossless.
int add_draco_mesh(GltfBuilder* b, const TestMesh& mesh, const std::string& name,
                   int position_bits = 0);

// The Draco bytes add_draco_mesh stores.
Bytes draco_encode(const TestMesh& mesh, int position_bits, int* position_id, int* normal_id);

// Builds on `plain`: every buffer view of it becomes an EXT_meshopt_compression view whose
// data lies, encoded, in buffer 0, with buffer 1 as the fallback buffer (no uri, no data).
// Index views (target ELEMENT_ARRAY_BUFFER) are encoded as triangles, the rest as attributes.
GltfBuilder meshopt_compressed(const GltfBuilder& plain);

// Adds an EXT_meshopt_compression view of `raw` (count elements of `stride` bytes) to a builder
// made by meshopt_compressed; mode is "ATTRIBUTES", "TRIANGLES" or "INDICES" and filter
// "NONE" or "OCTAHEDRAL" (raw already filter-encoded). Returns the view.
int add_meshopt_view(GltfBuilder* b, const Bytes& raw, std::size_t stride, const std::string& mode,
                     const std::string& filter = "NONE", int target = 0);

// Normals as 16-bit octahedral SHORT normalized VEC3 in an 8-byte stride, through
// meshoptimizer's OCTAHEDRAL filter; returns the accessor.
int add_meshopt_octahedral_normals(GltfBuilder* b, const std::vector<glm::vec3>& normals);

// Each triangle of a scene's surfaces as its three (position, normal) corners, rotated to
// start at the smallest and sorted, so that scenes whose vertices or triangles come in another
// order compare equal.
struct Corner {
  glm::vec3 position;
  glm::vec3 normal;
};
std::vector<std::vector<Corner>> canonical_triangles(const Scene& scene);

// EXPECT that two scenes hold the same triangles, positions and normals within tolerance.
void expect_same_triangles(const Scene& actual, const Scene& expected, float position_tolerance,
                           float normal_tolerance);

}  // namespace radlab::gltf_test
