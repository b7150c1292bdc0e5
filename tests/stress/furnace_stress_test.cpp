// The ρ = 0.999 furnace: a closed box that emits and reflects everywhere, B = E/(1 − ρ) = 1000 E.
// Light bounces thousands of times before it is absorbed, so this is where progressive
// refinement is slowest and where energy errors would show: the watched run checks after every
// shot that no energy is made.

#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "radiosity/radiosity_result.h"
#include "radiosity/solvers/solver.h"
#include "stress_support.h"

namespace radlab {
namespace {

using stress::sum;

constexpr float kRho = 0.999f;

struct WatchedRun {
  int steps = 0;
  bool converged = false;
  double unshot_fraction = 0.0;
  SolverState state;
};

// Southwell shot by shot, checking the energy invariants as it goes.
WatchedRun watched_southwell(const RadiosityMesh& mesh, FormFactors& form_factors,
                             bool overshooting, double tolerance, int max_steps) {
  SolverParams params;
  params.overshooting = overshooting;
  auto solver = make_solver(mesh, form_factors, params);
  const double emitted = sum(solver->state().emitted_power);
  // All light ever shot is emitted light and its reflections: at most Φ/(1 − ρ) in a closed
  // box, where everything shot arrives somewhere.
  const double shot_limit = emitted / (1.0 - static_cast<double>(kRho));
  // The envelope: the largest unshot fraction over each window of shots. Overshooting lets a
  // single step raise |unshot| (a debt is paid back later), but never a whole window.
  constexpr int kWindow = 256;
  double window_max = 0.0, previous_window_max = std::numeric_limits<double>::infinity();
  double previous = unshot_fraction(mesh, solver->state());
  WatchedRun run;
  while (run.steps < max_steps) {
    run.unshot_fraction = unshot_fraction(mesh, solver->state());
    if (solver->finished() || run.unshot_fraction <= tolerance) {
      run.converged = true;
      break;
    }
    solver->step();
    ++run.steps;
    const SolverState& s = solver->state();
    const double f = unshot_fraction(mesh, s);
    EXPECT_TRUE(std::isfinite(f)) << "step " << run.steps;
    EXPECT_LE(sum(s.shot_power), shot_limit * (1.0 + 1e-6)) << "step " << run.steps;
    if (!overshooting) {
      // Each shot absorbs (1 − ρ) of what it shoots: the unshot power only falls.
      EXPECT_LE(f, previous * (1.0 + 1e-12)) << "step " << run.steps;
    }
    previous = f;
    window_max = std::max(window_max, f);
    if (run.steps % kWindow == 0) {
      EXPECT_LE(window_max, previous_window_max * (1.0 + 1e-12)) << "window to " << run.steps;
      previous_window_max = window_max;
      window_max = 0.0;
    }
    // power_balance at checkpoints (it is O(n)): absorbed + escaped + unshot = emitted, and
    // nothing arrives that was not shot (the form factors' quadrature makes no light).
    if ((run.steps & (run.steps - 1)) == 0 || run.steps % 4096 == 0) {
      const PowerBalance b = power_balance(mesh, s);
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR((b.absorbed[c] + b.escaped[c] + b.unshot[c]) / b.emitted[c], 1.0, 1e-9)
            << "step " << run.steps;
        EXPECT_GE(b.absorbed[c], 0.0);
        EXPECT_GT(b.escaped[c], -1e-3 * b.emitted[c]) << "step " << run.steps;
      }
      EXPECT_EQ(stress::first_non_finite(s.radiosity), -1) << "step " << run.steps;
      EXPECT_EQ(stress::first_non_finite(s.unshot), -1) << "step " << run.steps;
      EXPECT_EQ(stress::first_non_finite(s.irradiance), -1) << "step " << run.steps;
    }
  }
  run.state = solver->state();
  return run;
}

double max_relative_error(const std::vector<glm::dvec3>& b, const RadiosityMesh& mesh,
                          double expected) {
  double worst = 0.0;
  for (std::size_t i = 0; i < b.size(); ++i) {
    if (mesh.elements[i].covered) continue;
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::fabs(b[i][c] / expected - 1.0));
  }
  return worst;
}

TEST(FurnaceStress, ConvergesAtRho0999WithAndWithoutOvershootingAndMakesNoEnergy) {
  const Scene scene = stress::furnace(kRho);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 2});  // 24 patches, 96 elements
  const double expected = mesh.surface_emission[0].x / (1.0 - mesh.surface_reflectance[0].x);
  auto ff = make_analytic_form_factors(mesh);  // exact in a convex box
  const double tolerance = 1e-4;
  const WatchedRun plain = watched_southwell(mesh, *ff, false, tolerance, 2'000'000);
  const WatchedRun over = watched_southwell(mesh, *ff, true, tolerance, 2'000'000);
  ASSERT_TRUE(plain.converged) << plain.unshot_fraction;
  ASSERT_TRUE(over.converged) << over.unshot_fraction;
  const double plain_error = max_relative_error(plain.state.radiosity, mesh, expected);
  const double over_error = max_relative_error(over.state.radiosity, mesh, expected);
  const double plain_ambient =
      max_relative_error(shown_radiosity(mesh, plain.state, true), mesh, expected);
  std::printf(
      "[furnace rho=0.999, 96 elements, tolerance %g] Southwell %d shots (max error %.2e, "
      "%.2e with ambient); with overshooting %d shots (max error %.2e)\n",
      tolerance, plain.steps, plain_error, plain_ambient, over.steps, over_error);
  EXPECT_LT(over.steps, plain.steps * 3 / 4);  // measured: about half
  // What is still unshot (1e-4 of the emitted power) is missing from B: about 1e-4 of the
  // answer, since all of it would have been reflected 1/(1 − ρ) times as well. The ambient term
  // puts it back almost exactly (the unshot light is spread evenly here).
  EXPECT_LT(plain_error, 3 * tolerance);
  EXPECT_LT(over_error, 3 * tolerance);
  EXPECT_LT(plain_ambient, 1e-4);
}

TEST(FurnaceStress, TheAmbientTermShowsTheAnswerLongBeforeConvergence) {
  const Scene scene = stress::furnace(kRho);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 2});
  const double expected = mesh.surface_emission[0].x / (1.0 - mesh.surface_reflectance[0].x);
  auto ff = make_analytic_form_factors(mesh);
  const WatchedRun early = watched_southwell(mesh, *ff, false, 0.0, 200);
  const double plain = max_relative_error(early.state.radiosity, mesh, expected);
  const double ambient =
      max_relative_error(shown_radiosity(mesh, early.state, true), mesh, expected);
  std::printf(
      "[furnace rho=0.999] after 200 shots: unshot %.3f, B off by %.3f, with ambient %.2e\n",
      early.unshot_fraction, plain, ambient);
  EXPECT_GT(plain, 0.5);     // without it, most of the light is still missing
  EXPECT_LT(ambient, 0.02);  // with it, the picture is already right
}

TEST(FurnaceStress, RaycastBackEndStaysFiniteAndBalanced) {
  // Shadow rays in a closed box: offsets that are off by a scale would lose or make light.
  const Scene scene = stress::furnace(kRho);
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 2});
  auto rays = build_embree_ray_queries(scene);
  mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius());
  auto ff = make_raycast_form_factors(mesh, *rays, {16, scene_bounds(scene).radius()});
  const WatchedRun run = watched_southwell(mesh, *ff, true, 0.0, 3000);
  EXPECT_EQ(stress::first_non_finite(shown_radiosity(mesh, run.state, true)), -1);
}

}  // namespace
}  // namespace radlab
