#pragma once

// Internal to the glTF loader: the only header besides the loader's .cpp files that includes
// tinygltf. Nothing outside src/scene/gltf_*.cpp may include it.

#include <cstdint>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/mat4x4.hpp>

#include "core/error.h"
#include "scene/gltf_loader.h"
#include "scene/scene.h"

namespace radlab {

// What every step of the loader needs: the parsed model, the file (for messages) and where
// warnings go.
struct GltfReader {
  const tinygltf::Model& model;
  const std::string& file;
  std::vector<std::string>* warnings;
  GltfLoadLimits limits;

  [[noreturn]] void fail(const std::string& what) const { throw Error(file, what); }
  void warn(const std::string& what) const {
    if (warnings) warnings->push_back(what);
  }
};

// Accessors, checked against their buffer views and buffers (tinygltf 2.7 does not), with
// sparse substitution applied. Normalised integer components are converted as glTF specifies.
// `what` names the accessor's role in messages.
std::vector<float> read_float_accessor(const GltfReader& reader, int accessor, int components,
                                       const std::string& what);
std::vector<std::uint32_t> read_index_accessor(const GltfReader& reader, int accessor,
                                               const std::string& what);

// Materials, with the diffuse split and clamping of material.h; index i of the result is
// glTF material i.
std::vector<Material> read_materials(const GltfReader& reader);

// The textures the materials use (baseColorTexture, emissiveTexture), decoded, with the
// materials' TextureRefs pointed at them; an image that cannot be had (a missing file, a
// texture with no PNG or JPEG source) is left out after a warning, a broken one fails.
std::vector<Texture> read_textures(const GltfReader& reader, std::vector<Material>* materials);

// Components of an accessor type (SCALAR 1 … VEC4 4); 0 for the others.
int type_components(int type);

// glTF's default material, for primitives that name none.
Material default_material();

// The camera of a node, placed by its world matrix; false for cameras radlab cannot use
// (orthographic), after a warning.
bool read_camera(const GltfReader& reader, int camera_index, const std::string& node_name,
                 const glm::mat4& world, Camera* camera);

// The KHR_lights_punctual light a node carries, if any.
bool read_node_light(const GltfReader& reader, const tinygltf::Node& node,
                     const std::string& node_name, const glm::mat4& world, Light* light);

}  // namespace radlab
