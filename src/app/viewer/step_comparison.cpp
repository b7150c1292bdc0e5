#include "app/viewer/step_comparison.h"

#include <algorithm>
#include <cassert>
#include <chrono>

#include "radiosity/radiosity_result.h"
#include "radiosity/solvers/patch_gauss_seidel.h"

namespace radlab {

StepComparison::StepComparison(const RadiosityMesh& mesh, FormFactors& form_factors, bool ambient,
                               std::vector<int> checkpoints, const SolverParams& lighting)
    : mesh_(mesh),
      form_factors_(form_factors),
      ambient_(ambient),
      checkpoints_(std::move(checkpoints)),
      lighting_(lighting) {
  assert(std::is_sorted(checkpoints_.begin(), checkpoints_.end()));
  SolverParams southwell = lighting_;
  southwell.method = SolverMethod::southwell;
  southwell.overshooting = false;
  southwell_ = make_solver(mesh, form_factors, southwell);
}

StepComparison::~StepComparison() = default;

void StepComparison::take_snapshot(const Solver& solver, const char* method, bool ambient) {
  StepSnapshot shot;
  shot.method = method;
  shot.steps = solver.state().iterations;
  shot.unshot_fraction = unshot_fraction(mesh_, solver.state());
  shot.vertex_radiance = vertex_radiance(mesh_, shown_radiosity(mesh_, solver.state(), ambient));
  snapshots_.push_back(std::move(shot));
}

bool StepComparison::advance(double budget_seconds) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = checkpoints_.size();
  while (!done()) {
    // Southwell first (it is quick), then Gauss–Seidel; a solver that has nothing left to do
    // still gets its remaining snapshots, showing the finished solution.
    const bool first = snapshots_.size() < n;
    if (!first && !gauss_seidel_)
      gauss_seidel_ = make_patch_gauss_seidel(mesh_, form_factors_, lighting_);
    Solver& solver = first ? *southwell_ : *gauss_seidel_;
    const int target = checkpoints_[snapshots_.size() % n];
    if (solver.state().iterations < target && !solver.finished()) solver.step();
    if (solver.state().iterations >= target || solver.finished()) {
      take_snapshot(solver, first ? "Southwell" : "Gauss-Seidel", first && ambient_);
      continue;  // a snapshot costs no step
    }
    const double spent =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (spent >= budget_seconds) break;
  }
  return done();
}

double StepComparison::progress() const {
  if (checkpoints_.empty()) return 1.0;
  const double total = 2.0 * checkpoints_.back();
  double taken = southwell_->state().iterations;
  if (snapshots_.size() >= checkpoints_.size()) taken = checkpoints_.back();
  if (gauss_seidel_) taken += gauss_seidel_->state().iterations;
  return std::min(1.0, taken / total);
}

}  // namespace radlab
