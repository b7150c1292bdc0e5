#pragma once
// Internal to the glTF loader: CSG solids declared in node extras (scene/csg.h has the model).
//   "extras": {"radlab": {"material": M, "csg": TREE, "resolution": N}}
// TREE is {"union": [TREE, ...]}, {"intersection": [TREE, ...]}, {"difference": [TREE, ...]}
// (the first minus all the others), {"sphere": {"center": [x,y,z], "radius": r}},
// {"box": {"min": [x,y,z], "max": [x,y,z]}}, {"cylinder": {"base": [x,y,z], "axis": [x,y,z],
// "height": h, "radius": r}}, {"cone": {...the same...}} (apex at base + h·axis), or
// {"mesh": {"node": i}} (node i's closed mesh, placed by node i's own transform). Any primitive
// may name its own "material" (else the node's M); "resolution" (optional) is the tessellation's
// cells along the solid's longest side. The node's transform applies to the whole tree. A node
// a tree names with "mesh" is consumed by it: it is not drawn on its own.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scene/csg/csg.h"
#include "scene/gltf/gltf_reader.h"

namespace radlab {

// A mesh leaf's geometry: what the loader reads for node i, in that node's own frame.
struct CsgMeshGeometry {
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;
};
using CsgMeshReader = std::function<CsgMeshGeometry(int node)>;

// The solid a node declares, or nothing when its extras hold no csg tree. A malformed tree
// fails the load with a one-line message naming the node and the part that is wrong.
// `material_for` maps a file's material index (-1: none given) to the scene's.
std::optional<CsgSolid> read_csg_solid(const GltfReader& reader, const tinygltf::Node& node,
                                       const std::string& name, const glm::mat4& world,
                                       const std::function<int(int)>& material_for,
                                       const CsgMeshReader& read_mesh);

// Per node of the file: whether some csg tree's mesh leaf names it (then it is not drawn).
std::vector<char> csg_mesh_nodes(const GltfReader& reader);

}  // namespace radlab
