// Jacobi and Gauss–Seidel on the full element × patch form-factor matrix (gathering), and the
// direct solve of the same discrete system by LU decomposition: the classic comparisons for
// progressive refinement.

#include <cassert>
#include <cmath>

#include <Eigen/Dense>

#include "radiosity/meshing/translucent_mesh.h"
#include "radiosity/solvers/solver.h"

namespace radlab {

std::unique_ptr<Solver> make_southwell_solver(const RadiosityMesh& mesh, FormFactors& form_factors,
                                              const SolverParams& params);
std::unique_ptr<Solver> make_hierarchical_solver(const RadiosityMesh& mesh,
                                                 FormFactors& form_factors,
                                                 const SolverParams& params);

namespace {

// F(i → p), row-major, filled a column (one shooting patch) at a time, or a row at a time
// when the back end prefers rows.
struct FormFactorMatrix {
  std::size_t elements = 0, patches = 0;
  std::vector<float> values;

  FormFactorMatrix(const RadiosityMesh& mesh, FormFactors& form_factors)
      : elements(mesh.elements.size()),
        patches(mesh.patches.size()),
        values(elements * patches, 0.0f) {
    if (form_factors.prefers_rows()) {
      for (std::size_t i = 0; i < elements; ++i) {
        if (mesh.elements[i].covered) continue;
        form_factors.to_patches(static_cast<int>(i),
                                std::span<float>(&values[i * patches], patches));
      }
      return;
    }
    std::vector<float> column(elements);
    for (std::size_t p = 0; p < patches; ++p) {
      form_factors.from_patch(static_cast<int>(p), column);
      for (std::size_t i = 0; i < elements; ++i) values[i * patches + p] = column[i];
    }
  }
  const float* row(std::size_t i) const { return &values[i * patches]; }
};

// Area-weighted mean radiosity of each patch over its uncovered elements.
std::vector<glm::dvec3> patch_radiosity(const RadiosityMesh& mesh,
                                        const std::vector<glm::dvec3>& radiosity) {
  std::vector<glm::dvec3> b(mesh.patches.size(), glm::dvec3(0.0));
  for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
    const Patch& patch = mesh.patches[p];
    double area = 0.0;
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count;
         ++i) {
      if (mesh.elements[i].covered) continue;
      b[p] += radiosity[i] * static_cast<double>(mesh.elements[i].area);
      area += mesh.elements[i].area;
    }
    if (area > 0.0) b[p] /= area;
  }
  return b;
}

glm::dvec3 gather(const FormFactorMatrix& f, std::size_t i,
                  const std::vector<glm::dvec3>& patch_b) {
  glm::dvec3 h(0.0);
  const float* row = f.row(i);
  for (std::size_t p = 0; p < f.patches; ++p) h += static_cast<double>(row[p]) * patch_b[p];
  return h;
}

// What element i sends out given the irradiance on both sides: E + ρH (+ τH_twin).
glm::dvec3 radiosity_from(const RadiosityMesh& mesh, std::size_t i,
                          const std::vector<glm::dvec3>& irradiance) {
  const Element& e = mesh.elements[i];
  return glm::dvec3(mesh.emission(e)) + glm::dvec3(mesh.reflectance(e)) * irradiance[i] +
         transmitted_irradiance(mesh, i, irradiance);
}

// H = H_direct + F·B_patch and the residual E + ρH + τH_twin − B, the gathering solvers'
// "unshot".
void update_irradiance_and_residual(const RadiosityMesh& mesh, const FormFactorMatrix& matrix,
                                    SolverState* state) {
  const std::vector<glm::dvec3> patch_b = patch_radiosity(mesh, state->radiosity);
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    if (mesh.elements[i].covered) continue;
    state->irradiance[i] = state->direct_irradiance[i] + gather(matrix, i, patch_b);
  }
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    if (mesh.elements[i].covered) continue;
    state->unshot[i] = radiosity_from(mesh, i, state->irradiance) - state->radiosity[i];
  }
}

class GatheringSolver : public Solver {
 public:
  GatheringSolver(const RadiosityMesh& mesh, FormFactors& form_factors, const SolverParams& params,
                  bool gauss_seidel)
      : mesh_(mesh), matrix_(mesh, form_factors), gauss_seidel_(gauss_seidel) {
    state_ = initial_state(mesh, form_factors, params);
    update_residual();
  }

  bool finished() const override { return false; }

  // The current B is as good a start as any for the new system: only the residual, and what
  // it is measured against, change.
  void surface_changed(int surface) override {
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      if (e.surface == surface && e.covered) state_.radiosity[i] = glm::dvec3(mesh_.emission(e));
    }
    state_.emitted_power = emitted_power(mesh_, state_);
    update_residual();
  }

  void step() override {
    if (gauss_seidel_)
      sweep_gauss_seidel();
    else
      sweep_jacobi();
    update_residual();
    ++state_.iterations;
  }

 private:
  // B ← E + ρH (+ τH_twin), with H (direct light included) from the previous sweep's B.
  void sweep_jacobi() {
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      if (mesh_.elements[i].covered) continue;
      state_.radiosity[i] = radiosity_from(mesh_, i, state_.irradiance);
    }
  }

  // Elements in order, each gathering from the patches' radiosity as it is at that moment.
  void sweep_gauss_seidel() {
    std::vector<glm::dvec3> patch_b = patch_radiosity(mesh_, state_.radiosity);
    std::vector<double> patch_area(mesh_.patches.size(), 0.0);
    for (const Element& e : mesh_.elements) {
      if (!e.covered) patch_area[e.patch] += e.area;
    }
    for (std::size_t i = 0; i < mesh_.elements.size(); ++i) {
      const Element& e = mesh_.elements[i];
      if (e.covered) continue;
      glm::dvec3 b = source_radiosity(mesh_, state_, i) +
                     glm::dvec3(mesh_.reflectance(e)) * gather(matrix_, i, patch_b);
      const glm::vec3 tau = mesh_.transmittance(e);
      if (tau != glm::vec3(0.0f)) {
        const auto twin = static_cast<std::size_t>(mesh_.twin_of(e));
        b += glm::dvec3(tau) * gather(matrix_, twin, patch_b);
      }
      patch_b[e.patch] +=
          (b - state_.radiosity[i]) * static_cast<double>(e.area) / patch_area[e.patch];
      state_.radiosity[i] = b;
    }
  }

  void update_residual() { update_irradiance_and_residual(mesh_, matrix_, &state_); }

  const RadiosityMesh& mesh_;
  FormFactorMatrix matrix_;
  bool gauss_seidel_;
};

// (I − ρ F P − τ F_twin P) B = E, with P averaging elements into patches: solved exactly per
// channel by partial-pivoting LU. Covered elements keep B = E.
class DirectSolver final : public Solver {
 public:
  DirectSolver(const RadiosityMesh& mesh, FormFactors& form_factors, const SolverParams& params)
      : mesh_(mesh), matrix_(mesh, form_factors) {
    state_ = initial_state(mesh, form_factors, params);
  }

  bool finished() const override { return solved_; }

  // An exact solve has nothing to continue from: the next step solves the new system.
  void surface_changed(int surface) override {
    (void)surface;
    state_.emitted_power = emitted_power(mesh_, state_);
    solved_ = false;
  }

  void step() override {
    if (solved_) return;
    const std::size_t n = mesh_.elements.size();
    std::vector<double> patch_area(mesh_.patches.size(), 0.0);
    for (const Element& e : mesh_.elements) {
      if (!e.covered) patch_area[e.patch] += e.area;
    }
    for (int c = 0; c < 3; ++c) {
      Eigen::MatrixXd m = Eigen::MatrixXd::Identity(n, n);
      Eigen::VectorXd rhs(n);
      for (std::size_t i = 0; i < n; ++i) {
        const Element& e = mesh_.elements[i];
        rhs(i) = e.covered ? mesh_.emission(e)[c] : source_radiosity(mesh_, state_, i)[c];
        if (e.covered) continue;
        const double rho = mesh_.reflectance(e)[c];
        const double tau = mesh_.transmittance(e)[c];
        const float* row = matrix_.row(i);
        // A translucent element also passes on τ of what its twin's row gathers.
        const float* twin_row =
            tau > 0.0 ? matrix_.row(static_cast<std::size_t>(mesh_.twin_of(e))) : nullptr;
        for (std::size_t k = 0; k < n; ++k) {
          const Element& ek = mesh_.elements[k];
          if (ek.covered || patch_area[ek.patch] <= 0.0) continue;
          double f = rho * row[ek.patch];
          if (twin_row) f += tau * twin_row[ek.patch];
          m(i, k) -= f * ek.area / patch_area[ek.patch];
        }
      }
      const Eigen::VectorXd b = m.partialPivLu().solve(rhs);
      for (std::size_t i = 0; i < n; ++i) state_.radiosity[i][c] = b(i);
    }
    // Residual and irradiance of the exact solution, for the report and the power balance.
    update_irradiance_and_residual(mesh_, matrix_, &state_);
    state_.iterations = 1;
    solved_ = true;
  }

 private:
  const RadiosityMesh& mesh_;
  FormFactorMatrix matrix_;
  bool solved_ = false;
};

}  // namespace

std::size_t solver_matrix_bytes(SolverMethod method, const RadiosityMesh& mesh) {
  const std::size_t e = mesh.elements.size(), p = mesh.patches.size();
  switch (method) {
    case SolverMethod::southwell:
    case SolverMethod::hierarchical:  // links, not a matrix; it reports what it uses
      return 0;
    case SolverMethod::gauss_seidel:
    case SolverMethod::jacobi:
      return e * p * sizeof(float);
    case SolverMethod::direct:
      // The form-factor matrix plus one dense double system and its LU factors.
      return e * p * sizeof(float) + 2 * e * e * sizeof(double);
  }
  return 0;
}

std::unique_ptr<Solver> make_solver(const RadiosityMesh& mesh, FormFactors& form_factors,
                                    const SolverParams& params) {
  switch (params.method) {
    case SolverMethod::southwell:
      return make_southwell_solver(mesh, form_factors, params);
    case SolverMethod::gauss_seidel:
      return std::make_unique<GatheringSolver>(mesh, form_factors, params, true);
    case SolverMethod::jacobi:
      return std::make_unique<GatheringSolver>(mesh, form_factors, params, false);
    case SolverMethod::direct:
      return std::make_unique<DirectSolver>(mesh, form_factors, params);
    case SolverMethod::hierarchical:
      return make_hierarchical_solver(mesh, form_factors, params);
  }
  return nullptr;
}

}  // namespace radlab
