#pragma once

#include <cstddef>
#include <vector>

#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/ray_queries.h"

namespace radlab {

// Contact lines cut into the mesh (the D0 discontinuities of Heckbert 1992, found by rays):
// an element that other geometry cuts (elements_across_geometry) is cut along the planes of
// the faces its edge rays meet, where those stand across its surface (a partition under a
// ceiling, a box's side on a floor). Its pieces then lie each on one side: a vertex on the
// lit side of a partition no longer shades the dark side's part of the same element (the
// occluded box's bright lines where its partition meets ceiling, walls and floor), and the
// piece inside the partition is marked `inside` (covered, once split_across_geometry marks
// the mesh).
//
// A new vertex on an edge is shared with the element on the other side of that edge: cut by
// the same plane, it takes the same vertex; not cut, it takes it into its outline (triangles
// around it), so the display mesh has no T-vertex cracks. Pieces of more than four corners are
// triangulated. Grouped elements, elements with hanging vertices and translucent meshes stay
// whole. Covered flags are reset (mark the new mesh again).
struct ContactCuts {
  RadiosityMesh mesh;
  std::vector<bool> crossed;  // per new element: it comes from a crossed one
  std::vector<bool> uncut;    // per new element: crossed, and no plane cut it
  std::vector<bool> inside;   // per new element: a piece inside the solid that cut it
  std::size_t cut = 0;        // crossed elements that planes cut
};
ContactCuts cut_along_contacts(const RadiosityMesh& mesh, const RayQueries& rays,
                               const std::vector<bool>& crossed);

}  // namespace radlab
