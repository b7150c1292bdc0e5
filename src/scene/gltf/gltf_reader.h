#pragma once

// Internal to the glTF loader: the only header besides the loader's .cpp files that includes
// tinygltf. Nothing outside src/scene/gltf/*.cpp may include it.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <tiny_gltf.h>
#include <glm/mat4x4.hpp>

#include "core/error.h"
#include "scene/gltf/gltf_loader.h"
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

// Parses a file that has passed the preflight checks with tinygltf, reading external files only
// from inside the scene's folder and keeping images as their encoded bytes. Throws Error(path)
// with tinygltf's message on one line.
struct GltfFileBytes;
tinygltf::Model parse_gltf_model(const std::string& path, const GltfFileBytes& file,
                                 const GltfLoadLimits& limits, std::vector<std::string>* warnings);

// A node's local transform (its matrix, or T·R·S); fails on a zero rotation or a non-finite result.
glm::mat4 local_matrix(const GltfReader& reader, const tinygltf::Node& node,
                       const std::string& name);

// The triangles of a primitive's indices in the given mode (triangles, strip or fan), all with
// the first triangle's winding.
std::vector<glm::uvec3> triangles_of(const GltfReader& reader, int mode,
                                     const std::vector<std::uint32_t>& idx,
                                     const std::string& what);

std::vector<glm::vec3> as_vec3(const std::vector<float>& f);

// Drops zero-area triangles, and replaces missing or broken normals by flat ones.
void finish_geometry(const GltfReader& reader, bool has_normals, Surface* s);

// radlab's node extras: {"radlab": {"sphere": true}} and {"radlab": {"analytic_radiance": [r, g,
// b]}}.
bool marked_as_sphere(const tinygltf::Node& node);
std::optional<glm::vec3> analytic_radiance(const tinygltf::Node& node);

}  // namespace radlab
