// Progressive refinement (Cohen, Chen, Wallace & Greenberg 1988): Southwell iteration on the
// radiosity system, shooting from the patch with the most unshot power. O(n) memory.

#include <cassert>
#include <cmath>

#include <glm/common.hpp>

#include "radiosity/meshing/translucent_mesh.h"
#include "radiosity/solvers/solver.h"

namespace radlab {
namespace {

class SouthwellSolver final : public Solver {
 public:
  SouthwellSolver(const RadiosityMesh& mesh, FormFactors& form_factors, const SolverParams& params)
      : mesh_(mesh),
        form_factors_(form_factors),
        params_(params),
        column_(mesh.elements.size()),
        patch_unshot_(mesh.patches.size(), glm::dvec3(0.0)),
        shooting_area_(mesh.patches.size(), 0.0) {
    state_ = initial_state(mesh, form_factors, params);
    state_.shooting = true;
    // The lights, the sky and the sun were shot in initial_state.
    state_.shot_power = state_.light_power + state_.sky_power;
    for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
      const Element& e = mesh.elements[i];
      patch_unshot_[e.patch] += state_.unshot[i] * static_cast<double>(e.area);
      if (!e.covered || form_factors.columns_include_covered_parts())
        shooting_area_[e.patch] += e.area;
    }
  }

  bool finished() const override { return next_shooter() < 0; }

  // B = E + ρH (+ τH_twin on a translucent element) holds for every uncovered element at all
  // times (Step 3 adds ρ·arriving to B as it adds arriving to H), so the new material's B is
  // E' + ρ'H. The difference is light this
  // element has not shot yet, whatever its sign: it joins the unshot radiosity, and the next
  // shots carry it (or its removal) through the scene.
  void surface_changed(int surface) override {
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      if (e.surface != surface) continue;
      if (e.covered) {
        state_.radiosity[i] = glm::dvec3(mesh_.emission(e));
        continue;
      }
      const glm::dvec3 b = glm::dvec3(mesh_.emission(e)) +
                           glm::dvec3(mesh_.reflectance(e)) * state_.irradiance[i] +
                           transmitted_irradiance(mesh_, i, state_.irradiance);
      const glm::dvec3 change = b - state_.radiosity[i];
      state_.radiosity[i] = b;
      state_.unshot[i] += change;
      patch_unshot_[e.patch] += change * static_cast<double>(e.area);
    }
    state_.emitted_power = emitted_power(mesh_, state_);
  }

  void step() override {
    const int p = next_shooter();
    if (p < 0) return;
    const Patch& patch = mesh_.patches[p];

    // Step 1: how much to shoot. The patch's unshot power spread over the area its column
    // counts as emitting (FormFactors::columns_include_covered_parts), plus the overshoot when
    // asked for. Ray-cast columns never see covered elements (they lie under other geometry):
    // spread over the whole patch, their share of every shot was lost, 1.5 % of the Cornell
    // box's light at the default patch size and 3 % at twice it (the floor around the blocks,
    // the ceiling around the light).
    const double area = shooting_area_[p];
    glm::dvec3 shoot = patch_unshot_[p] / area;
    glm::dvec3 overshoot(0.0);
    if (params_.overshooting) overshoot = overshoot_for(p, shoot);
    shoot += overshoot;

    // Step 2: the patch's elements keep only the overshoot, as a debt (negative unshot) that
    // arriving light pays back. Their B stays: the invariant B = E + ρF(B − ΔB) holds because
    // B − ΔB, what the patch has shot, grew by exactly what it shoots now.
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count;
         ++i) {
      if (!mesh_.elements[i].covered) state_.unshot[i] = -overshoot;
    }
    patch_unshot_[p] = -overshoot * area;
    state_.shot_power += shoot * area;

    // Step 3: every element receives ρ·F·ΔB and adds it to what it has to shoot; a
    // translucent one hands τ·F·ΔB on to its twin, which shoots it from the other side.
    form_factors_.from_patch(p, column_);
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const float f = column_[i];
      if (f == 0.0f) continue;
      const Element& e = mesh_.elements[i];
      const glm::dvec3 arriving = static_cast<double>(f) * shoot;
      state_.irradiance[i] += arriving;
      add_unshot(i, glm::dvec3(mesh_.reflectance(e)) * arriving);
      const glm::vec3 tau = mesh_.transmittance(e);
      if (tau != glm::vec3(0.0f))
        add_unshot(static_cast<std::size_t>(mesh_.twin_of(e)), glm::dvec3(tau) * arriving);
    }
    ++state_.iterations;
  }

 private:
  // Light element i now sends out and has not shot yet.
  void add_unshot(std::size_t i, const glm::dvec3& radiosity) {
    state_.radiosity[i] += radiosity;
    state_.unshot[i] += radiosity;
    patch_unshot_[mesh_.elements[i].patch] +=
        radiosity * static_cast<double>(mesh_.elements[i].area);
  }

  // What patch p can expect to reflect of the light still unshot elsewhere at its next bounce
  // (Feda & Purgathofer's first-order estimate, with each form factor approximated by the
  // other patches' share of the area): ρ_p · Σ_q Φ_q / A. Only positive parts count, and a
  // patch in debt (negative unshot) gets none: overshooting a debt only makes it swing.
  glm::dvec3 overshoot_for(int p, const glm::dvec3& shoot) const {
    glm::dvec3 others(0.0);
    double area = 0.0;
    for (std::size_t q = 0; q < mesh_.patches.size(); ++q) {
      const Patch& patch = mesh_.patches[q];
      area += patch.area;
      if (static_cast<int>(q) != p) others += glm::max(patch_unshot_[q], glm::dvec3(0.0));
    }
    if (area <= 0.0) return glm::dvec3(0.0);
    glm::dvec3 overshoot =
        glm::dvec3(mesh_.surface_reflectance[mesh_.patches[p].surface]) * others / area;
    for (int c = 0; c < 3; ++c) {
      if (shoot[c] <= 0.0) overshoot[c] = 0.0;
    }
    return overshoot;
  }

  // The patch with the most unshot power (summed over channels, by magnitude: overshooting
  // makes it negative), or −1 when there is none worth shooting.
  int next_shooter() const {
    int best = -1;
    double best_power = 0.0;
    for (std::size_t p = 0; p < mesh_.patches.size(); ++p) {
      if (shooting_area_[p] <= 0.0) continue;  // zero-area or covered patches are never shot
      const glm::dvec3 u = glm::abs(patch_unshot_[p]);
      const double power = u.x + u.y + u.z;
      if (power > best_power) {
        best_power = power;
        best = static_cast<int>(p);
      }
    }
    // Below this, what is left is rounding noise.
    const double emitted = state_.emitted_power.x + state_.emitted_power.y + state_.emitted_power.z;
    return best_power > emitted * 1e-15 ? best : -1;
  }

  const RadiosityMesh& mesh_;
  FormFactors& form_factors_;
  SolverParams params_;
  std::vector<float> column_;
  std::vector<glm::dvec3> patch_unshot_;  // Σ ΔB·A over each patch's uncovered elements
  std::vector<double> shooting_area_;     // Σ A over the elements each patch's column counts
};

}  // namespace

std::unique_ptr<Solver> make_southwell_solver(const RadiosityMesh& mesh, FormFactors& form_factors,
                                              const SolverParams& params) {
  return std::make_unique<SouthwellSolver>(mesh, form_factors, params);
}

}  // namespace radlab
