#include "scene/gltf/gltf_loader.h"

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
#include "scene/gltf/gltf_compression.h"
#include "scene/gltf/gltf_csg.h"
#include "scene/gltf/gltf_preflight.h"
#include "scene/gltf/gltf_reader.h"

namespace radlab {
namespace {

namespace fs = std::filesystem;

// Step 1, parsing with tinygltf inside the scene's folder, is parse_gltf_model (gltf_parse.cpp).

// ---------------------------------------------------------------------------------------------
// Step 2: walk the node hierarchy, turning each mesh primitive into a world-space surface.
// (Its per-node pieces, transforms, triangles and normals, are in gltf_node_geometry.cpp.)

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
  tinygltf::Model model = parse_gltf_model(path, patched ? *patched : file, limits, warnings);
  const GltfReader reader{model, path, warnings, limits};
  decode_meshopt_views(reader, &model);
  decode_draco_primitives(reader, &model);

  SceneBuilder builder{reader, {}, -1, {}, {}, 0, 0.0};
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
