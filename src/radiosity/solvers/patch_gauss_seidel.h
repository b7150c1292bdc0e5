#pragma once

#include <memory>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/solvers/solver.h"

namespace radlab {

// Gauss–Seidel counted as the classic figures count it (Cohen, Chen, Wallace & Greenberg 1988,
// "after 1, 2, 24 and 100 steps"): one step solves one patch's row of the system, its elements
// gathering from every patch through their own hemicubes (FormFactors::to_patches). Patches are
// visited in order, so early pictures stay dark except for the rows solved so far: the
// contrast with shooting, which lights the whole scene from the first step. No matrix is kept.
// `params`: only the sky and sun (and their visibility) count.
std::unique_ptr<Solver> make_patch_gauss_seidel(const RadiosityMesh& mesh,
                                                FormFactors& form_factors,
                                                const SolverParams& params = {});

}  // namespace radlab
