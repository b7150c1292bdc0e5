#pragma once
// The surface of a CSG solid as triangles, for radiosity and the raster view: marching
// tetrahedra over the solid's inside test on a grid, each crossing found by bisection (so every
// vertex lies on the exact surface), each triangle given to the primitive whose surface it lies
// on (its material; the primitive's exact normals at its vertices, so creases stay sharp).
#include <cstddef>
#include <limits>
#include <vector>

#include "scene/csg/csg.h"
#include "scene/scene.h"

namespace radlab {

struct CsgTessellation {
  std::vector<Surface> surfaces;       // one per material, in world space
  std::vector<int> primitive_surface;  // per primitive: its index in `surfaces`, or -1
  float cell_size = 0.0f;              // the grid's cell, in the solid's frame
  bool over_limit = false;             // stopped at max_triangles: surfaces are incomplete
};

CsgTessellation tessellate_csg(const CsgSolid& solid,
                               std::size_t max_triangles = std::numeric_limits<std::size_t>::max());

// Adds the solid to the scene with its tessellation's surfaces (marked with csg_solid), unless
// the tessellation is empty (an empty solid, or one smaller than a cell) or would pass
// max_triangles: then nothing is added.
enum class CsgAdded { added, empty, over_limit };
CsgAdded add_csg_solid(Scene* scene, CsgSolid solid,
                       std::size_t max_triangles = std::numeric_limits<std::size_t>::max());

}  // namespace radlab
