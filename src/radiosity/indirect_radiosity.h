#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/solvers/solver.h"

namespace radlab {

// The indirect part of a radiosity solution, per element, for the ray tracer's two-pass split
// (which computes the direct part itself with shadow rays, exactly): B − E − ρ·(H_e + H_d),
// where H_e,i = Σ over emitting patches p of F(i → p)·E_p is what the emitters' first shot
// delivered and H_d the point and spot lights' direct irradiance. Clamped at 0 (the form
// factors' noise must not make light negative). A covered element, which the solve does not
// light, takes its patch's (else its surface's, else the scene's) indirect irradiance times
// its reflectance: part of it may still be in view. `radiosity` is the
// solution as shown (ambient term included, which is indirect light too); half of the ambient
// term's power is spread in proportion to the indirect light the solve carried, half
// uniformly, so that a dark room lit through a doorway does not get the lit room's share.
std::vector<glm::dvec3> indirect_radiosity(const RadiosityMesh& mesh, const SolverState& state,
                                           const std::vector<glm::dvec3>& radiosity,
                                           FormFactors& form_factors);

}  // namespace radlab
