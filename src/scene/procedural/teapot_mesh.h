#pragma once

#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "scene/procedural/procedural_scenes.h"
#include "scene/scene.h"

namespace radlab {

// The welded teapot in its own units, turned y up ((x, y, z) -> (x, z, -y)), base at the
// origin: the mesh that make_teapot scales and places (the object grid tessellates once and
// places it many times).
struct TeapotMesh {
  std::vector<glm::dvec3> positions, normals;
  std::vector<glm::uvec3> triangles;
};

// N × N quads a patch (N ≥ 2), coincident vertices welded where their normals agree.
TeapotMesh tessellate_teapot(int n);

// The mesh scaled to placement.height, turned by its yaw, its base at placement.base_centre.
Surface place_teapot(const TeapotMesh& mesh, std::string name, int material,
                     const TeapotPlacement& placement);

}  // namespace radlab
