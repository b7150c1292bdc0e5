#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/ray_queries.h"
#include "scene/sky.h"

namespace radlab {

enum class SolverMethod { southwell, gauss_seidel, jacobi, direct, hierarchical };

const char* solver_method_name(SolverMethod method);
bool parse_solver_method(const std::string& text, SolverMethod* method);

struct SolverParams {
  SolverMethod method = SolverMethod::southwell;
  // Southwell: shoot more than a patch's unshot radiosity, by ρ times the ambient estimate of
  // what it will still receive (Feda & Purgathofer 1992); its unshot goes negative and is
  // paid back as light arrives.
  bool overshooting = false;
  // Hierarchical: a link stays as it is while ρ_R · B_S · A_R · F̂ (the power it could carry
  // wrong, F̂ an upper bound of its form factor) is under this share of the emitted power
  // (BF refinement; Hanrahan et al. 1991); smaller is finer and slower.
  double hierarchical_threshold = 2e-5;
  int link_rays = 16;  // hierarchical: visibility rays (and samples) per link
  // Hierarchical: what visibility rays are cast against (null: nothing occludes), and the
  // scene's size, for ray offsets.
  const RayQueries* rays = nullptr;
  float scene_radius = 1.0f;
  // The sky and the sun (radiosity/lights/sky_light.h): direct light shot before the first step, as
  // the point lights are. Their visibility is cast against sky_visibility (null: nothing
  // occludes), `sky_rays` rays an element for the sky.
  Sky sky;
  int sky_rays = 64;
  const RayQueries* sky_visibility = nullptr;
};

// Everything a solver knows, per element, in exitance (W/m²), RGB, accumulated in double.
struct SolverState {
  std::vector<glm::dvec3> radiosity;   // B, without the ambient term
  std::vector<glm::dvec3> unshot;      // Southwell: ΔB not yet shot; gathering: the residual
  std::vector<glm::dvec3> irradiance;  // H: what arrived, so B = E + ρH
  // What the point and spot lights, the sky and the sun deliver directly; shot before the
  // first step.
  std::vector<glm::dvec3> direct_irradiance;
  int iterations = 0;  // shots (Southwell) or sweeps (Jacobi, Gauss–Seidel)
  // Σ E·A over uncovered elements, plus the lights' power and what the sky and sun deliver.
  glm::dvec3 emitted_power{0.0};
  glm::dvec3 light_power{0.0};  // of the point and spot lights alone
  // What the sky and the sun deliver onto uncovered elements (Σ H_sky·A): the power they
  // bring into the scene (what misses it is no part of the balance).
  glm::dvec3 sky_power{0.0};
  glm::dvec3 shot_power{0.0};  // Southwell: Σ of everything shot, lights included
  bool shooting = false;       // Southwell (else a gathering or direct solve)
  // Hierarchical: the links, the cluster nodes (holding more than one patch), all nodes, and
  // the bytes the hierarchy and its links take.
  std::size_t links = 0, clusters = 0, nodes = 0, hierarchy_bytes = 0;
};

// Cohen et al. 1988: the unshot power, spread over the scene as if it had been reflected
// 1/(1−ρ̄) times, as an exitance that each element shows times its ρ.
glm::dvec3 ambient_exitance(const RadiosityMesh& mesh, const SolverState& state);

// Σ over elements of |unshot|·A, over the emitted power (summed over channels): the stopping
// criterion. 0 when nothing is emitted.
double unshot_fraction(const RadiosityMesh& mesh, const SolverState& state);

struct PowerBalance {
  glm::dvec3 emitted{0.0}, absorbed{0.0}, escaped{0.0}, unshot{0.0};
};
// absorbed + escaped + unshot = emitted, by construction for Southwell and by definition of
// the residual for the gathering solvers.
PowerBalance power_balance(const RadiosityMesh& mesh, const SolverState& state);

class Solver {
 public:
  virtual ~Solver() = default;
  // One shot (Southwell) or one sweep (Jacobi, Gauss–Seidel); the direct solve is one step.
  virtual void step() = 0;
  // Nothing left to do (all shot, or solved exactly).
  virtual bool finished() const = 0;
  // Edit and continue: the caller has changed the mesh's reflectance or emission of `surface`.
  // The solver goes on from its current solution instead of starting over: Southwell shoots
  // the difference (positive or negative), the gathering solvers iterate on from where they are.
  virtual void surface_changed(int surface) = 0;
  const SolverState& state() const { return state_; }

 protected:
  SolverState state_;
};

// Bytes the full-matrix solvers need for this mesh: the element × patch form-factor matrix
// (Jacobi, Gauss–Seidel) or the element × element system (direct).
std::size_t solver_matrix_bytes(SolverMethod method, const RadiosityMesh& mesh);

// The solver; the mesh and form factors must outlive it. The full-matrix solvers compute
// their matrix here.
std::unique_ptr<Solver> make_solver(const RadiosityMesh& mesh, FormFactors& form_factors,
                                    const SolverParams& params);

// Internal: the state before the first step. The lights are shot (their direct irradiance
// H_d through FormFactors::from_point), and the sky and sun of `params` (through rays), so
// B = ΔB = E + ρH_d on uncovered elements.
SolverState initial_state(const RadiosityMesh& mesh, FormFactors& form_factors,
                          const SolverParams& params = {});

// Σ E·A over uncovered elements plus the lights' power and the sky's, for the mesh as it is now.
glm::dvec3 emitted_power(const RadiosityMesh& mesh, const SolverState& state);

// Internal: what an element emits, counting the lights' direct light it reflects: E + ρH_d.
glm::dvec3 source_radiosity(const RadiosityMesh& mesh, const SolverState& state, std::size_t i);

}  // namespace radlab
