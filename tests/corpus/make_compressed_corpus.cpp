// Writes the compressed-glTF part of radlab's bad-input corpus (the rest is make_corpus.py's
// and make_obj_corpus.py's): the lit square of make_corpus.py with its meshes Draco- or
// meshopt-compressed, and broken variants of each. It needs Draco's and meshoptimizer's
// encoders, hence C++; build and run it by hand when a case changes:
//   cmake --build build --target make_compressed_corpus && build/tests/make_compressed_corpus
// It writes into tests/corpus (or the folder given as its argument); expected.tsv lists what
// radlab must do with each file.

#include <cstdio>
#include <random>
#include <string>

#include "scene/compressed_gltf.h"

namespace {

using radlab::gltf_test::GltfBuilder;
using radlab::gltf_test::TestMesh;
using json = nlohmann::json;

TestMesh square(float z, float normal_z) {
  TestMesh m;
  if (normal_z > 0)
    m.positions = {{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}};
  else
    m.positions = {{0, 0, z}, {0, 1, z}, {1, 1, z}, {1, 0, z}};
  m.normals.assign(4, glm::vec3(0, 0, normal_z));
  m.indices = {0, 1, 2, 0, 2, 3};
  return m;
}

// The floor and the light of make_corpus.py's lit square, added by `add` (plain or Draco).
template <typename Add>
GltfBuilder lit_square(Add add) {
  GltfBuilder b;
  const int floor = b.add_material(
      {{"name", "floor"},
       {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.5, 0.5, 1}}, {"metallicFactor", 0}}}});
  const int light = b.add_material({{"name", "light"}, {"emissiveFactor", {1, 1, 1}}});
  add(&b, square(0.0f, 1.0f), "square");
  add(&b, square(1.0f, -1.0f), "light");
  b.doc["meshes"][0]["primitives"][0]["material"] = floor;
  b.doc["meshes"][1]["primitives"][0]["material"] = light;
  return b;
}

GltfBuilder draco_square() {
  return lit_square([](GltfBuilder* b, const TestMesh& m, const char* name) {
    radlab::gltf_test::add_draco_mesh(b, m, name);
  });
}

GltfBuilder meshopt_square() {
  return radlab::gltf_test::meshopt_compressed(
      lit_square([](GltfBuilder* b, const TestMesh& m, const char* name) {
        radlab::gltf_test::add_plain_mesh(b, m, name);
      }));
}

json& meshopt_ext(GltfBuilder* b, int view) {
  return b->doc["bufferViews"][view]["extensions"]["EXT_meshopt_compression"];
}

void scramble(radlab::gltf_test::Bytes* blob, std::size_t from, std::size_t to, unsigned seed) {
  std::mt19937 rng(seed);
  for (std::size_t i = from; i < to && i < blob->size(); ++i)
    (*blob)[i] = static_cast<unsigned char>(rng());
}

}  // namespace

int main(int argc, char** argv) {
  const std::string dir = argc > 1 ? argv[1] : RADLAB_CORPUS_DIR;
  int written = 0;
  const auto glb = [&](const GltfBuilder& b, const std::string& name) {
    b.write_glb(dir + "/" + name);
    ++written;
  };

  glb(draco_square(), "draco_lit_square.glb");
  draco_square().write_embedded(dir + "/draco_lit_square.gltf");
  ++written;
  GltfBuilder b = draco_square();
  b.doc["bufferViews"][0]["byteLength"] = 30;
  glb(b, "draco_truncated.glb");
  b = draco_square();
  scramble(&b.blob, 5, b.doc["bufferViews"][0]["byteLength"].get<std::size_t>(), 15);
  glb(b, "draco_scrambled.glb");
  b = draco_square();
  b.doc["accessors"][0]["count"] = 40;
  glb(b, "draco_count_mismatch.glb");
  b = draco_square();
  b.doc["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]["attributes"]
       ["POSITION"] = 12;
  glb(b, "draco_attribute_missing.glb");

  glb(meshopt_square(), "meshopt_lit_square.glb");
  meshopt_square().write_embedded(dir + "/meshopt_lit_square.gltf");
  ++written;
  b = meshopt_square();
  scramble(&b.blob, 0, b.blob.size(), 16);
  glb(b, "meshopt_scrambled.glb");
  b = meshopt_square();
  meshopt_ext(&b, 0)["byteStride"] = 6;
  glb(b, "meshopt_bad_stride.glb");
  b = meshopt_square();
  meshopt_ext(&b, 0)["count"] = 10'000'000;
  b.doc["bufferViews"][0]["byteLength"] = 120'000'000;
  glb(b, "meshopt_claims_too_much.glb");
  b = meshopt_square();
  meshopt_ext(&b, 0)["filter"] = "QUATERNION";
  glb(b, "meshopt_filter_mismatch.glb");
  b = meshopt_square();
  b.doc["buffers"][1].erase("extensions");  // a fallback buffer that does not say so
  glb(b, "meshopt_fallback_unmarked.glb");

  std::printf("wrote %d files to %s\n", written, dir.c_str());
  return 0;
}
