#pragma once

#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/ray_queries.h"

namespace radlab {

// Marks elements that other geometry covers, so that they neither receive light nor darken
// their neighbours' vertices (uncorrected, the Cornell ceiling behind its light puts a dark
// ring around the light). An element is covered when
//  - another surface lies on it: parallel and just in front (within 1e-3 of the scene's
//    radius), as a light fitted into a ceiling is, or exactly in its plane facing the same way
//    (the official Cornell data), where the emitter is taken to be on top, or
//  - every probe ray into its hemisphere hits a back face: it is shut inside a solid, as the
//    floor under a box standing on it is. A probe that leaves the solid through a face another
//    object rests on (a cushion on a sofa's base) meets that object's front face with the back
//    face just before it, and counts as shut in too, as long as one probe meets a back face
//    with no front face at it (a wall modelled twice, back to back, shows front and back faces
//    together from the room).
// A grouped element (small faces of a model) is probed at up to eight of its faces, each from
// its own centroid along its own normal, and covered where the covered ones hold most of the
// probed area: a teapot's spout enters its body, and a group there is partly inside it.
// Returns the number of covered elements.
std::size_t mark_covered_elements(RadiosityMesh* mesh, const RayQueries& rays, float scene_radius);

}  // namespace radlab
