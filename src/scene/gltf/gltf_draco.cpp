// KHR_draco_mesh_compression: primitives whose attributes and indices are one Draco-encoded
// buffer view, decoded with Debian's libdraco (its decoder only: tinygltf's own Draco support is
// a compile-time option the packaged header is not built with). Linked statically, so that none
// of the glTF code libdraco carries for its transcoder can stand in for the real tinygltf.

#include <draco/compression/decode.h>

#include <cstring>
#include <new>

#include "scene/gltf/gltf_compression.h"
#include "scene/gltf/gltf_reader.h"

namespace radlab {
namespace {

constexpr const char* kDraco = "KHR_draco_mesh_compression";

std::vector<unsigned char> bytes_of(const void* data, std::size_t size) {
  std::vector<unsigned char> out(size);
  if (size > 0) std::memcpy(out.data(), data, size);
  return out;
}

// The bytes of buffer view `index`, checked against its buffer.
std::pair<const unsigned char*, std::size_t> view_bytes(const GltfReader& reader,
                                                        const tinygltf::Model& model,
                                                        std::uint64_t index,
                                                        const std::string& what) {
  if (index >= model.bufferViews.size()) {
    reader.fail(what + ": bufferView " + std::to_string(index) + " out of range");
  }
  const tinygltf::BufferView& view = model.bufferViews[index];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    reader.fail(what + ": bufferView " + std::to_string(index) + " names buffer " +
                std::to_string(view.buffer) + ", out of range");
  }
  const std::vector<unsigned char>& data = model.buffers[view.buffer].data;
  if (view.byteOffset > data.size() || view.byteLength > data.size() - view.byteOffset) {
    reader.fail(what + ": bufferView " + std::to_string(index) + " overruns buffer " +
                std::to_string(view.buffer) + " of " + std::to_string(data.size()) + " bytes");
  }
  return {data.data() + view.byteOffset, view.byteLength};
}

tinygltf::Accessor& checked_accessor(const GltfReader& reader, tinygltf::Model* model, int index,
                                     const std::string& what) {
  if (index < 0 || static_cast<std::size_t>(index) >= model->accessors.size()) {
    reader.fail(what + ": accessor " + std::to_string(index) + " out of range");
  }
  return model->accessors[index];
}

// One attribute's decoded values as floats, into accessor `index`.
void decode_attribute(const GltfReader& reader, tinygltf::Model* model, const draco::Mesh& mesh,
                      std::uint64_t unique_id, int index, const std::string& what) {
  const draco::PointAttribute* att =
      unique_id <= UINT32_MAX ? mesh.GetAttributeByUniqueId(static_cast<std::uint32_t>(unique_id))
                              : nullptr;
  if (!att) {
    reader.fail(what + ": Draco attribute " + std::to_string(unique_id) + " is not in the buffer");
  }
  tinygltf::Accessor& accessor = checked_accessor(reader, model, index, what);
  const std::size_t points = mesh.num_points();
  if (accessor.count != points) {
    reader.fail(what + ": accessor " + std::to_string(index) + " has " +
                std::to_string(accessor.count) + " elements, Draco decoded " +
                std::to_string(points) + " points");
  }
  const int components = type_components(accessor.type);
  if (components == 0 || components != att->num_components()) {
    reader.fail(what + ": accessor " + std::to_string(index) + " has " +
                std::to_string(components) + " components, the Draco attribute " +
                std::to_string(att->num_components()));
  }
  if (!att->is_mapping_identity() && att->indices_map_size() < points) {
    reader.fail(what + ": the Draco attribute maps fewer than its " + std::to_string(points) +
                " points");
  }
  std::vector<float> values(points * components);
  for (std::size_t i = 0; i < points; ++i) {
    const draco::AttributeValueIndex v =
        att->mapped_index(draco::PointIndex(static_cast<std::uint32_t>(i)));
    if (v.value() >= att->size() ||
        !att->ConvertValue<float>(v, static_cast<std::int8_t>(components),
                                  &values[i * components])) {
      reader.fail(what + ": the Draco attribute's value for point " + std::to_string(i) +
                  " cannot be read");
    }
  }
  const int view = add_decoded_buffer_view(model, bytes_of(values.data(), values.size() * 4));
  tinygltf::Accessor& target = model->accessors[index];
  target.bufferView = view;
  target.byteOffset = 0;
  target.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
  target.normalized = false;
}

// The decoded triangles as unsigned ints, into the primitive's indices accessor (made when the
// primitive has none).
void decode_indices(const GltfReader& reader, tinygltf::Model* model, const draco::Mesh& mesh,
                    tinygltf::Primitive* p, const std::string& what) {
  const std::size_t faces = mesh.num_faces();
  if (p->indices < 0) {
    tinygltf::Accessor made;
    made.type = TINYGLTF_TYPE_SCALAR;
    made.count = faces * 3;
    model->accessors.push_back(made);
    p->indices = static_cast<int>(model->accessors.size()) - 1;
  }
  const tinygltf::Accessor& accessor = checked_accessor(reader, model, p->indices, what);
  if (accessor.count != faces * 3) {
    reader.fail(what + ": indices accessor " + std::to_string(p->indices) + " has " +
                std::to_string(accessor.count) + " elements, Draco decoded " +
                std::to_string(faces) + " triangles");
  }
  std::vector<std::uint32_t> indices(faces * 3);
  for (std::size_t f = 0; f < faces; ++f) {
    const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(static_cast<std::uint32_t>(f)));
    for (int c = 0; c < 3; ++c) indices[3 * f + c] = face[c].value();
  }
  const int view = add_decoded_buffer_view(model, bytes_of(indices.data(), indices.size() * 4));
  tinygltf::Accessor& target = model->accessors[p->indices];
  target.bufferView = view;
  target.byteOffset = 0;
  target.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  target.normalized = false;
}

void decode_primitive(const GltfReader& reader, tinygltf::Model* model, std::size_t mesh_index,
                      std::size_t primitive_index) {
  const std::string what =
      "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(primitive_index);
  const tinygltf::Value& e =
      model->meshes[mesh_index].primitives[primitive_index].extensions.at(kDraco);
  if (!e.IsObject() || !e.Has("attributes") || !e.Get("attributes").IsObject()) {
    reader.fail(what + ": " + kDraco + " needs a bufferView and an attributes object");
  }
  const auto view = extension_count(reader, e, "bufferView", what + " " + kDraco);
  if (!view) reader.fail(what + ": " + kDraco + " needs a bufferView and an attributes object");
  const int mode = model->meshes[mesh_index].primitives[primitive_index].mode;
  if (mode != TINYGLTF_MODE_TRIANGLES) {
    reader.fail(what + ": a Draco primitive of mode " + std::to_string(mode) +
                " (only triangles are supported)");
  }
  const auto [data, size] = view_bytes(reader, *model, *view, what + " " + kDraco);

  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(data), size);
  draco::Decoder decoder;
  std::unique_ptr<draco::Mesh> mesh;
  try {
    auto decoded = decoder.DecodeMeshFromBuffer(&buffer);
    if (!decoded.ok()) {
      reader.fail(what + ": the Draco buffer (bufferView " + std::to_string(*view) +
                  ") cannot be decoded: " + decoded.status().error_msg_string());
    }
    mesh = std::move(decoded).value();
  } catch (const std::bad_alloc&) {
    reader.fail(what + ": the Draco buffer (bufferView " + std::to_string(*view) +
                ") asks for more memory than there is");
  }
  if (!mesh) reader.fail(what + ": the Draco buffer holds no mesh");
  const std::size_t element_limit = 3 * reader.limits.max_triangles;
  if (mesh->num_points() > element_limit || mesh->num_faces() > reader.limits.max_triangles) {
    reader.fail(what + ": the Draco mesh of " + std::to_string(mesh->num_points()) +
                " points and " + std::to_string(mesh->num_faces()) +
                " triangles is over the limit");
  }

  const tinygltf::Value& attributes = e.Get("attributes");
  // A copy: the primitive's attributes are read while its accessors are rewritten.
  const std::map<std::string, int> accessors =
      model->meshes[mesh_index].primitives[primitive_index].attributes;
  for (const std::string& name : attributes.Keys()) {
    auto it = accessors.find(name);
    if (it == accessors.end()) continue;  // compressed, but the primitive does not use it
    const auto id = extension_count(reader, attributes, name.c_str(), what + " " + kDraco);
    decode_attribute(reader, model, *mesh, *id, it->second, what + " " + name);
  }
  decode_indices(reader, model, *mesh, &model->meshes[mesh_index].primitives[primitive_index],
                 what + " indices");
}

}  // namespace

void decode_draco_primitives(const GltfReader& reader, tinygltf::Model* model) {
  for (std::size_t m = 0; m < model->meshes.size(); ++m) {
    for (std::size_t k = 0; k < model->meshes[m].primitives.size(); ++k) {
      if (model->meshes[m].primitives[k].extensions.count(kDraco))
        decode_primitive(reader, model, m, k);
    }
  }
}

}  // namespace radlab
