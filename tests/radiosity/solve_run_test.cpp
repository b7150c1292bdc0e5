// run_solver's stops beyond the caller's criteria: a solve whose form factors sum past 1 (the
// analytic back end, which ignores occlusion, in a scene with shadows) gains light at every
// shot and would never reach its tolerance; it stops as diverged.
#include "radiosity/solvers/solve_run.h"

#include <gtest/gtest.h>

#include <chrono>

#include "radiosity/form_factors/form_factors.h"
#include "radiosity_test_scenes.h"

namespace radlab {
namespace {

TEST(SolveRun, StopsASolveWhoseUnshotLightGrowsPastTwiceTheEmitted) {
  const Scene scene = testing::stacked_shelves();
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.25f, 1});
  auto form_factors = make_analytic_form_factors(mesh);
  SolverParams params;
  params.method = SolverMethod::southwell;
  auto solver = make_solver(mesh, *form_factors, params);
  StopCriteria stop;
  stop.tolerance = 1e-6;
  stop.max_steps = 1000000;  // the test's own guard: it stops long before
  const SolveRun run = run_solver(*solver, mesh, stop, std::chrono::steady_clock::now());
  EXPECT_EQ(run.stopped_by, "diverged");
  EXPECT_FALSE(run.converged);
  EXPECT_GT(run.unshot_fraction, kDivergedUnshotFraction);
  EXPECT_LT(run.iterations, 100000);
}

}  // namespace
}  // namespace radlab
