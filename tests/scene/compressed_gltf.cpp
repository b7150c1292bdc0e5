#include "scene/compressed_gltf.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <draco/compression/encode.h>
#include <draco/mesh/mesh.h>
#include <meshoptimizer.h>
#include <glm/geometric.hpp>

namespace radlab::gltf_test {
namespace {

constexpr const char* kDraco = "KHR_draco_mesh_compression";
constexpr const char* kMeshopt = "EXT_meshopt_compression";

void require_extension(GltfBuilder* b, const char* name) {
  for (const char* key : {"extensionsUsed", "extensionsRequired"}) {
    auto& list = b->doc[key];
    if (std::find(list.begin(), list.end(), name) == list.end()) list.push_back(name);
  }
}

int add_draco_attribute(draco::Mesh* mesh, draco::GeometryAttribute::Type type,
                        const std::vector<glm::vec3>& values) {
  draco::GeometryAttribute a;
  a.Init(type, nullptr, 3, draco::DT_FLOAT32, false, sizeof(float) * 3, 0);
  const int id = mesh->AddAttribute(a, true, static_cast<std::uint32_t>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) {
    mesh->attribute(id)->SetAttributeValue(
        draco::AttributeValueIndex(static_cast<std::uint32_t>(i)), &values[i]);
  }
  return static_cast<int>(mesh->attribute(id)->unique_id());
}

bool less(const glm::vec3& a, const glm::vec3& b) {
  if (a.x != b.x) return a.x < b.x;
  if (a.y != b.y) return a.y < b.y;
  return a.z < b.z;
}

}  // namespace

TestMesh bumpy_grid(int n) {
  TestMesh m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const float x = static_cast<float>(i) / n, y = static_cast<float>(j) / n;
      const float z = 0.25f * std::sin(3.0f * x) * std::cos(2.0f * y);
      m.positions.emplace_back(x, y, z);
      const glm::vec3 dx(1.0f, 0.0f, 0.75f * std::cos(3.0f * x) * std::cos(2.0f * y));
      const glm::vec3 dy(0.0f, 1.0f, -0.5f * std::sin(3.0f * x) * std::sin(2.0f * y));
      m.normals.push_back(glm::normalize(glm::cross(dx, dy)));
    }
  }
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  }
  return m;
}

int add_plain_mesh(GltfBuilder* b, const TestMesh& mesh, const std::string& name) {
  const int pos = b->add_positions(mesh.positions);
  const int nrm = b->add_normals(mesh.normals);
  const int idx =
      b->add_indices(std::vector<std::uint16_t>(mesh.indices.begin(), mesh.indices.end()));
  return b->add_mesh_node(GltfBuilder::primitive(pos, idx, -1, nrm), {{"name", name}});
}

Bytes draco_encode(const TestMesh& m, int position_bits, int* position_id, int* normal_id) {
  draco::Mesh mesh;
  mesh.set_num_points(static_cast<std::uint32_t>(m.positions.size()));
  *position_id = add_draco_attribute(&mesh, draco::GeometryAttribute::POSITION, m.positions);
  *normal_id = add_draco_attribute(&mesh, draco::GeometryAttribute::NORMAL, m.normals);
  for (std::size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    mesh.AddFace({draco::PointIndex(m.indices[t]), draco::PointIndex(m.indices[t + 1]),
                  draco::PointIndex(m.indices[t + 2])});
  }
  draco::Encoder encoder;
  if (position_bits > 0)
    encoder.SetAttributeQuantization(draco::GeometryAttribute::POSITION, position_bits);
  draco::EncoderBuffer out;
  const draco::Status status = encoder.EncodeMeshToBuffer(mesh, &out);
  if (!status.ok()) throw std::runtime_error("draco: " + status.error_msg_string());
  return Bytes(out.data(), out.data() + out.size());
}

int add_draco_mesh(GltfBuilder* b, const TestMesh& mesh, const std::string& name,
                   int position_bits) {
  int position_id = 0, normal_id = 0;
  const int view = b->add_buffer_view(draco_encode(mesh, position_bits, &position_id, &normal_id));
  const int count = static_cast<int>(mesh.positions.size());
  const int pos = b->add_accessor(-1, kFloat, count, "VEC3");
  const int nrm = b->add_accessor(-1, kFloat, count, "VEC3");
  const int idx =
      b->add_accessor(-1, kUnsignedShort, static_cast<int>(mesh.indices.size()), "SCALAR");
  nlohmann::json primitive = GltfBuilder::primitive(pos, idx, -1, nrm);
  primitive["extensions"][kDraco] = {
      {"bufferView", view}, {"attributes", {{"POSITION", position_id}, {"NORMAL", normal_id}}}};
  require_extension(b, kDraco);
  return b->add_mesh_node(primitive, {{"name", name}});
}

int add_meshopt_view(GltfBuilder* b, const Bytes& raw, std::size_t stride, const std::string& mode,
                     const std::string& filter, int target) {
  const std::size_t count = raw.size() / stride;
  Bytes encoded;
  if (mode == "ATTRIBUTES") {
    encoded.resize(meshopt_encodeVertexBufferBound(count, stride));
    encoded.resize(
        meshopt_encodeVertexBuffer(encoded.data(), encoded.size(), raw.data(), count, stride));
  } else {
    std::vector<unsigned int> indices(count);
    for (std::size_t i = 0; i < count; ++i) {
      indices[i] = stride == 2 ? (raw[2 * i] | raw[2 * i + 1] << 8)
                               : (raw[4 * i] | raw[4 * i + 1] << 8 | raw[4 * i + 2] << 16 |
                                  static_cast<unsigned>(raw[4 * i + 3]) << 24);
    }
    const std::size_t vertices = *std::max_element(indices.begin(), indices.end()) + 1;
    encoded.resize(meshopt_encodeIndexBufferBound(count, vertices));
    encoded.resize(
        mode == "TRIANGLES"
            ? meshopt_encodeIndexBuffer(encoded.data(), encoded.size(), indices.data(), count)
            : meshopt_encodeIndexSequence(encoded.data(), encoded.size(), indices.data(), count));
  }
  while (b->blob.size() % 4 != 0) b->blob.push_back(0);
  const std::size_t at = b->blob.size();
  b->blob.insert(b->blob.end(), encoded.begin(), encoded.end());

  nlohmann::json& fallback = b->doc["buffers"][1];
  std::size_t fallback_length = fallback.value("byteLength", std::size_t{0});
  nlohmann::json view = {
      {"buffer", 1}, {"byteOffset", fallback_length}, {"byteLength", raw.size()}};
  if (mode == "ATTRIBUTES") view["byteStride"] = stride;
  if (target != 0) view["target"] = target;
  nlohmann::json ext = {{"buffer", 0},          {"byteOffset", at}, {"byteLength", encoded.size()},
                        {"byteStride", stride}, {"count", count},   {"mode", mode}};
  if (filter != "NONE") ext["filter"] = filter;
  view["extensions"][kMeshopt] = ext;
  fallback_length += (raw.size() + 3) / 4 * 4;
  fallback["byteLength"] = fallback_length;
  b->doc["bufferViews"].push_back(view);
  return static_cast<int>(b->doc["bufferViews"].size()) - 1;
}

GltfBuilder meshopt_compressed(const GltfBuilder& plain) {
  GltfBuilder out;
  out.doc = plain.doc;
  out.doc["bufferViews"] = nlohmann::json::array();
  out.doc["buffers"] = {nlohmann::json::object(),
                        {{"byteLength", 0}, {"extensions", {{kMeshopt, {{"fallback", true}}}}}}};
  require_extension(&out, kMeshopt);
  const nlohmann::json& views = plain.doc["bufferViews"];
  for (std::size_t v = 0; v < views.size(); ++v) {
    const nlohmann::json& view = views[v];
    const std::size_t offset = view["byteOffset"], length = view["byteLength"];
    const Bytes raw(plain.blob.begin() + offset, plain.blob.begin() + offset + length);
    const int target = view.value("target", 0);
    // The accessor on this view gives the element size.
    std::size_t element = 0;
    for (const auto& a : plain.doc["accessors"]) {
      if (a.value("bufferView", -1) != static_cast<int>(v)) continue;
      const int type = a["componentType"];
      const std::size_t bytes = type == kFloat || type == kUnsignedInt ? 4
                                : type == kUnsignedShort               ? 2
                                                                       : 1;
      const std::string t = a["type"];
      element = bytes * (t == "VEC3" ? 3 : t == "VEC2" ? 2 : t == "VEC4" ? 4 : 1);
    }
    const bool indices = target == kElementArrayBuffer;
    add_meshopt_view(&out, raw, view.value("byteStride", element),
                     indices ? "TRIANGLES" : "ATTRIBUTES", "NONE", target);
  }
  return out;
}

int add_meshopt_octahedral_normals(GltfBuilder* b, const std::vector<glm::vec3>& normals) {
  std::vector<float> xyzw;
  for (const glm::vec3& n : normals) xyzw.insert(xyzw.end(), {n.x, n.y, n.z, 0.0f});
  Bytes filtered(normals.size() * 8);
  meshopt_encodeFilterOct(filtered.data(), normals.size(), 8, 16, xyzw.data());
  const int view = add_meshopt_view(b, filtered, 8, "ATTRIBUTES", "OCTAHEDRAL", kArrayBuffer);
  const int accessor = b->add_accessor(view, 5122, static_cast<int>(normals.size()), "VEC3");
  b->doc["accessors"][accessor]["normalized"] = true;
  return accessor;
}

std::vector<std::vector<Corner>> canonical_triangles(const Scene& scene) {
  std::vector<std::vector<Corner>> out;
  for (const Surface& s : scene.surfaces) {
    for (const glm::uvec3& t : s.triangles) {
      std::vector<Corner> c;
      for (int k = 0; k < 3; ++k) c.push_back({s.positions[t[k]], s.normals[t[k]]});
      const auto first = std::min_element(c.begin(), c.end(), [](const Corner& a, const Corner& b) {
        return less(a.position, b.position);
      });
      std::rotate(c.begin(), first, c.end());
      out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    for (int k = 0; k < 3; ++k) {
      if (a[k].position != b[k].position) return less(a[k].position, b[k].position);
    }
    return false;
  });
  return out;
}

void expect_same_triangles(const Scene& actual, const Scene& expected, float position_tolerance,
                           float normal_tolerance) {
  const auto a = canonical_triangles(actual), e = canonical_triangles(expected);
  ASSERT_EQ(a.size(), e.size());
  for (std::size_t t = 0; t < a.size(); ++t) {
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(vec3_near(a[t][k].position, e[t][k].position, position_tolerance))
          << "triangle " << t << " corner " << k;
      ASSERT_TRUE(vec3_near(a[t][k].normal, e[t][k].normal, normal_tolerance))
          << "triangle " << t << " corner " << k;
    }
  }
}

}  // namespace radlab::gltf_test
