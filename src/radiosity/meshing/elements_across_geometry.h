#pragma once

#include <vector>

#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/ray_queries.h"

namespace radlab {

// Per element, whether other geometry cuts it: a ray along one of its edges, pulled in a
// little towards its centre (clear of the walls it meets at a corner) and lifted off the
// surface by a hundredth of the edge, is blocked. A partition under a ceiling, a box standing
// on a floor: such an element has vertices on both sides of what cuts it, so interpolating
// them carries one side's light to the other (the occluded box's bright line where its
// partition meets the ceiling), and its one value averages a lit part and a dark one.
// These are the contact lines of discontinuity meshing (Heckbert 1992's D0 discontinuities),
// found by rays instead of by intersecting the geometry. Covered elements are never marked.
std::vector<bool> elements_across_geometry(const RadiosityMesh& mesh, const RayQueries& rays);

// The mesh with every patch that holds an element other geometry cuts (`crossed`, per element)
// replaced by one patch per element, the element's polygon its shooter; the elements keep
// their order. Grouped and translucent patches stay whole.
RadiosityMesh shoot_crossed_patches_by_element(const RadiosityMesh& mesh,
                                               const std::vector<bool>& crossed);

// The mesh with the elements that other geometry cuts cut along the planes of the faces that
// cut them (cut_along_contacts), the pieces inside a solid covered, and the patches the cuts
// part into two sides (a partition's) shooting from each element; those no plane cuts are
// split in four (refine_mesh). Covered ones are marked anew; counts the elements other
// geometry cuts in *split_count. crossed_by_element: every patch holding such an element
// shoots from each element (shoot_crossed_patches_by_element).
RadiosityMesh split_across_geometry(const RadiosityMesh& mesh, const RayQueries& rays,
                                    float scene_radius, std::size_t* split_count,
                                    bool crossed_by_element = false);

}  // namespace radlab
