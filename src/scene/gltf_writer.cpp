#include "scene/gltf_writer.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>

#include <tiny_gltf.h>
#include <glm/common.hpp>

#include "core/error.h"

namespace radlab {
namespace {

// Appends raw bytes as a buffer view (4-byte aligned) and returns its index.
int add_view(tinygltf::Model* model, const void* data, std::size_t bytes, int target) {
  auto& buffer = model->buffers[0].data;
  while (buffer.size() % 4 != 0) buffer.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = buffer.size();
  view.byteLength = bytes;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(data);
  buffer.insert(buffer.end(), p, p + bytes);
  model->bufferViews.push_back(view);
  return static_cast<int>(model->bufferViews.size()) - 1;
}

int add_vec3_accessor(tinygltf::Model* model, const std::vector<glm::vec3>& values, bool bounds) {
  tinygltf::Accessor a;
  a.bufferView = add_view(model, values.data(), values.size() * sizeof(glm::vec3),
                          TINYGLTF_TARGET_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  a.type = TINYGLTF_TYPE_VEC3;
  a.count = values.size();
  if (bounds) {  // glTF requires min and max on POSITION
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& v : values) {
      lo = glm::min(lo, v);
      hi = glm::max(hi, v);
    }
    a.minValues = {lo.x, lo.y, lo.z};
    a.maxValues = {hi.x, hi.y, hi.z};
  }
  model->accessors.push_back(a);
  return static_cast<int>(model->accessors.size()) - 1;
}

int add_index_accessor(tinygltf::Model* model, const std::vector<glm::uvec3>& triangles) {
  tinygltf::Accessor a;
  a.bufferView = add_view(model, triangles.data(), triangles.size() * sizeof(glm::uvec3),
                          TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
  a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  a.type = TINYGLTF_TYPE_SCALAR;
  a.count = triangles.size() * 3;
  model->accessors.push_back(a);
  return static_cast<int>(model->accessors.size()) - 1;
}

}  // namespace

void write_baked_gltf(const std::string& path, const std::vector<BakedSurface>& surfaces) {
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "radlab solve --export";
  model.buffers.resize(1);
  model.extensionsUsed = {"KHR_materials_unlit"};

  tinygltf::Material unlit;
  unlit.name = "baked";
  unlit.pbrMetallicRoughness.baseColorFactor = {1.0, 1.0, 1.0, 1.0};
  unlit.pbrMetallicRoughness.metallicFactor = 0.0;
  unlit.pbrMetallicRoughness.roughnessFactor = 1.0;
  unlit.extensions["KHR_materials_unlit"] = tinygltf::Value(tinygltf::Value::Object());
  model.materials.push_back(unlit);

  tinygltf::Scene scene;
  for (const BakedSurface& s : surfaces) {
    if (s.triangles.empty()) continue;
    tinygltf::Primitive primitive;
    primitive.mode = TINYGLTF_MODE_TRIANGLES;
    primitive.material = 0;
    primitive.attributes["POSITION"] = add_vec3_accessor(&model, s.positions, true);
    primitive.attributes["NORMAL"] = add_vec3_accessor(&model, s.normals, false);
    // COLOR_0 must lie in [0, 1] (glTF 2.0 §3.7.2.1), which is what a display shows at
    // exposure 0; the full radiance, emitters included, travels in _RADIANCE (an
    // application-specific attribute) so nothing is lost.
    std::vector<glm::vec3> clamped(s.colors.size());
    for (std::size_t i = 0; i < clamped.size(); ++i) {
      clamped[i] = glm::clamp(s.colors[i], glm::vec3(0.0f), glm::vec3(1.0f));
    }
    primitive.attributes["COLOR_0"] = add_vec3_accessor(&model, clamped, false);
    primitive.attributes["_RADIANCE"] = add_vec3_accessor(&model, s.colors, false);
    primitive.indices = add_index_accessor(&model, s.triangles);
    tinygltf::Mesh mesh;
    mesh.name = s.name;
    mesh.primitives.push_back(primitive);
    model.meshes.push_back(mesh);
    tinygltf::Node node;
    node.name = s.name;
    node.mesh = static_cast<int>(model.meshes.size()) - 1;
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
  model.buffers[0].name = "baked";
  model.scenes.push_back(scene);
  model.defaultScene = 0;

  const bool binary = std::filesystem::path(path).extension() == ".glb";
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&model, path, /*embedImages=*/true, /*embedBuffers=*/true,
                                   /*prettyPrint=*/!binary, binary)) {
    throw Error(path, "cannot write glTF");
  }
}

}  // namespace radlab
