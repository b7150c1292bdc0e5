#pragma once

// Internal to the glTF loader: compressed geometry (KHR_draco_mesh_compression, decoded with
// Draco in gltf_draco.cpp; EXT_meshopt_compression, decoded with meshoptimizer in
// gltf_meshopt.cpp). Each decodes into buffers of its own, appended to the model, and points the
// accessors or buffer views at them, so that the rest of the loader reads plain glTF and checks
// it as it checks any file. Decoded sizes are checked against what the accessors and views
// declare before anything is written.

#include <optional>
#include <string>
#include <vector>

#include "scene/gltf/gltf_preflight.h"
#include "scene/gltf/gltf_reader.h"

namespace radlab {

// What tinygltf 2.7 refuses in compressed files, made acceptable before it parses them
// (gltf_tinygltf_compat.cpp): EXT_meshopt_compression's fallback buffers, which have no uri
// (their data exists only compressed), each become a tiny embedded buffer that no decoded view
// reads; a KHR_draco_mesh_compression primitive's indices accessor, which has no buffer view
// (its data is in the Draco buffer), is pointed at the Draco buffer view until decoding gives
// it its own. Returns the rewritten file, or nullopt when nothing needed changing. `file` has
// passed the preflight checks.
std::optional<GltfFileBytes> prepared_for_tinygltf(const GltfFileBytes& file);

// Decodes every EXT_meshopt_compression buffer view in place.
void decode_meshopt_views(const GltfReader& reader, tinygltf::Model* model);

// Decodes every KHR_draco_mesh_compression primitive: its attributes' and indices' accessors
// get the decoded data (as floats and unsigned ints).
void decode_draco_primitives(const GltfReader& reader, tinygltf::Model* model);

// Appends a buffer holding `bytes` and a buffer view of all of it; returns the view.
inline int add_decoded_buffer_view(tinygltf::Model* model, std::vector<unsigned char> bytes) {
  tinygltf::Buffer buffer;
  buffer.data = std::move(bytes);
  tinygltf::BufferView view;
  view.buffer = static_cast<int>(model->buffers.size());
  view.byteOffset = 0;
  view.byteLength = buffer.data.size();
  model->buffers.push_back(std::move(buffer));
  model->bufferViews.push_back(view);
  return static_cast<int>(model->bufferViews.size()) - 1;
}

// A non-negative integer property of an extension object: nullopt when absent; fails when it is
// not a whole number in [0, 2^53).
std::optional<std::uint64_t> extension_count(const GltfReader& reader,
                                             const tinygltf::Value& object, const char* key,
                                             const std::string& what);

}  // namespace radlab
