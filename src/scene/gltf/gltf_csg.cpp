// CSG solids from glTF node extras (gltf_csg.h has the schema).

#include "scene/gltf/gltf_csg.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "scene/finite.h"

namespace radlab {
namespace {

const tinygltf::Value* radlab_extras(const tinygltf::Node& node) {
  if (!node.extras.IsObject() || !node.extras.Has("radlab")) return nullptr;
  const tinygltf::Value& radlab = node.extras.Get("radlab");
  return radlab.IsObject() ? &radlab : nullptr;
}

// Reads one tree into a solid, depth first; `where` names the part in messages
// ("csg.difference[1].sphere").
struct TreeReader {
  const GltfReader& reader;
  const std::string& node_name;
  const std::function<int(int)>& material_for;
  const CsgMeshReader& read_mesh;
  int default_material = 0;
  CsgSolid solid;

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    reader.fail("node '" + node_name + "': " + where + ": " + what);
  }

  double number(const tinygltf::Value& object, const std::string& key,
                const std::string& where) const {
    if (!object.Has(key)) fail(where, "\"" + key + "\" is missing");
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsNumber()) fail(where, "\"" + key + "\" is not a number");
    const double x = v.GetNumberAsDouble();
    if (!std::isfinite(x) || std::abs(x) > kMaxCsgMagnitude)
      fail(where, "\"" + key + "\" is not finite or too large");
    return x;
  }

  double positive(const tinygltf::Value& object, const std::string& key,
                  const std::string& where) const {
    const double x = number(object, key, where);
    // Positive as a float too: 1e-50 would read as 0.
    if (!(x > 0.0) || !(static_cast<float>(x) > 0.0f))
      fail(where, "\"" + key + "\" must be positive");
    return x;
  }

  glm::vec3 vec3(const tinygltf::Value& object, const std::string& key,
                 const std::string& where) const {
    if (!object.Has(key)) fail(where, "\"" + key + "\" is missing");
    const tinygltf::Value& v = object.Get(key);
    if (!v.IsArray() || v.ArrayLen() != 3) fail(where, "\"" + key + "\" is not [x, y, z]");
    glm::vec3 out;
    for (int i = 0; i < 3; ++i) {
      const tinygltf::Value& c = v.Get(i);
      if (!c.IsNumber()) fail(where, "\"" + key + "\" is not [x, y, z]");
      const double x = c.GetNumberAsDouble();
      // Checked before the cast: a double beyond float's range has no float value.
      if (!std::isfinite(x) || std::abs(x) > kMaxCsgMagnitude)
        fail(where, "\"" + key + "\" is not finite or too large");
      out[i] = static_cast<float>(x);
    }
    return out;
  }

  int material_of(const tinygltf::Value& object, const std::string& where) const {
    if (!object.Has("material")) return default_material;
    const tinygltf::Value& m = object.Get("material");
    if (!m.IsInt() || m.Get<int>() < 0) fail(where, "\"material\" is not a material index");
    return material_for(m.Get<int>());
  }

  // Cylinders and cones: base, a unit axis, height, radius; the bounds of both end disks.
  void read_axial(const tinygltf::Value& p, const std::string& where, CsgPrimitive* out) const {
    out->base = vec3(p, "base", where);
    const glm::dvec3 axis(vec3(p, "axis", where));
    const double len = glm::length(axis);
    if (!(len > 1e-30)) fail(where, "\"axis\" is zero");
    out->axis = glm::vec3(axis / len);
    out->height = static_cast<float>(positive(p, "height", where));
    out->radius = static_cast<float>(positive(p, "radius", where));
    // A cone's slope r / h enters its quadratic squared: keep it where floats can.
    const double aspect = static_cast<double>(out->radius) / out->height;
    if (aspect > kMaxCsgAspect || aspect < 1.0 / kMaxCsgAspect)
      fail(where, "\"radius\" / \"height\" is beyond 1e6 either way");
    const glm::vec3 top = out->base + out->height * out->axis;
    // A disk of radius r about axis a reaches r·√(1 − a_k²) along axis k.
    const glm::vec3 reach =
        out->radius * glm::sqrt(glm::max(glm::vec3(0.0f), 1.0f - out->axis * out->axis));
    out->bounds.min = glm::min(out->base, top) - reach;
    out->bounds.max = glm::max(out->base, top) + reach;
  }

  void read_mesh_leaf(const tinygltf::Value& p, const std::string& where, CsgPrimitive* out) const {
    if (!p.Has("node") || !p.Get("node").IsInt()) fail(where, "\"node\" is not a node index");
    const int index = p.Get("node").Get<int>();
    if (index < 0 || static_cast<std::size_t>(index) >= reader.model.nodes.size())
      fail(where, "node " + std::to_string(index) + " out of range");
    if (reader.model.nodes[index].mesh < 0)
      fail(where, "node " + std::to_string(index) + " has no mesh");
    CsgMeshGeometry g = read_mesh(index);
    if (g.triangles.empty())
      fail(where, "node " + std::to_string(index) + "'s mesh has no triangles");
    // Closed: after welding equal positions, every edge is shared by exactly two triangles.
    std::map<std::tuple<float, float, float>, std::uint32_t> weld;
    std::vector<std::uint32_t> id(g.positions.size());
    for (std::size_t i = 0; i < g.positions.size(); ++i) {
      const glm::vec3 v = g.positions[i];
      id[i] = weld.emplace(std::make_tuple(v.x, v.y, v.z), static_cast<std::uint32_t>(weld.size()))
                  .first->second;
    }
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
    for (const glm::uvec3& t : g.triangles) {
      const std::uint32_t v[3] = {id[t.x], id[t.y], id[t.z]};
      for (int e = 0; e < 3; ++e) {
        const std::uint32_t a = v[e], b = v[(e + 1) % 3];
        ++edges[{std::min(a, b), std::max(a, b)}];
      }
    }
    for (const auto& [edge, count] : edges) {
      if (count != 2) fail(where, "node " + std::to_string(index) + "'s mesh is not closed");
    }
    out->positions = std::move(g.positions);
    out->triangles = std::move(g.triangles);
    out->bounds.min = glm::vec3(std::numeric_limits<float>::max());
    out->bounds.max = glm::vec3(std::numeric_limits<float>::lowest());
    for (const glm::vec3& v : out->positions) {
      out->bounds.min = glm::min(out->bounds.min, v);
      out->bounds.max = glm::max(out->bounds.max, v);
    }
  }

  int primitive(const std::string& kind, const tinygltf::Value& p, const std::string& where) {
    if (!p.IsObject()) fail(where, "not an object");
    if (solid.primitives.size() >= static_cast<std::size_t>(kMaxCsgPrimitives))
      fail(where, "more than " + std::to_string(kMaxCsgPrimitives) + " primitives");
    CsgPrimitive out;
    out.material = material_of(p, where);
    if (kind == "sphere") {
      out.kind = CsgPrimitive::Kind::sphere;
      out.center = vec3(p, "center", where);
      out.radius = static_cast<float>(positive(p, "radius", where));
      out.bounds = {out.center - out.radius, out.center + out.radius};
    } else if (kind == "box") {
      out.kind = CsgPrimitive::Kind::box;
      out.lo = vec3(p, "min", where);
      out.hi = vec3(p, "max", where);
      const glm::vec3 size = out.hi - out.lo;
      if (glm::any(glm::greaterThanEqual(out.lo, out.hi)) ||
          !(std::min({size.x, size.y, size.z}) > 0.0f))
        fail(where, "\"min\" is not below \"max\"");
      out.bounds = {out.lo, out.hi};
    } else if (kind == "cylinder" || kind == "cone") {
      out.kind = kind == "cylinder" ? CsgPrimitive::Kind::cylinder : CsgPrimitive::Kind::cone;
      read_axial(p, where, &out);
    } else {
      out.kind = CsgPrimitive::Kind::mesh;
      read_mesh_leaf(p, where, &out);
    }
    solid.primitives.push_back(std::move(out));
    CsgNode leaf;
    leaf.primitive = static_cast<int>(solid.primitives.size()) - 1;
    solid.nodes.push_back(std::move(leaf));
    return static_cast<int>(solid.nodes.size()) - 1;
  }

  int tree(const tinygltf::Value& t, const std::string& where, int depth) {
    // The path to here would be a line of 64 "union[0]" steps: name the tree instead.
    if (depth > kMaxCsgDepth) fail("csg", "nested deeper than " + std::to_string(kMaxCsgDepth));
    if (!t.IsObject()) fail(where, "not an object");
    const std::vector<std::string> keys = t.Keys();
    if (keys.size() != 1)
      fail(where,
           "needs exactly one of union, intersection, difference, sphere, box, cylinder, cone, "
           "mesh");
    const std::string& kind = keys.front();
    const std::string here = where + "." + kind;
    const tinygltf::Value& body = t.Get(kind);
    if (kind == "sphere" || kind == "box" || kind == "cylinder" || kind == "cone" || kind == "mesh")
      return primitive(kind, body, here);
    CsgNode op;
    if (kind == "union")
      op.op = CsgNode::Op::union_of;
    else if (kind == "intersection")
      op.op = CsgNode::Op::intersection_of;
    else if (kind == "difference")
      op.op = CsgNode::Op::difference_of;
    else
      fail(where, "unknown \"" + kind + "\"");
    if (!body.IsArray() || body.ArrayLen() == 0) fail(here, "not a non-empty array");
    const int index = static_cast<int>(solid.nodes.size());
    solid.nodes.push_back(op);
    for (std::size_t i = 0; i < body.ArrayLen(); ++i) {
      const int child =
          tree(body.Get(static_cast<int>(i)), here + "[" + std::to_string(i) + "]", depth + 1);
      solid.nodes[index].children.push_back(child);
    }
    return index;
  }
};

// Depth-limited walk of a tree for its mesh leaves' node indices.
void collect_mesh_nodes(const tinygltf::Value& t, int depth, std::vector<char>* out) {
  if (depth > kMaxCsgDepth || !t.IsObject()) return;
  for (const std::string& key : t.Keys()) {
    const tinygltf::Value& body = t.Get(key);
    if (key == "mesh" && body.IsObject() && body.Has("node") && body.Get("node").IsInt()) {
      const int i = body.Get("node").Get<int>();
      if (i >= 0 && static_cast<std::size_t>(i) < out->size()) (*out)[i] = 1;
    } else if (body.IsArray()) {
      for (std::size_t k = 0; k < body.ArrayLen(); ++k)
        collect_mesh_nodes(body.Get(static_cast<int>(k)), depth + 1, out);
    }
  }
}

}  // namespace

std::optional<CsgSolid> read_csg_solid(const GltfReader& reader, const tinygltf::Node& node,
                                       const std::string& name, const glm::mat4& world,
                                       const std::function<int(int)>& material_for,
                                       const CsgMeshReader& read_mesh) {
  const tinygltf::Value* radlab = radlab_extras(node);
  if (!radlab || !radlab->Has("csg")) return std::nullopt;
  if (node.mesh >= 0) reader.fail("node '" + name + "': csg: a csg node has no mesh of its own");
  TreeReader tree{reader, name, material_for, read_mesh};
  if (radlab->Has("material")) {
    const tinygltf::Value& m = radlab->Get("material");
    if (!m.IsInt() || m.Get<int>() < 0)
      reader.fail("node '" + name + "': csg: \"material\" is not a material index");
    tree.default_material = material_for(m.Get<int>());
  } else {
    tree.default_material = material_for(-1);  // glTF's default material, as for a primitive
  }
  if (radlab->Has("resolution")) {
    const tinygltf::Value& r = radlab->Get("resolution");
    if (!r.IsInt() || r.Get<int>() < kMinCsgResolution || r.Get<int>() > kMaxCsgResolution) {
      reader.fail("node '" + name + "': csg: \"resolution\" must be an integer in " +
                  std::to_string(kMinCsgResolution) + "-" + std::to_string(kMaxCsgResolution));
    }
    tree.solid.resolution = r.Get<int>();
  }
  tree.tree(radlab->Get("csg"), "csg", 0);
  CsgSolid solid = std::move(tree.solid);
  solid.name = name;
  solid.to_world = world;
  const glm::mat3 linear(world);
  if (!(std::abs(glm::determinant(linear)) > 0.0f))
    reader.fail("node '" + name + "': csg: the node's transform is singular");
  solid.to_local = glm::inverse(world);
  solid.normal_to_world = glm::transpose(glm::inverse(linear));
  if (!all_finite(solid.to_local) || !all_finite(solid.normal_to_world))
    reader.fail("node '" + name + "': csg: the node's transform is nearly singular");
  assign_csg_signs(&solid);
  return solid;
}

std::vector<char> csg_mesh_nodes(const GltfReader& reader) {
  std::vector<char> used(reader.model.nodes.size(), 0);
  for (const tinygltf::Node& node : reader.model.nodes) {
    const tinygltf::Value* radlab = radlab_extras(node);
    if (radlab && radlab->Has("csg")) collect_mesh_nodes(radlab->Get("csg"), 0, &used);
  }
  return used;
}

}  // namespace radlab
