#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "radiosity/solvers/solver.h"

namespace radlab {

// When to stop a solve: the first of these to be reached.
struct StopCriteria {
  int max_steps = 0;        // 0: no limit
  double tolerance = 1e-3;  // unshot (or residual) power over emitted power
  // 0: no limit; counted from `started`, so set-up counts too. Checked once the first
  // iteration is complete (there is always a solution to show).
  double time_limit_s = 0.0;
};

struct HistoryEntry {
  int iteration = 0;
  double time_s = 0.0;
  double unshot_fraction = 0.0;
};

struct SolveRun {
  int iterations = 0;
  bool converged = false;  // reached the tolerance (or solved exactly)
  double unshot_fraction = 0.0;
  // "tolerance", "steps", "time", "finished" or "diverged" (kDivergedUnshotFraction)
  std::string stopped_by;
  // Thinned to at most a few hundred entries, geometrically spaced, first and last kept.
  std::vector<HistoryEntry> history;
};

// A solve whose unshot (or residual) power passes this share of the emitted power diverges:
// its form factors sum past 1 (unoccluded analytic factors in a scene with shadows).
constexpr double kDivergedUnshotFraction = 2.0;

SolveRun run_solver(Solver& solver, const RadiosityMesh& mesh, const StopCriteria& stop,
                    std::chrono::steady_clock::time_point started);

}  // namespace radlab
