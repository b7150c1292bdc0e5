#include "scene/gltf_builder.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace radlab::gltf_test {
namespace fs = std::filesystem;

namespace {

constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

void put_u32(Bytes* out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out->push_back(static_cast<unsigned char>(v >> (8 * i)));
}

}  // namespace

std::string base64_encode(const Bytes& bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = std::uint32_t{bytes[i]} << 16;
    if (n > 1) v |= std::uint32_t{bytes[i + 1]} << 8;
    if (n > 2) v |= bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += n > 1 ? kAlphabet[(v >> 6) & 63] : '=';
    out += n > 2 ? kAlphabet[v & 63] : '=';
  }
  return out;
}

Bytes base64_decode(const std::string& text) {
  Bytes out;
  std::uint32_t v = 0;
  int bits = 0;
  for (char c : text) {
    const char* p = c == '\0' ? nullptr : std::strchr(kAlphabet, c);
    if (p == nullptr) continue;
    v = (v << 6) | static_cast<std::uint32_t>(p - kAlphabet);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>(v >> bits));
    }
  }
  return out;
}

GltfBuilder::GltfBuilder() {
  doc = {{"asset", {{"version", "2.0"}, {"generator", "radlab tests"}}},
         {"scene", 0},
         {"scenes", nlohmann::json::array({{{"nodes", nlohmann::json::array()}}})}};
}

int GltfBuilder::add_buffer_view(const Bytes& bytes, int byte_stride, int target) {
  while (blob.size() % 4 != 0) blob.push_back(0);
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", blob.size()}, {"byteLength", bytes.size()}};
  if (byte_stride != 0) view["byteStride"] = byte_stride;
  if (target != 0) view["target"] = target;
  blob.insert(blob.end(), bytes.begin(), bytes.end());
  doc["bufferViews"].push_back(view);
  return static_cast<int>(doc["bufferViews"].size()) - 1;
}

int GltfBuilder::add_accessor(int view, int component_type, int count, const std::string& type,
                              int byte_offset) {
  nlohmann::json accessor = {{"componentType", component_type}, {"count", count}, {"type", type}};
  if (view >= 0) accessor["bufferView"] = view;
  if (byte_offset != 0) accessor["byteOffset"] = byte_offset;
  doc["accessors"].push_back(accessor);
  return static_cast<int>(doc["accessors"].size()) - 1;
}

int GltfBuilder::add_positions(const std::vector<glm::vec3>& positions) {
  const int accessor = add_normals(positions);
  glm::vec3 lo = positions.at(0), hi = positions.at(0);
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  doc["accessors"][accessor]["min"] = {lo.x, lo.y, lo.z};
  doc["accessors"][accessor]["max"] = {hi.x, hi.y, hi.z};
  return accessor;
}

int GltfBuilder::add_normals(const std::vector<glm::vec3>& normals) {
  std::vector<float> floats;
  for (const glm::vec3& n : normals) floats.insert(floats.end(), {n.x, n.y, n.z});
  const int view = add_buffer_view(bytes_of(floats), 0, kArrayBuffer);
  return add_accessor(view, kFloat, static_cast<int>(normals.size()), "VEC3");
}

nlohmann::json GltfBuilder::primitive(int positions, int indices, int material, int normals,
                                      int mode) {
  nlohmann::json p = {{"attributes", {{"POSITION", positions}}}, {"mode", mode}};
  if (normals >= 0) p["attributes"]["NORMAL"] = normals;
  if (indices >= 0) p["indices"] = indices;
  if (material >= 0) p["material"] = material;
  return p;
}

int GltfBuilder::add_mesh(const nlohmann::json& primitives, const std::string& name) {
  nlohmann::json mesh = {{"primitives", primitives}};
  if (!name.empty()) mesh["name"] = name;
  doc["meshes"].push_back(mesh);
  return static_cast<int>(doc["meshes"].size()) - 1;
}

int GltfBuilder::add_mesh_node(const nlohmann::json& primitives, const nlohmann::json& node) {
  nlohmann::json n = node;
  n["mesh"] = add_mesh(primitives.is_array() ? primitives : nlohmann::json::array({primitives}));
  return add_node(n);
}

int GltfBuilder::add_node(const nlohmann::json& node, bool root) {
  doc["nodes"].push_back(node);
  const int index = static_cast<int>(doc["nodes"].size()) - 1;
  if (root) doc["scenes"][0]["nodes"].push_back(index);
  return index;
}

int GltfBuilder::add_material(const nlohmann::json& material) {
  doc["materials"].push_back(material);
  return static_cast<int>(doc["materials"].size()) - 1;
}

int GltfBuilder::add_camera(const nlohmann::json& camera) {
  doc["cameras"].push_back(camera);
  return static_cast<int>(doc["cameras"].size()) - 1;
}

int GltfBuilder::add_light(const nlohmann::json& light) {
  auto& lights = doc["extensions"]["KHR_lights_punctual"]["lights"];
  lights.push_back(light);
  auto& used = doc["extensionsUsed"];
  if (std::find(used.begin(), used.end(), "KHR_lights_punctual") == used.end()) {
    used.push_back("KHR_lights_punctual");
  }
  return static_cast<int>(lights.size()) - 1;
}

int GltfBuilder::add_triangles(const std::vector<glm::vec3>& positions,
                               const std::vector<std::uint16_t>& indices,
                               const nlohmann::json& node, int material,
                               const std::vector<glm::vec3>& normals) {
  const int pos = add_positions(positions);
  const int nrm = normals.empty() ? -1 : add_normals(normals);
  const int idx = add_indices(indices);
  nlohmann::json n = node;
  n["mesh"] = add_mesh(nlohmann::json::array({primitive(pos, idx, material, nrm)}));
  return add_node(n);
}

nlohmann::json GltfBuilder::with_buffer(const nlohmann::json& uri) const {
  nlohmann::json out = doc;
  Bytes padded = blob;
  while (padded.size() % 4 != 0) padded.push_back(0);
  if (padded.empty() && !out.contains("buffers")) return out;
  nlohmann::json& buffer = out["buffers"][0];
  if (!buffer.contains("byteLength")) buffer["byteLength"] = padded.size();
  if (!buffer.contains("uri") && !uri.is_null()) buffer["uri"] = uri;
  return out;
}

nlohmann::json GltfBuilder::embedded_doc() const {
  Bytes padded = blob;
  while (padded.size() % 4 != 0) padded.push_back(0);
  return with_buffer("data:application/octet-stream;base64," + base64_encode(padded));
}

nlohmann::json GltfBuilder::external_doc(const std::string& bin_name) const {
  return with_buffer(bin_name);
}

nlohmann::json GltfBuilder::glb_doc() const { return with_buffer(nullptr); }

Bytes GltfBuilder::glb_bytes() const {
  std::string json = glb_doc().dump();
  while (json.size() % 4 != 0) json += ' ';
  Bytes bin = blob;
  while (bin.size() % 4 != 0) bin.push_back(0);
  const std::size_t total = 12 + 8 + json.size() + (bin.empty() ? 0 : 8 + bin.size());

  Bytes out;
  put_u32(&out, 0x46546C67);  // "glTF"
  put_u32(&out, 2);
  put_u32(&out, static_cast<std::uint32_t>(total));
  put_u32(&out, static_cast<std::uint32_t>(json.size()));
  put_u32(&out, 0x4E4F534A);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  if (!bin.empty()) {
    put_u32(&out, static_cast<std::uint32_t>(bin.size()));
    put_u32(&out, 0x004E4942);  // "BIN\0"
    out.insert(out.end(), bin.begin(), bin.end());
  }
  return out;
}

std::string GltfBuilder::write_embedded(const std::string& path) const {
  write_file(path, embedded_doc().dump(1));
  return path;
}

std::string GltfBuilder::write_external(const std::string& path) const {
  const fs::path p(path);
  const std::string bin_name = p.stem().string() + ".bin";
  Bytes padded = blob;
  while (padded.size() % 4 != 0) padded.push_back(0);
  write_file((p.parent_path() / bin_name).string(), padded);
  write_file(path, external_doc(bin_name).dump(1));
  return path;
}

std::string GltfBuilder::write_glb(const std::string& path) const {
  write_file(path, glb_bytes());
  return path;
}

::testing::AssertionResult vec3_near(glm::vec3 actual, glm::vec3 expected, float tolerance) {
  const glm::vec3 d = glm::abs(actual - expected);
  if (d.x <= tolerance && d.y <= tolerance && d.z <= tolerance) {
    return ::testing::AssertionSuccess();
  }
  return ::testing::AssertionFailure()
         << "(" << actual.x << ", " << actual.y << ", " << actual.z << ") is not within "
         << tolerance << " of (" << expected.x << ", " << expected.y << ", " << expected.z << ")";
}

const Surface* find_surface(const Scene& scene, const std::string& name) {
  for (const Surface& s : scene.surfaces) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::vector<std::string> surface_names(const Scene& scene) {
  std::vector<std::string> names;
  for (const Surface& s : scene.surfaces) names.push_back(s.name);
  return names;
}

glm::vec3 geometric_normal(const Surface& surface, std::size_t t) {
  const glm::uvec3 tri = surface.triangles.at(t);
  const glm::vec3 a = surface.positions.at(tri.x);
  return glm::cross(surface.positions.at(tri.y) - a, surface.positions.at(tri.z) - a);
}

bool any_contains(const std::vector<std::string>& lines, const std::string& fragment) {
  for (const std::string& line : lines) {
    if (line.find(fragment) != std::string::npos) return true;
  }
  return false;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += "\n  " + line;
  return out.empty() ? "(none)" : out;
}

std::string fresh_test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = info ? std::string(info->test_suite_name()) + "." + info->name() : "no_test";
  for (char& c : name) {
    if (c == '/' || c == '\\') c = '_';
  }
  const fs::path dir = fs::path(RADLAB_TEST_OUTPUT_DIR) / "scene" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

void write_file(const std::string& path, const Bytes& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

void write_file(const std::string& path, const std::string& text) {
  write_file(path, Bytes(text.begin(), text.end()));
}

Bytes read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

}  // namespace radlab::gltf_test
