#include "scene/gltf_loader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include "scene/csg/csg_tessellation.h"
#include "scene/finite.h"
#include "scene/gltf_compression.h"
#include "scene/gltf_csg.h"
#include "scene/gltf_preflight.h"
#include "scene/gltf_reader.h"

namespace radlab {
namespace {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// Step 1: parse with tinygltf, reading external files only from inside the scene's folder.

struct FolderJail {
  fs::path root;  // canonical
  std::size_t max_bytes;
};

bool inside(const FolderJail& jail, const std::string& path, fs::path* resolved) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(fs::path(path), ec);
  if (ec) return false;
  const fs::path relative = canonical.lexically_relative(jail.root);
  if (relative.empty() || *relative.begin() == "..") return false;
  *resolved = canonical;
  return true;
}

bool jail_file_exists(const std::string& path, void* user) {
  fs::path resolved;
  std::error_code ec;
  return inside(*static_cast<FolderJail*>(user), path, &resolved) &&
         fs::is_regular_file(resolved, ec);
}

// No "~" or environment expansion: a scene names files relative to itself, nothing else.
std::string jail_expand(const std::string& path, void*) { return path; }

bool jail_read(std::vector<unsigned char>* out, std::string* err, const std::string& path,
               void* user) {
  const auto& jail = *static_cast<FolderJail*>(user);
  fs::path resolved;
  if (!inside(jail, path, &resolved)) {
    if (err) *err = "outside the scene's folder";
    return false;
  }
  std::error_code ec;
  const auto size = fs::file_size(resolved, ec);
  if (ec || size > jail.max_bytes) {
    if (err) *err = ec ? "cannot read" : "larger than the file size limit";
    return false;
  }
  std::ifstream in(resolved, std::ios::binary);
  out->resize(size);
  in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(size));
  if (!in) {
    if (err) *err = "cannot read";
    return false;
  }
  return true;
}

bool jail_write(std::string*, const std::string&, const std::vector<unsigned char>&, void*) {
  return false;
}

// Images are decoded later, by gltf_textures.cpp, and only those a material uses. A URI's bytes
// (a data: URI or a file read through the jail) are kept as they are; an image in a buffer view
// is read from its view then, with the view's range checked (tinygltf 2.7 hands the callback a
// pointer it never checked against the buffer, which is not followed here).
bool keep_image_bytes(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  if (image->bufferView >= 0) return true;
  if (bytes && size > 0) image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

std::string one_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos;) text.replace(i, 1, "; ");
  // tinygltf quotes a data URI it cannot decode in full, which may be megabytes of base64.
  for (std::size_t i = 0; (i = text.find("data:", i)) != std::string::npos; i += 5) {
    const std::size_t end = std::min(text.find_first_of(" ;'\"", text.find(',', i)), text.size());
    if (end - i > 80) text.replace(i + 60, end - i - 60, "...");
  }
  return text;
}

// `file` has passed the preflight checks.
tinygltf::Model parse_model(const std::string& path, const GltfFileBytes& file,
                            const GltfLoadLimits& limits, std::vector<std::string>* warnings) {
  std::error_code ec;
  FolderJail jail{fs::weakly_canonical(fs::absolute(path, ec).parent_path(), ec),
                  limits.max_file_bytes};

  tinygltf::TinyGLTF parser;
  parser.SetFsCallbacks(
      tinygltf::FsCallbacks{jail_file_exists, jail_expand, jail_read, jail_write, &jail});
  parser.SetImageLoader(keep_image_bytes, nullptr);

  tinygltf::Model model;
  std::string err, warn;
  const std::string base_dir = jail.root.string();
  if (file.bytes.size() > 0xFFFFFFFFu) throw Error(path, "file is too large");
  const auto size = static_cast<unsigned>(file.bytes.size());
  const bool ok =
      file.binary
          ? parser.LoadBinaryFromMemory(&model, &err, &warn, file.bytes.data(), size, base_dir)
          : parser.LoadASCIIFromString(&model, &err, &warn,
                                       reinterpret_cast<const char*>(file.bytes.data()), size,
                                       base_dir);
  if (!ok) throw Error(path, one_line(err.empty() ? "cannot parse glTF" : err));
  if (!warn.empty() && warnings) warnings->push_back(one_line(warn));
  return model;
}

// ---------------------------------------------------------------------------------------------
// Step 2: walk the node hierarchy, turning each mesh primitive into a world-space surface.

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

struct SceneBuilder {
  const GltfReader& reader;
  Scene scene;
  int default_material_index = -1;
  std::vector<glm::vec3> camera_forward;  // per scene camera, until the bounds are known
  std::vector<char> csg_meshes;           // per file node: a csg tree's mesh leaf, not drawn
  std::size_t csg_leaf_triangles = 0;  // all mesh leaves' triangles so far (kMaxCsgMeshTriangles)
  double csg_inside_tests = 0.0;       // all tessellations' work so far (kMaxCsgInsideTests)

  int material_for(int index, const std::string& what) {
    if (index >= 0) {
      if (static_cast<std::size_t>(index) >= reader.model.materials.size()) {
        reader.fail(what + ": material " + std::to_string(index) + " out of range");
      }
      return index;
    }
    if (default_material_index < 0) {
      default_material_index = static_cast<int>(scene.materials.size());
      scene.materials.push_back(default_material());
    }
    return default_material_index;
  }

  void add_primitive(const tinygltf::Primitive& p, const std::string& name, const glm::mat4& world,
                     const std::string& what) {
    if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        p.mode != TINYGLTF_MODE_TRIANGLE_FAN) {
      reader.warn(what + ": primitive mode " + std::to_string(p.mode) +
                  " (points or lines) has no area; skipped");
      return;
    }
    auto position_it = p.attributes.find("POSITION");
    if (position_it == p.attributes.end()) reader.fail(what + ": has no POSITION attribute");

    Surface s;
    s.name = name;
    s.material = material_for(p.material, what);
    s.positions = as_vec3(read_float_accessor(reader, position_it->second, 3, what + " POSITION"));
    for (std::size_t i = 0; i < s.positions.size(); ++i) {
      if (!all_finite(s.positions[i])) {
        reader.fail(what + ": POSITION " + std::to_string(i) + " is not finite (NaN or Inf)");
      }
    }
    const std::size_t vertex_count = s.positions.size();

    auto normal_it = p.attributes.find("NORMAL");
    const bool has_normals = normal_it != p.attributes.end();
    if (has_normals) {
      s.normals = as_vec3(read_float_accessor(reader, normal_it->second, 3, what + " NORMAL"));
      if (s.normals.size() != vertex_count) {
        reader.fail(what + ": NORMAL count differs from POSITION count");
      }
    }

    for (int set = 0; set < 2; ++set) {
      const std::string attribute = "TEXCOORD_" + std::to_string(set);
      auto it = p.attributes.find(attribute);
      if (it == p.attributes.end()) continue;
      const std::vector<float> f =
          read_float_accessor(reader, it->second, 2, what + " " + attribute);
      if (f.size() != 2 * vertex_count) {
        reader.fail(what + ": " + attribute + " count differs from POSITION count");
      }
      auto& uv = s.texcoords[set];
      uv.resize(vertex_count);
      for (std::size_t i = 0; i < vertex_count; ++i) {
        uv[i] = glm::vec2(f[2 * i], f[2 * i + 1]);
        if (!std::isfinite(uv[i].x) || !std::isfinite(uv[i].y)) {
          reader.fail(what + ": " + attribute + " " + std::to_string(i) + " is not finite");
        }
      }
    }

    std::vector<std::uint32_t> indices;
    if (p.indices >= 0) {
      indices = read_index_accessor(reader, p.indices, what + " indices");
      for (std::size_t i = 0; i < indices.size(); ++i) {
        if (indices[i] >= vertex_count) {
          reader.fail(what + ": index " + std::to_string(indices[i]) + " (at " + std::to_string(i) +
                      ") is past the vertex count " + std::to_string(vertex_count));
        }
      }
    } else {
      indices.resize(vertex_count);
      for (std::size_t i = 0; i < vertex_count; ++i) indices[i] = static_cast<std::uint32_t>(i);
    }
    s.triangles = triangles_of(reader, p.mode, indices, what);

    // To world space. A mirroring transform (negative determinant) turns the winding inside
    // out, so the triangles are flipped back (glTF 2.0 §3.5.2).
    const glm::mat3 linear(world);
    const float det = glm::determinant(linear);
    const glm::mat3 normal_matrix = det != 0.0f ? glm::transpose(glm::inverse(linear)) : linear;
    for (glm::vec3& v : s.positions) {
      v = glm::vec3(world * glm::vec4(v, 1.0f));
      if (!all_finite(v)) reader.fail(what + ": a world-space position overflows");
    }
    for (glm::vec3& n : s.normals) n = normal_matrix * n;
    if (det < 0.0f) {
      for (glm::uvec3& t : s.triangles) std::swap(t.y, t.z);
    }

    finish_geometry(reader, has_normals && det != 0.0f, &s);
    if (s.triangles.empty()) {
      reader.warn("surface '" + s.name + "': no triangle with area (zero-scale node?); skipped");
      return;
    }
    if (triangle_count(scene) + s.triangles.size() > reader.limits.max_triangles) {
      reader.fail("more than " + std::to_string(reader.limits.max_triangles) +
                  " triangles, over the limit");
    }
    scene.surfaces.push_back(std::move(s));
  }

  // A csg tree's mesh leaf: node i's primitives in its own frame, then taken back out of
  // the scene (the tree consumes them).
  CsgMeshGeometry csg_mesh(int i) {
    const tinygltf::Node& node = reader.model.nodes[i];
    const std::string name = node.name.empty() ? "node" + std::to_string(i) : node.name;
    if (static_cast<std::size_t>(node.mesh) >= reader.model.meshes.size())
      reader.fail("node '" + name + "': mesh " + std::to_string(node.mesh) + " out of range");
    const std::size_t before = scene.surfaces.size();
    const tinygltf::Mesh& mesh = reader.model.meshes[node.mesh];
    for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
      add_primitive(mesh.primitives[k], name, local_matrix(reader, node, name),
                    "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(k));
    }
    CsgMeshGeometry g;
    for (std::size_t s = before; s < scene.surfaces.size(); ++s) {
      const Surface& surface = scene.surfaces[s];
      const auto offset = static_cast<std::uint32_t>(g.positions.size());
      g.positions.insert(g.positions.end(), surface.positions.begin(), surface.positions.end());
      for (const glm::uvec3& t : surface.triangles) g.triangles.push_back(t + offset);
    }
    scene.surfaces.resize(before);
    csg_leaf_triangles += g.triangles.size();
    if (csg_leaf_triangles > kMaxCsgMeshTriangles) {
      reader.fail("node '" + name + "': csg mesh leaves: more than " +
                  std::to_string(kMaxCsgMeshTriangles) + " triangles in all, over the limit");
    }
    return g;
  }

  void add_csg(const tinygltf::Node& node, const std::string& name, const glm::mat4& world) {
    std::optional<CsgSolid> solid = read_csg_solid(
        reader, node, name, world,
        [&](int material) { return material_for(material, "node '" + name + "': csg"); },
        [&](int i) { return csg_mesh(i); });
    if (!solid) return;
    // The tessellation's inside tests each visit every primitive and mesh-leaf triangle.
    double visits = 0.0;
    for (const CsgPrimitive& p : solid->primitives) visits += 1.0 + p.triangles.size();
    const double points = std::pow(solid->resolution + 4.0, 3.0);
    csg_inside_tests += points * visits;
    if (csg_inside_tests > kMaxCsgInsideTests) {
      reader.fail("node '" + name + "': csg: resolution " + std::to_string(solid->resolution) +
                  " over " + std::to_string(solid->primitives.size()) +
                  " primitives is more tessellation work than the limit (lower the resolution)");
    }
    const std::size_t have = triangle_count(scene);
    const std::size_t room =
        reader.limits.max_triangles > have ? reader.limits.max_triangles - have : 0;
    switch (add_csg_solid(&scene, std::move(*solid), room)) {
      case CsgAdded::added:
        break;
      case CsgAdded::empty:
        reader.warn("node '" + name +
                    "': csg: the solid is empty (or under a tessellation cell); skipped");
        return;
      case CsgAdded::over_limit:
        reader.fail("node '" + name + "': csg: the tessellation passes " +
                    std::to_string(reader.limits.max_triangles) + " triangles, over the limit");
    }
    if (triangle_count(scene) > reader.limits.max_triangles) {
      reader.fail("more than " + std::to_string(reader.limits.max_triangles) +
                  " triangles, over the limit");
    }
  }

  void add_node(int index, const glm::mat4& world) {
    const tinygltf::Node& node = reader.model.nodes[index];
    const std::string name = node.name.empty() ? "node" + std::to_string(index) : node.name;
    add_csg(node, name, world);
    if (node.mesh >= 0 && csg_meshes[index]) {
      // A csg tree's mesh: drawn as part of the solid only.
    } else if (node.mesh >= 0) {
      if (static_cast<std::size_t>(node.mesh) >= reader.model.meshes.size()) {
        reader.fail("node '" + name + "': mesh " + std::to_string(node.mesh) + " out of range");
      }
      const tinygltf::Mesh& mesh = reader.model.meshes[node.mesh];
      const bool sphere = marked_as_sphere(node);
      for (std::size_t k = 0; k < mesh.primitives.size(); ++k) {
        const std::string surface_name =
            mesh.primitives.size() > 1 ? name + "/" + std::to_string(k) : name;
        const std::size_t before = scene.surfaces.size();
        add_primitive(mesh.primitives[k], surface_name, world,
                      "mesh " + std::to_string(node.mesh) + " primitive " + std::to_string(k));
        if (scene.surfaces.size() > before) {
          scene.surfaces.back().sphere = sphere;
          scene.surfaces.back().analytic_radiance = analytic_radiance(node);
        }
      }
    } else if (node.mesh < -1) {
      reader.fail("node '" + name + "': mesh " + std::to_string(node.mesh) + " out of range");
    }
    if (node.camera != -1) {
      Camera camera;
      if (read_camera(reader, node.camera, name, world, &camera)) {
        camera_forward.push_back(camera.target - camera.eye);
        scene.cameras.push_back(camera);
      }
    }
    Light light;
    if (read_node_light(reader, node, name, world, &light)) scene.lights.push_back(light);
  }

  // Depth-first over the node forest without recursion, so a deep or cyclic hierarchy in a
  // hostile file can neither overflow the stack nor loop.
  void add_nodes(const std::vector<int>& roots) {
    const auto& nodes = reader.model.nodes;
    std::vector<char> visited(nodes.size(), 0);
    std::vector<std::pair<int, glm::mat4>> stack;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it)
      stack.emplace_back(*it, glm::mat4(1.0f));
    while (!stack.empty()) {
      auto [index, parent] = stack.back();
      stack.pop_back();
      if (index < 0 || static_cast<std::size_t>(index) >= nodes.size()) {
        reader.fail("node " + std::to_string(index) + " out of range");
      }
      if (visited[index]) {
        reader.fail("node " + std::to_string(index) +
                    " is reached twice (a cycle, or a node with two parents)");
      }
      visited[index] = 1;
      const std::string name =
          nodes[index].name.empty() ? "node" + std::to_string(index) : nodes[index].name;
      const glm::mat4 world = parent * local_matrix(reader, nodes[index], name);
      add_node(index, world);
      const auto& children = nodes[index].children;
      for (auto it = children.rbegin(); it != children.rend(); ++it) stack.emplace_back(*it, world);
    }
  }
};

std::vector<int> root_nodes(const GltfReader& reader) {
  const auto& model = reader.model;
  if (!model.scenes.empty()) {
    int which = model.defaultScene;
    if (which < 0) which = 0;
    if (static_cast<std::size_t>(which) >= model.scenes.size()) {
      reader.fail("default scene " + std::to_string(which) + " out of range");
    }
    return model.scenes[which].nodes;
  }
  // No scenes: every node that is nobody's child is a root.
  std::vector<char> is_child(model.nodes.size(), 0);
  for (const auto& n : model.nodes) {
    for (int c : n.children) {
      if (c >= 0 && static_cast<std::size_t>(c) < is_child.size()) is_child[c] = 1;
    }
  }
  std::vector<int> roots;
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  // A node no root reaches hangs in a cycle; it would otherwise vanish without a word.
  std::vector<char> reached(model.nodes.size(), 0);
  std::vector<int> stack = roots;
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    if (reached[i]) continue;
    reached[i] = 1;
    for (int c : model.nodes[i].children) {
      if (c >= 0 && static_cast<std::size_t>(c) < reached.size()) stack.push_back(c);
    }
  }
  for (std::size_t i = 0; i < reached.size(); ++i) {
    if (!reached[i]) reader.fail("node " + std::to_string(i) + " is part of a cycle");
  }
  return roots;
}

// Appends "#2", "#3", ... to repeated surface names, so every surface has its own.
void make_names_unique(std::vector<Surface>* surfaces) {
  std::map<std::string, int> seen;
  for (Surface& s : *surfaces) {
    const int n = ++seen[s.name];
    if (n > 1) s.name += "#" + std::to_string(n);
  }
}

// Parses checked bytes and walks the node hierarchy into the scene.
Scene build_scene(const std::string& path, const GltfFileBytes& file,
                  std::vector<std::string>* warnings, const GltfLoadLimits& limits) {
  const std::optional<GltfFileBytes> patched = prepared_for_tinygltf(file);
  tinygltf::Model model = parse_model(path, patched ? *patched : file, limits, warnings);
  const GltfReader reader{model, path, warnings, limits};
  decode_meshopt_views(reader, &model);
  decode_draco_primitives(reader, &model);

  SceneBuilder builder{reader, {}, -1, {}};
  builder.scene.source = path;
  builder.csg_meshes = csg_mesh_nodes(reader);
  builder.scene.materials = read_materials(reader);
  builder.scene.textures = read_textures(reader, &builder.scene.materials);
  builder.add_nodes(root_nodes(reader));
  make_names_unique(&builder.scene.surfaces);
  if (builder.scene.surfaces.empty()) reader.warn("the scene has no surfaces");

  // Cameras look at the depth of the scene's centre, so orbiting turns about the scene.
  const Bounds bounds = scene_bounds(builder.scene);
  for (std::size_t i = 0; i < builder.scene.cameras.size(); ++i) {
    Camera& c = builder.scene.cameras[i];
    const glm::vec3 forward = builder.camera_forward[i];
    const float depth = glm::dot(bounds.center() - c.eye, forward);
    c.target = c.eye + forward * std::max(depth, 0.1f * std::max(bounds.radius(), 1e-6f));
  }
  return std::move(builder.scene);
}

}  // namespace

Scene load_gltf(const std::string& path, std::vector<std::string>* warnings,
                const GltfLoadLimits& limits) {
  return build_scene(path, preflight_gltf(path, limits.max_file_bytes), warnings, limits);
}

Scene load_gltf_from_memory(std::vector<unsigned char> bytes, const std::string& path,
                            std::vector<std::string>* warnings, const GltfLoadLimits& limits) {
  if (bytes.size() > limits.max_file_bytes) {
    throw Error(path, "file of " + std::to_string(bytes.size()) + " bytes is over the limit of " +
                          std::to_string(limits.max_file_bytes) + " bytes");
  }
  GltfFileBytes file;
  file.binary = check_gltf_bytes(path, bytes);
  file.bytes = std::move(bytes);
  return build_scene(path, file, warnings, limits);
}

}  // namespace radlab
