#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {

// Adaptive meshing (Cohen, Greenberg, Immel & Brock 1986, "An efficient radiosity approach for
// realistic image synthesis"): solve on a coarse mesh, then split the elements across which
// the solution varies most (shadow boundaries, the bright pool under a light) and solve again
// with the same patches as shooters. Receivers go where the picture needs them.

struct RefinementParams {
  // An element is split where its vertices' radiosity differs from its own by more than this
  // share of its brightness (plus a floor of a twentieth of the scene's mean, so that the
  // darkest corners are not split for variation nobody can see).
  float threshold = 0.15f;
  // Elements smaller than this (in area) are never split: the mesh stays bounded.
  float min_area = 0.0f;
};

// Which elements to split, judged from a solution (one radiosity per element). Covered
// and translucent elements are never split.
std::vector<bool> elements_to_refine(const RadiosityMesh& mesh,
                                     const std::vector<glm::dvec3>& element_radiosity,
                                     const RefinementParams& params);

// The mesh with the chosen elements split in four (quads at their edge midpoints, triangles
// into four by their midpoints), patches unchanged. One level of refinement, so neighbours
// differ by one level at most (a 2:1 balanced mesh); where an unsplit element meets split
// ones, the midpoint on its edge is a hanging vertex, recorded in Element::hanging so that
// the display mesh fans around it and its shading follows the coarse edge: no T-vertex cracks.
// Covered flags are reset (mark the new mesh again).
RadiosityMesh refine_mesh(const RadiosityMesh& mesh, const std::vector<bool>& split);

}  // namespace radlab
