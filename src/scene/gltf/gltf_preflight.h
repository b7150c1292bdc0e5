#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace radlab {

// The checks radlab makes before tinygltf sees a file, for what tinygltf 2.7 does not guard:
// a lying .glb header, required extensions radlab cannot honour, and URIs that would read
// outside the scene's folder (absolute, `..`, or remote). Throws Error.
struct GltfFileBytes {
  std::vector<unsigned char> bytes;
  bool binary = false;  // a .glb container, whatever the file's extension
};

GltfFileBytes preflight_gltf(const std::string& path, std::size_t max_file_bytes);

// The same checks on bytes already in memory, named `path` in messages; true for a .glb.
bool check_gltf_bytes(const std::string& path, const std::vector<unsigned char>& bytes);

// The extensions radlab understands; any other in extensionsRequired is refused.
const std::vector<std::string>& supported_gltf_extensions();

// Why a buffer or image URI may not be followed, or an empty string when it may.
std::string uri_problem(const std::string& uri);

}  // namespace radlab
