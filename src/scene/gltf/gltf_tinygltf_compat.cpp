// Compressed glTF as tinygltf 2.7 accepts it: the JSON rewritten where the compression
// extensions leave out what tinygltf insists on (see prepared_for_tinygltf).

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <nlohmann/json.hpp>

#include "scene/gltf/gltf_compression.h"
#include "scene/little_endian.h"

namespace radlab {
namespace {

using json = nlohmann::json;

void put_u32(std::vector<unsigned char>* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<unsigned char>(v >> (8 * i)));
}

bool mentions(std::vector<unsigned char>::const_iterator begin,
              std::vector<unsigned char>::const_iterator end, const std::string& name) {
  return std::search(begin, end, name.begin(), name.end()) != end;
}

const json* object_member(const json& j, const char* key) {
  if (!j.is_object()) return nullptr;
  const auto it = j.find(key);
  return it != j.end() && it->is_object() ? &*it : nullptr;
}

bool is_meshopt_fallback(const json& buffer) {
  if (!buffer.is_object() || buffer.contains("uri")) return false;
  const json* ext = object_member(buffer, "extensions");
  const json* meshopt = ext ? object_member(*ext, "EXT_meshopt_compression") : nullptr;
  return meshopt && meshopt->value("fallback", false) == true;
}

bool stub_meshopt_fallbacks(json* doc) {
  bool changed = false;
  auto buffers = doc->find("buffers");
  if (buffers == doc->end() || !buffers->is_array()) return false;
  for (json& buffer : *buffers) {
    if (!is_meshopt_fallback(buffer)) continue;
    buffer["uri"] = "data:application/octet-stream;base64,AAAAAA==";  // four zero bytes
    buffer["byteLength"] = 4;
    changed = true;
  }
  return changed;
}

bool point_draco_indices_at_their_buffer_view(json* doc) {
  bool changed = false;
  auto meshes = doc->find("meshes");
  auto accessors = doc->find("accessors");
  auto views = doc->find("bufferViews");
  if (meshes == doc->end() || !meshes->is_array() || accessors == doc->end() ||
      !accessors->is_array() || views == doc->end() || !views->is_array() || views->empty()) {
    return false;
  }
  for (const json& mesh : *meshes) {
    const auto primitives = mesh.is_object() ? mesh.find("primitives") : mesh.end();
    if (!mesh.is_object() || primitives == mesh.end() || !primitives->is_array()) continue;
    for (const json& p : *primitives) {
      const json* ext = object_member(p, "extensions");
      const json* draco = ext ? object_member(*ext, "KHR_draco_mesh_compression") : nullptr;
      const auto indices = p.is_object() ? p.find("indices") : p.end();
      if (!draco || indices == p.end() || !indices->is_number_unsigned()) continue;
      const std::uint64_t a = indices->get<std::uint64_t>();
      if (a >= accessors->size() || !(*accessors)[a].is_object() ||
          (*accessors)[a].contains("bufferView")) {
        continue;
      }
      // Any view in range does; decoding checks the Draco one and reports it if it is not.
      const auto view = draco->find("bufferView");
      const bool usable = view != draco->end() && view->is_number_unsigned() &&
                          view->get<std::uint64_t>() < views->size();
      (*accessors)[a]["bufferView"] = usable ? view->get<std::uint64_t>() : 0;
      changed = true;
    }
  }
  return changed;
}

}  // namespace

std::optional<GltfFileBytes> prepared_for_tinygltf(const GltfFileBytes& file) {
  // The container and the JSON passed the preflight checks, so both parse.
  std::size_t json_start = 0, json_length = file.bytes.size();
  if (file.binary) {
    json_start = 20;
    json_length = read_u32(&file.bytes[12]);
  }
  const auto begin = file.bytes.begin() + static_cast<std::ptrdiff_t>(json_start);
  // Extensions are named in the JSON only: a .glb's binary chunk is not searched (an 18 MB
  // model's took 17 ms, twice).
  const auto json_end = begin + static_cast<std::ptrdiff_t>(json_length);
  if (!mentions(begin, json_end, "EXT_meshopt_compression") &&
      !mentions(begin, json_end, "KHR_draco_mesh_compression")) {
    return std::nullopt;
  }
  json doc = json::parse(begin, begin + static_cast<std::ptrdiff_t>(json_length), nullptr,
                         /*allow_exceptions=*/false);
  if (!doc.is_object()) return std::nullopt;
  const bool fallbacks = stub_meshopt_fallbacks(&doc);
  const bool indices = point_draco_indices_at_their_buffer_view(&doc);
  if (!fallbacks && !indices) return std::nullopt;

  GltfFileBytes out;
  out.binary = file.binary;
  std::string text = doc.dump();
  if (!file.binary) {
    out.bytes.assign(text.begin(), text.end());
    return out;
  }
  while (text.size() % 4 != 0) text += ' ';
  // The chunks after JSON as they were, up to the length the header gives.
  const std::size_t rest = json_start + json_length;
  const std::size_t end = read_u32(&file.bytes[8]);
  put_u32(&out.bytes, read_u32(&file.bytes[0]));
  put_u32(&out.bytes, read_u32(&file.bytes[4]));
  put_u32(&out.bytes, static_cast<std::uint32_t>(20 + text.size() + (end - rest)));
  put_u32(&out.bytes, static_cast<std::uint32_t>(text.size()));
  put_u32(&out.bytes, read_u32(&file.bytes[16]));
  out.bytes.insert(out.bytes.end(), text.begin(), text.end());
  out.bytes.insert(out.bytes.end(), file.bytes.begin() + static_cast<std::ptrdiff_t>(rest),
                   file.bytes.begin() + static_cast<std::ptrdiff_t>(end));
  return out;
}

}  // namespace radlab
