#pragma once
// Constructive solid geometry: solids made of spheres, boxes, cylinders, cones and closed
// meshes, combined by union, intersection and difference to any depth. A glTF node declares
// one in its extras (scene/gltf/gltf_csg.cpp reads them):
//   "extras": {"radlab": {"material": M, "csg": TREE}}
// The tracers intersect the tree exactly (raytrace/csg_intersect.h: interval lists along the
// ray); radiosity and the raster view see a tessellation of its surface (csg_tessellation.h).
// Everything here is in the solid's own frame (the node's); to_world places it in the scene.
#include <string>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "scene/bounds.h"

namespace radlab {

struct CsgPrimitive {
  enum class Kind { sphere, box, cylinder, cone, mesh };
  Kind kind = Kind::sphere;
  // sphere: center, radius.
  glm::vec3 center{0.0f};
  float radius = 0.0f;  // also the cylinder's and the cone's (the cone's at its base)
  // box: its corners.
  glm::vec3 lo{0.0f}, hi{0.0f};
  // cylinder and cone: the base's centre, the unit axis and the height along it (the cone's
  // apex is base + height·axis).
  glm::vec3 base{0.0f};
  glm::vec3 axis{0.0f, 1.0f, 0.0f};
  float height = 0.0f;
  // mesh: a closed triangle mesh (its winding does not matter: inside is by crossing parity).
  std::vector<glm::vec3> positions;
  std::vector<glm::uvec3> triangles;

  Bounds bounds;     // of the primitive itself
  int material = 0;  // index into Scene::materials
  // +1 where the primitive's inside is the solid's (it appears un-negated in the tree), −1
  // where it is subtracted: on its part of the solid's surface the solid's outward normal is
  // sign × the primitive's.
  float sign = 1.0f;
};

struct CsgNode {
  enum class Op { primitive, union_of, intersection_of, difference_of };
  Op op = Op::primitive;
  int primitive = -1;         // Op::primitive: index into CsgSolid::primitives
  std::vector<int> children;  // the others: indices into CsgSolid::nodes (difference: first − rest)
};

struct CsgSolid {
  std::string name;
  std::vector<CsgNode> nodes;  // nodes[0] is the root
  std::vector<CsgPrimitive> primitives;
  glm::mat4 to_world{1.0f};
  glm::mat4 to_local{1.0f};
  glm::mat3 normal_to_world{1.0f};  // inverse transpose of to_world's linear part
  // Cells along the longest side of the tessellation's grid (extras.radlab.resolution).
  int resolution = 64;
  // Filled in when the tessellation joins the scene: per primitive, the Scene surface that
  // shows its part of the solid (one surface per material), and the world-space size of a
  // tessellation cell (how far the mesh may lie from the exact surface).
  std::vector<int> primitive_surface;
  float cell_size = 0.0f;
};

// Limits on what a file may declare: deep trees and huge meshes are refused, not recursed into.
constexpr int kMaxCsgDepth = 64;
// Coordinates and sizes at most this large (squares stay finite in floats), and a cone's or
// cylinder's radius / height within this ratio either way.
constexpr double kMaxCsgMagnitude = 1e15;
constexpr double kMaxCsgAspect = 1e6;
// A file's CSG work: inside tests the tessellations may make in all, (resolution + 4)³ grid
// points times the primitives and mesh-leaf triangles each test visits (about 20 s here), and
// the mesh leaves' triangles in all (each ray tests every one).
constexpr double kMaxCsgInsideTests = 4e9;
constexpr std::size_t kMaxCsgMeshTriangles = 200000;
constexpr int kMaxCsgPrimitives = 4096;
constexpr int kMinCsgResolution = 4;
constexpr int kMaxCsgResolution = 512;

// Where the line o + t·d meets the triangle abc, at any t (Möller–Trumbore); false where it
// misses or runs parallel. Mesh leaves' inside test and their spans along rays share it.
bool line_meets_triangle(const glm::vec3& o, const glm::vec3& d, const glm::vec3& a,
                         const glm::vec3& b, const glm::vec3& c, float* t);

// Whether a point (in the solid's frame) is inside the primitive, or the solid.
bool primitive_contains(const CsgPrimitive& p, const glm::vec3& point);
bool csg_contains(const CsgSolid& solid, const glm::vec3& point);

// The primitive's outward unit normal at a point on (or near) its surface, and which of its
// smooth faces that is (box: 0–5; cylinder: 0 side, 1 base, 2 top; cone: 0 side, 1 base;
// sphere and mesh: 0), so that a tessellation keeps creases sharp.
glm::vec3 primitive_normal(const CsgPrimitive& p, const glm::vec3& point);
int primitive_face(const CsgPrimitive& p, const glm::vec3& point);
// About how far the point is from the primitive's surface (exact for spheres and boxes).
float primitive_surface_distance(const CsgPrimitive& p, const glm::vec3& point);

// Bounds of a node of the tree in the solid's frame (a union's hull, an intersection's
// overlap, a difference's first operand); empty (min > max) where the node is.
Bounds csg_bounds(const CsgSolid& solid, int node = 0);

// Sets every primitive's sign from its place in the tree (under an odd number of subtracted
// operands of differences: −1).
void assign_csg_signs(CsgSolid* solid);

}  // namespace radlab
