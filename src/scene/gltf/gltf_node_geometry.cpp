// The pieces of a glTF node the scene builder turns into a surface: its transform, its
// primitive's triangles, and the geometry's clean-up (degenerate triangles, missing normals).

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "scene/gltf/gltf_reader.h"

namespace radlab {

glm::mat4 local_matrix(const GltfReader& reader, const tinygltf::Node& node,
                       const std::string& name) {
  glm::dmat4 m(1.0);
  if (node.matrix.size() == 16) {
    m = glm::make_mat4(node.matrix.data());  // both column-major
  } else {
    glm::dvec3 t(0.0), s(1.0);
    glm::dquat r(1.0, 0.0, 0.0, 0.0);
    if (node.translation.size() == 3) t = glm::make_vec3(node.translation.data());
    if (node.scale.size() == 3) s = glm::make_vec3(node.scale.data());
    if (node.rotation.size() == 4) {
      // glTF stores x, y, z, w; glm's constructor takes w first.
      r = glm::dquat(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2]);
      const double len = glm::length(r);
      if (!(len > 1e-12)) reader.fail("node '" + name + "': rotation quaternion is zero or NaN");
      r /= len;
    }
    m = glm::translate(glm::dmat4(1.0), t) * glm::mat4_cast(r) * glm::scale(glm::dmat4(1.0), s);
  }
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) reader.fail("node '" + name + "': transform is not finite");
    }
  }
  return glm::mat4(m);
}

std::vector<glm::uvec3> triangles_of(const GltfReader& reader, int mode,
                                     const std::vector<std::uint32_t>& idx,
                                     const std::string& what) {
  std::vector<glm::uvec3> tris;
  const std::size_t n = idx.size();
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (n % 3 != 0) reader.warn(what + ": " + std::to_string(n % 3) + " trailing indices ignored");
    for (std::size_t i = 0; i + 2 < n; i += 3) tris.emplace_back(idx[i], idx[i + 1], idx[i + 2]);
  } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
    // Every other triangle of a strip is flipped so that all keep the first one's winding.
    for (std::size_t i = 0; i + 2 < n; ++i) {
      if (i % 2 == 0)
        tris.emplace_back(idx[i], idx[i + 1], idx[i + 2]);
      else
        tris.emplace_back(idx[i + 1], idx[i], idx[i + 2]);
    }
  } else {  // fan
    for (std::size_t i = 1; i + 1 < n; ++i) tris.emplace_back(idx[0], idx[i], idx[i + 1]);
  }
  return tris;
}

std::vector<glm::vec3> as_vec3(const std::vector<float>& f) {
  std::vector<glm::vec3> v(f.size() / 3);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = glm::vec3(f[3 * i], f[3 * i + 1], f[3 * i + 2]);
  return v;
}

// Drops zero-area triangles, and replaces missing or broken normals by flat ones (glTF 2.0
// §3.7.2.1: "client implementations MUST calculate flat normals"), which needs every triangle
// to own its vertices.
void finish_geometry(const GltfReader& reader, bool has_normals, Surface* s) {
  std::vector<glm::uvec3> kept;
  for (const glm::uvec3& t : s->triangles) {
    const glm::vec3 e1 = s->positions[t.y] - s->positions[t.x];
    const glm::vec3 e2 = s->positions[t.z] - s->positions[t.x];
    const float scale = std::max(glm::dot(e1, e1), glm::dot(e2, e2));
    const glm::vec3 n = glm::cross(e1, e2);
    // Relative test: a sliver is kept, a triangle with (numerically) collinear corners is not.
    // Non-finite (coordinates near the float limit) counts as degenerate too.
    if (std::isfinite(glm::dot(n, n)) && glm::dot(n, n) > 1e-14f * scale * scale && scale > 0.0f) {
      kept.push_back(t);
    }
  }
  if (kept.size() != s->triangles.size()) {
    reader.warn("surface '" + s->name + "': dropped " +
                std::to_string(s->triangles.size() - kept.size()) + " degenerate triangles");
  }
  s->triangles = std::move(kept);

  bool normals_ok = has_normals;
  for (std::size_t i = 0; normals_ok && i < s->normals.size(); ++i) {
    const float len = glm::length(s->normals[i]);
    if (!std::isfinite(len) || len < 1e-6f)
      normals_ok = false;
    else
      s->normals[i] /= len;
  }
  if (has_normals && !normals_ok) {
    reader.warn("surface '" + s->name + "': zero or non-finite normals replaced by flat ones");
  }
  if (normals_ok) return;

  Surface flat;
  for (const glm::uvec3& t : s->triangles) {
    const glm::vec3 a = s->positions[t.x], b = s->positions[t.y], c = s->positions[t.z];
    const glm::vec3 n = glm::normalize(glm::cross(b - a, c - a));
    const auto base = static_cast<unsigned>(flat.positions.size());
    flat.positions.insert(flat.positions.end(), {a, b, c});
    flat.normals.insert(flat.normals.end(), {n, n, n});
    flat.triangles.emplace_back(base, base + 1, base + 2);
    for (int set = 0; set < 2; ++set) {
      const auto& uv = s->texcoords[set];
      if (!uv.empty())
        flat.texcoords[set].insert(flat.texcoords[set].end(), {uv[t.x], uv[t.y], uv[t.z]});
    }
  }
  s->positions = std::move(flat.positions);
  s->normals = std::move(flat.normals);
  s->triangles = std::move(flat.triangles);
  s->texcoords = std::move(flat.texcoords);
}

// radlab's own node extras: {"radlab": {"sphere": true}} asks the ray tracer for an exact
// sphere in place of the mesh. Anything else there is ignored, as extras must be.
bool marked_as_sphere(const tinygltf::Node& node) {
  if (!node.extras.IsObject() || !node.extras.Has("radlab")) return false;
  const tinygltf::Value& radlab = node.extras.Get("radlab");
  if (!radlab.IsObject() || !radlab.Has("sphere")) return false;
  const tinygltf::Value& sphere = radlab.Get("sphere");
  return sphere.IsBool() && sphere.Get<bool>();
}

// {"radlab": {"analytic_radiance": [r, g, b]}}: a known exact answer, for the bench. Ignored
// unless it is three finite, non-negative numbers.
std::optional<glm::vec3> analytic_radiance(const tinygltf::Node& node) {
  if (!node.extras.IsObject() || !node.extras.Has("radlab")) return std::nullopt;
  const tinygltf::Value& radlab = node.extras.Get("radlab");
  if (!radlab.IsObject() || !radlab.Has("analytic_radiance")) return std::nullopt;
  const tinygltf::Value& v = radlab.Get("analytic_radiance");
  if (!v.IsArray() || v.ArrayLen() != 3) return std::nullopt;
  glm::vec3 out;
  for (int c = 0; c < 3; ++c) {
    const tinygltf::Value& x = v.Get(c);
    if (!x.IsNumber()) return std::nullopt;
    out[c] = static_cast<float>(x.GetNumberAsDouble());
    if (!std::isfinite(out[c]) || out[c] < 0.0f) return std::nullopt;
  }
  return out;
}

}  // namespace radlab
