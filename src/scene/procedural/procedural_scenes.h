#pragma once

// Deterministic, model-like test scenes: thousands to millions of small triangles, in metres,
// y up, for benchmarks and tests of what the Cornell box's 36 triangles cannot show. The same
// arguments always give the same scene, bit for bit. Every scene has one camera ("camera"),
// emissive quads for lights (a little below the ceiling, facing down), diffuse materials of
// reflectance at most 0.8, unique surface names, smooth per-vertex normals on curved objects
// (shared vertices) and flat ones on boxes and walls.

#include <cstddef>
#include <string>

#include <glm/vec3.hpp>

#include "scene/scene.h"

namespace radlab {

// ---------------------------------------------------------------------------------------------
// Building blocks: one world-space surface each, normals facing out.

// A UV sphere: `segments` (>= 3) around the equator and `bands` (>= 2; 0: as many as the
// segments) from pole to pole, one vertex at each pole: 2 * segments * (bands - 1) triangles.
Surface make_uv_sphere(std::string name, int material, glm::vec3 centre, float radius, int segments,
                       int bands = 0);
std::size_t uv_sphere_triangle_count(int segments, int bands = 0);

// Where a teapot stands and how large it is.
struct TeapotPlacement {
  glm::vec3 base_centre{0.0f};  // the body's axis at the bottom
  float height = 0.3f;          // from the bottom to the top of the lid's knob
  float yaw = 0.0f;             // radians about +y; 0 points the spout towards +x
};

// The Newell teapot (scene/procedural/teapot_patches.h), each of its 32 patches cut into N x N
// quads of two triangles (N = tessellation >= 2: at 1 the spout's tip patches would be flat), with
// normals from the Bézier derivatives, welded across the patch seams into one surface. The
// quads at the two poles (the lid's knob, the bottom) lose their degenerate half:
// 64 N^2 - 8 N triangles (6320 at N = 10).
// Vertices closer than about 1e-5 of the teapot's height are merged unless their normals point
// apart (more than 90 degrees): only the handle's lower end touches the body in one such point.
Surface make_teapot(std::string name, int material, int tessellation,
                    const TeapotPlacement& placement);
std::size_t teapot_triangle_count(int tessellation);

// An axis-aligned box of flat faces (4 vertices each), 12 triangles, or 10 without the bottom
// face (for boxes standing on the floor, whose bottom nobody sees).
Surface make_box(std::string name, int material, glm::vec3 min, glm::vec3 max, bool bottom = true);

// A cylinder along +y from `base_centre`: `segments` (>= 3) around and `rings` (>= 1) bands
// up the side, smooth side normals, flat caps (a top cap always, a bottom cap when `bottom`):
// 2 * segments * rings + segments per cap triangles.
Surface make_cylinder(std::string name, int material, glm::vec3 base_centre, float radius,
                      float height, int segments, int rings, bool bottom = true);

// ---------------------------------------------------------------------------------------------
// Scenes.

// A 1 m box like the Cornell box, closed but for the front (+z): white floor, ceiling and back
// wall, a red left and a green right wall (2 triangles each, facing in), a 0.25 m square light
// 1 mm under the ceiling ("light", radiance (16, 12.2, 5.9)), and the camera in front of the
// opening looking in (-z). The box spans x in [-0.5, 0.5], y in [0, 1], z in [-1, 0].
// The defaults, as `radlab generate` uses them:
inline constexpr int kSphereBoxDefaultSegments = 64;
inline constexpr int kTeapotBoxDefaultTessellation = 10;
inline constexpr int kFurnishedRoomDefaultDetail = 5;
inline constexpr std::size_t kObjectGridDefaultTriangles = 1'000'000;

// The box with a UV sphere of radius 0.25 m standing on the floor ("sphere"):
// 12 + 2 * segments * (segments - 1) triangles (8076 at 64).
Scene make_sphere_box(int segments = kSphereBoxDefaultSegments);

// Strong occlusion and a small light: the box split at z = -0.5 by a partition (2 cm thick, a
// doorway 0.3 m wide and 0.6 m tall at x in [0.05, 0.35]), an 8 cm light 12 times as bright as
// the other boxes' over the back room,
// and in the front room, which the camera sees and which the light reaches only through the
// doorway, a block and a ball of 8 * detail segments ("ball").
inline constexpr int kOccludedBoxDefaultDetail = 4;
Scene make_occluded_box(int detail = kOccludedBoxDefaultDetail);

// The box with the teapot, 0.32 m tall, standing on the floor ("teapot"):
// 12 + 64 N^2 - 8 N triangles (6332 at N = 10).
Scene make_teapot_box(int tessellation = kTeapotBoxDefaultTessellation);

// A closed 5 m x 2.6 m x 4 m room lit by two ceiling lights ("light_1", "light_2") and
// furnished with boxes (a table, four chairs, a bookshelf of 112 books, a sofa, a sideboard, a
// crate under the table) and tessellated objects (a ball under the table, a teapot, cups, fruit
// and a vase on it, a floor lamp, a plant, a globe: spheres and cylinders), the camera inside.
// `detail` (>= 1) scales the tessellation: spheres of 8 * detail segments, the teapot at 2 *
// detail, cylinders of 8 * detail segments and 2 * detail rings; 35 708 triangles at the default 5.
Scene make_furnished_room(int detail = kFurnishedRoomDefaultDetail);

// A g x g checkerboard of spheres and teapots (about 4000 triangles each; g = 16 for a million)
// on the floor of an open box like the one above, scaled to the grid (0.3 m cells, 0.6 m more
// across, half as high, at least 1 m), with one light. The objects' tessellations are chosen one
// after another, each taking up the rounding of those before, so that the scene has
// target_triangles triangles within 3 % from 100 up, 1 % from 1000 up (a floor of 24: the box and
// one sphere). Each object is its own surface
// ("sphere_<row>_<column>", "teapot_<row>_<column>"); the teapots share their tessellation.
Scene make_object_grid(std::size_t target_triangles = kObjectGridDefaultTriangles);

}  // namespace radlab
