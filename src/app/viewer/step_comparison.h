#pragma once

#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/solvers/solver.h"

namespace radlab {

// The classic lecture figure (Cohen, Chen, Wallace & Greenberg 1988): Gauss–Seidel, one
// patch's row a step, against Southwell shooting, each after 1, 2, 24 and 100 steps. Both run
// on the viewer's mesh and form factors, a slice of the frame budget at a time, so the window
// stays live while the strip fills in.
struct StepSnapshot {
  std::string method;  // "Gauss-Seidel" or "Southwell"
  int steps = 0;
  double unshot_fraction = 0.0;  // unshot power (Southwell) or residual (Gauss–Seidel)
  std::vector<glm::vec3> vertex_radiance;
};

class StepComparison {
 public:
  // The mesh and form factors must outlive it. `ambient` shows Southwell's pictures with the
  // ambient term, as the viewer does (gathering has no unshot power to spread). `lighting`:
  // the sky and sun both solvers shoot first (SolverParams::sky and its visibility).
  StepComparison(const RadiosityMesh& mesh, FormFactors& form_factors, bool ambient,
                 std::vector<int> checkpoints = {1, 2, 24, 100}, const SolverParams& lighting = {});
  ~StepComparison();

  // Steps for at most `budget_seconds` (one step at least); true once every snapshot is taken.
  bool advance(double budget_seconds);
  bool done() const { return snapshots_.size() == 2 * checkpoints_.size(); }
  // Southwell's first, then Gauss–Seidel's, each in checkpoint order; fills in as it runs.
  const std::vector<StepSnapshot>& snapshots() const { return snapshots_; }
  const std::vector<int>& checkpoints() const { return checkpoints_; }
  // Share of all the steps done, in [0, 1].
  double progress() const;

 private:
  void take_snapshot(const Solver& solver, const char* method, bool ambient);

  const RadiosityMesh& mesh_;
  FormFactors& form_factors_;
  bool ambient_;
  std::vector<int> checkpoints_;
  SolverParams lighting_;
  std::unique_ptr<Solver> southwell_;
  std::unique_ptr<Solver> gauss_seidel_;
  std::vector<StepSnapshot> snapshots_;
};

}  // namespace radlab
