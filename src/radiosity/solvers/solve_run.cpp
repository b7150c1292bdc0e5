#include "radiosity/solvers/solve_run.h"

namespace radlab {

SolveRun run_solver(Solver& solver, const RadiosityMesh& mesh, const StopCriteria& stop,
                    std::chrono::steady_clock::time_point started) {
  using clock = std::chrono::steady_clock;
  auto seconds = [&] { return std::chrono::duration<double>(clock::now() - started).count(); };
  SolveRun run;
  int next_recorded = 1;
  for (;;) {
    run.unshot_fraction = unshot_fraction(mesh, solver.state());
    if (solver.finished()) {
      run.stopped_by = "finished";
      run.converged = true;
      break;
    }
    // More light unshot than twice all that was ever emitted: with factors that sum to at
    // most 1 and ρ < 1 the unshot power only falls, so the factors overlap (the analytic back
    // end ignores occlusion: a furnished room's grew to 14 times its light after 56 000 shots,
    // and ran on for ever without a time limit). Nothing more to gain by going on.
    if (run.unshot_fraction > kDivergedUnshotFraction) {
      run.stopped_by = "diverged";
      break;
    }
    if (run.unshot_fraction <= stop.tolerance) {
      run.stopped_by = "tolerance";
      run.converged = true;
      break;
    }
    if (stop.max_steps > 0 && solver.state().iterations >= stop.max_steps) {
      run.stopped_by = "steps";
      break;
    }
    // The first iteration always completes, so that there is a solution to show: the
    // hierarchical solver's first one makes its links in many steps and counts once.
    if (stop.time_limit_s > 0.0 && solver.state().iterations > 0 &&
        seconds() >= stop.time_limit_s) {
      run.stopped_by = "time";
      break;
    }
    solver.step();
    const int iteration = solver.state().iterations;
    if (iteration >= next_recorded) {
      run.history.push_back({iteration, seconds(), unshot_fraction(mesh, solver.state())});
      // Every step at first, then 2 % apart: a few hundred entries for any length of run.
      next_recorded = std::max(iteration + 1, static_cast<int>(iteration * 1.02));
    }
  }
  run.iterations = solver.state().iterations;
  const bool last_recorded = !run.history.empty() && run.history.back().iteration == run.iterations;
  if (run.iterations > 0 && !last_recorded) {
    run.history.push_back({run.iterations, seconds(), run.unshot_fraction});
  }
  return run;
}

}  // namespace radlab
