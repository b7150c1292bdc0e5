#include "scene/gltf/gltf_preflight.h"
#include "scene/little_endian.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.h"

namespace radlab {
namespace {

constexpr std::uint32_t kGlbMagic = 0x46546C67;  // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;
constexpr std::size_t kGlbHeaderBytes = 12;
constexpr std::size_t kChunkHeaderBytes = 8;

std::vector<unsigned char> read_file(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw Error(path, "cannot open file");
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(path, "cannot read file");
  if (static_cast<std::uint64_t>(size) > max_bytes) {
    throw Error(path, "file of " + std::to_string(size) + " bytes is over the limit of " +
                          std::to_string(max_bytes) + " bytes");
  }
  std::vector<unsigned char> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  in.read(reinterpret_cast<char*>(bytes.data()), size);
  if (!in) throw Error(path, "cannot read file");
  return bytes;
}

// The JSON chunk of a .glb, after checking that the container's header tells the truth.
std::string_view glb_json_chunk(const std::string& path, const std::vector<unsigned char>& b) {
  if (b.size() < kGlbHeaderBytes + kChunkHeaderBytes) {
    throw Error(
        path, "truncated .glb: " + std::to_string(b.size()) + " bytes is shorter than its header");
  }
  const std::uint32_t version = read_u32(&b[4]);
  const std::uint32_t length = read_u32(&b[8]);
  if (version != 2) {
    throw Error(path,
                ".glb container version " + std::to_string(version) + " is not supported (need 2)");
  }
  if (length > b.size()) {
    throw Error(path, "truncated .glb: header says " + std::to_string(length) +
                          " bytes, file has " + std::to_string(b.size()));
  }
  if (length < kGlbHeaderBytes + kChunkHeaderBytes) {
    throw Error(path, ".glb header length " + std::to_string(length) + " is too small");
  }
  const std::uint32_t json_length = read_u32(&b[12]);
  const std::uint32_t json_type = read_u32(&b[16]);
  if (json_type != kChunkJson) throw Error(path, ".glb first chunk is not JSON");
  if (json_length > length - kGlbHeaderBytes - kChunkHeaderBytes) {
    throw Error(path, "truncated .glb: JSON chunk of " + std::to_string(json_length) +
                          " bytes overruns the file");
  }
  const std::size_t bin_offset = kGlbHeaderBytes + kChunkHeaderBytes + json_length;
  if (bin_offset + kChunkHeaderBytes <= length) {
    const std::uint32_t bin_length = read_u32(&b[bin_offset]);
    if (bin_length > length - bin_offset - kChunkHeaderBytes) {
      throw Error(path, "truncated .glb: BIN chunk of " + std::to_string(bin_length) +
                            " bytes overruns the file");
    }
  }
  return std::string_view(reinterpret_cast<const char*>(&b[20]), json_length);
}

std::string percent_decode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size() && std::isxdigit(static_cast<unsigned char>(s[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(s[i + 2]))) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

// How deeply arrays and objects nest, strings skipped. tinygltf turns `extras` into its own
// value tree recursively, so a file of 100 000 '[' would overflow the stack there; no glTF
// needs more than a dozen levels, and kMaxJsonDepth leaves extras plenty.
constexpr int kMaxJsonDepth = 256;

int json_nesting_depth(std::string_view text) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

std::string shorten_json_error(const std::string& what) {
  // nlohmann's messages start with "[json.exception.parse_error.101] "; the tag helps nobody.
  const std::size_t close = what.find("] ");
  return close == std::string::npos ? what : what.substr(close + 2);
}

void check_uris(const std::string& path, const nlohmann::json& doc, const char* array) {
  auto it = doc.find(array);
  if (it == doc.end() || !it->is_array()) return;
  for (std::size_t i = 0; i < it->size(); ++i) {
    const nlohmann::json& entry = (*it)[i];
    if (!entry.is_object()) continue;
    auto uri = entry.find("uri");
    if (uri == entry.end() || !uri->is_string()) continue;
    const std::string problem = uri_problem(uri->get<std::string>());
    if (!problem.empty()) {
      throw Error(path, std::string(array) + "[" + std::to_string(i) + "].uri " + problem);
    }
  }
}

}  // namespace

const std::vector<std::string>& supported_gltf_extensions() {
  static const std::vector<std::string> names = {
      "KHR_lights_punctual",   "KHR_materials_emissive_strength",    "KHR_materials_transmission",
      "KHR_materials_ior",     "KHR_draco_mesh_compression",         "EXT_meshopt_compression",
      "KHR_texture_transform", "KHR_materials_diffuse_transmission", "KHR_materials_dispersion"};
  return names;
}

std::string uri_problem(const std::string& raw) {
  if (raw.rfind("data:", 0) == 0) return "";
  const std::string uri = percent_decode(raw);
  const std::string quoted = "'" + raw + "'";
  if (uri.empty()) return "is empty";
  if (uri.find("://") != std::string::npos || uri.rfind("//", 0) == 0) {
    return quoted + " names a remote resource; only files beside the scene are read";
  }
  if (uri[0] == '/' || uri[0] == '\\' ||
      (uri.size() > 1 && std::isalpha(static_cast<unsigned char>(uri[0])) && uri[1] == ':')) {
    return quoted + " is an absolute path; only files beside the scene are read";
  }
  std::size_t start = 0;
  while (start <= uri.size()) {
    std::size_t end = uri.find_first_of("/\\", start);
    if (end == std::string::npos) end = uri.size();
    if (uri.compare(start, end - start, "..") == 0) {
      return quoted + " leaves the scene's folder ('..')";
    }
    start = end + 1;
  }
  return "";
}

GltfFileBytes preflight_gltf(const std::string& path, std::size_t max_file_bytes) {
  GltfFileBytes file;
  file.bytes = read_file(path, max_file_bytes);
  file.binary = check_gltf_bytes(path, file.bytes);
  return file;
}

bool check_gltf_bytes(const std::string& path, const std::vector<unsigned char>& bytes) {
  if (bytes.empty()) throw Error(path, "file is empty");

  std::string_view json_text;
  const bool binary = bytes.size() >= 4 && read_u32(bytes.data()) == kGlbMagic;
  if (binary) {
    json_text = glb_json_chunk(path, bytes);
  } else {
    json_text = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const std::size_t first = json_text.find_first_not_of(" \t\r\n\xEF\xBB\xBF");
    if (first == std::string_view::npos || (json_text[first] != '{' && json_text[first] != '[')) {
      throw Error(path, "not a glTF file (neither JSON nor a .glb container)");
    }
  }
  if (json_nesting_depth(json_text) > kMaxJsonDepth) {
    throw Error(path, "JSON nests deeper than " + std::to_string(kMaxJsonDepth) + " levels");
  }

  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(json_text.begin(), json_text.end());
  } catch (const nlohmann::json::exception& e) {
    throw Error(path, "invalid JSON: " + shorten_json_error(e.what()));
  }
  if (!doc.is_object()) throw Error(path, "not a glTF file (its JSON is not an object)");

  auto asset = doc.find("asset");
  if (asset == doc.end() || !asset->is_object()) {
    throw Error(path, "missing required 'asset' object");
  }
  auto version = asset->find("version");
  if (version == asset->end() || !version->is_string()) {
    throw Error(path, "missing required 'asset.version'");
  }
  if (version->get<std::string>().rfind("2.", 0) != 0) {
    throw Error(path,
                "glTF version " + version->get<std::string>() + " is not supported (need 2.x)");
  }

  auto required = doc.find("extensionsRequired");
  if (required != doc.end() && required->is_array()) {
    const auto& supported = supported_gltf_extensions();
    for (const auto& name : *required) {
      const std::string n = name.is_string() ? name.get<std::string>() : name.dump();
      if (std::find(supported.begin(), supported.end(), n) == supported.end()) {
        throw Error(path, "unsupported required extension " + n);
      }
    }
  }
  check_uris(path, doc, "buffers");
  check_uris(path, doc, "images");
  return binary;
}

}  // namespace radlab
