#include "radiosity/solvers/patch_gauss_seidel.h"

#include <vector>

#include "radiosity/meshing/translucent_mesh.h"

namespace radlab {
namespace {

class PatchGaussSeidel final : public Solver {
 public:
  PatchGaussSeidel(const RadiosityMesh& mesh, FormFactors& form_factors, const SolverParams& params)
      : mesh_(mesh),
        form_factors_(form_factors),
        row_(mesh.patches.size()),
        patch_area_(mesh.patches.size(), 0.0),
        patch_b_(mesh.patches.size(), glm::dvec3(0.0)) {
    state_ = initial_state(mesh, form_factors, params);
    for (const Element& e : mesh.elements) {
      if (!e.covered) patch_area_[e.patch] += e.area;
    }
    update_patch_radiosity();
  }

  bool finished() const override { return mesh_.patches.empty(); }

  void surface_changed(int surface) override {
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      if (e.surface == surface && e.covered) state_.radiosity[i] = glm::dvec3(mesh_.emission(e));
    }
    state_.emitted_power = emitted_power(mesh_, state_);
    update_patch_radiosity();
  }

  void step() override {
    if (mesh_.patches.empty()) return;
    const Patch& patch = mesh_.patches[next_patch_];
    // Each element of the patch gathers: B_i = E_i + ρ_i (H_direct,i + Σ_q F_iq B_q), with the
    // patch radiosities as they are now (rows solved earlier in this sweep included).
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count;
         ++i) {
      const Element& e = mesh_.elements[i];
      if (e.covered) continue;
      form_factors_.to_patches(static_cast<int>(i), row_);
      glm::dvec3 gathered(0.0);
      for (std::size_t q = 0; q < row_.size(); ++q) {
        if (row_[q] != 0.0f) gathered += static_cast<double>(row_[q]) * patch_b_[q];
      }
      state_.irradiance[i] = state_.direct_irradiance[i] + gathered;
      // A translucent element adds τ of its twin's irradiance as last gathered.
      const glm::dvec3 b = glm::dvec3(mesh_.emission(e)) +
                           glm::dvec3(mesh_.reflectance(e)) * state_.irradiance[i] +
                           transmitted_irradiance(mesh_, i, state_.irradiance);
      state_.unshot[i] = b - state_.radiosity[i];  // this row's residual before the update
      state_.radiosity[i] = b;
    }
    update_patch_radiosity(next_patch_);
    next_patch_ = (next_patch_ + 1) % mesh_.patches.size();
    ++state_.iterations;
  }

 private:
  void update_patch_radiosity() {
    for (std::size_t p = 0; p < mesh_.patches.size(); ++p) update_patch_radiosity(p);
  }
  void update_patch_radiosity(std::size_t p) {
    const Patch& patch = mesh_.patches[p];
    if (patch_area_[p] <= 0.0) return;
    glm::dvec3 sum(0.0);
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count;
         ++i) {
      const Element& e = mesh_.elements[i];
      if (!e.covered) sum += state_.radiosity[i] * static_cast<double>(e.area);
    }
    patch_b_[p] = sum / patch_area_[p];
  }

  const RadiosityMesh& mesh_;
  FormFactors& form_factors_;
  std::vector<float> row_;
  std::vector<double> patch_area_;
  std::vector<glm::dvec3> patch_b_;
  std::size_t next_patch_ = 0;
};

}  // namespace

std::unique_ptr<Solver> make_patch_gauss_seidel(const RadiosityMesh& mesh,
                                                FormFactors& form_factors,
                                                const SolverParams& params) {
  return std::make_unique<PatchGaussSeidel>(mesh, form_factors, params);
}

}  // namespace radlab
