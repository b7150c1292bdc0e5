// Float against double accumulation. SolverState accumulates in double; this test shows why,
// with a test-only copy of Southwell's shooting loop (templated on the accumulator, on exact
// double form factors, so that only the accumulation differs): at ρ = 0.999 every element's B
// is the sum of ~10⁵ increments each a millionth of it or less, and float drops their low bits.

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "radiosity/form_factors/polygon_form_factor.h"
#include "radiosity/radiosity_result.h"
#include "stress_support.h"

namespace radlab {
namespace {

// F(i → p) for every element and patch, by Lambert's formula in double, no occlusion.
std::vector<double> form_factor_matrix(const RadiosityMesh& mesh) {
  const std::size_t n = mesh.elements.size(), np = mesh.patches.size();
  std::vector<double> f(n * np, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const Element& e = mesh.elements[i];
    if (e.covered) continue;
    for (std::size_t p = 0; p < np; ++p) {
      const Patch& patch = mesh.patches[p];
      if (static_cast<std::size_t>(e.patch) == p) continue;
      glm::dvec3 polygon[4];
      for (int c = 0; c < patch.corner_count; ++c) polygon[c] = glm::dvec3(patch.corners[c]);
      f[i * np + p] = point_to_polygon_form_factor(
          glm::dvec3(e.center), glm::dvec3(e.normal),
          std::span<const glm::dvec3>(polygon, patch.corner_count), glm::dvec3(patch.normal));
    }
  }
  return f;
}

struct Accumulated {
  std::vector<glm::dvec3> radiosity;
  int steps = 0;
};

// Southwell as src/radiosity/southwell_solver.cpp does it (no lights, no overshooting), with
// B, ΔB and the per-patch unshot power held and updated in T.
template <class T>
Accumulated southwell_accumulating_in(const RadiosityMesh& mesh, const std::vector<double>& f,
                                      double tolerance, int max_steps) {
  using V = glm::vec<3, T>;
  const std::size_t n = mesh.elements.size(), np = mesh.patches.size();
  std::vector<V> b(n, V(0)), unshot(n, V(0)), patch_unshot(np, V(0));
  double emitted = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Element& e = mesh.elements[i];
    b[i] = V(mesh.emission(e));
    if (e.covered) continue;
    unshot[i] = b[i];
    patch_unshot[e.patch] += unshot[i] * static_cast<T>(e.area);
    emitted += stress::sum(glm::dvec3(mesh.emission(e))) * e.area;
  }
  Accumulated out;
  for (; out.steps < max_steps; ++out.steps) {
    int best = -1;
    T best_power = 0, total = 0;
    for (std::size_t p = 0; p < np; ++p) {
      const V u = glm::abs(patch_unshot[p]);
      total += u.x + u.y + u.z;
      if (mesh.patches[p].area > 0.0f && u.x + u.y + u.z > best_power) {
        best_power = u.x + u.y + u.z;
        best = static_cast<int>(p);
      }
    }
    if (best < 0 || static_cast<double>(total) <= tolerance * emitted) break;
    const Patch& patch = mesh.patches[best];
    const V shoot = patch_unshot[best] / static_cast<T>(patch.area);
    for (std::uint32_t i = patch.first_element; i < patch.first_element + patch.element_count; ++i)
      unshot[i] = V(0);
    patch_unshot[best] = V(0);
    for (std::size_t i = 0; i < n; ++i) {
      const double fi = f[i * np + best];
      if (fi == 0.0) continue;
      const Element& e = mesh.elements[i];
      const V reflected = V(mesh.reflectance(e)) * (static_cast<T>(fi) * shoot);
      b[i] += reflected;
      unshot[i] += reflected;
      patch_unshot[e.patch] += reflected * static_cast<T>(e.area);
    }
  }
  out.radiosity.assign(b.begin(), b.end());
  return out;
}

double max_relative_difference(const std::vector<SurfaceRadiosity>& a,
                               const std::vector<SurfaceRadiosity>& b) {
  double worst = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      if (b[k].radiosity[c] == 0.0) continue;
      worst = std::max(worst, std::fabs(a[k].radiosity[c] / b[k].radiosity[c] - 1.0));
    }
  }
  return worst;
}

TEST(FloatAccumulationStress, FurnaceAtRho0999DoubleMeetsTheAnswerFloatDrifts) {
  const Scene scene = stress::furnace(0.999f);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 2});
  const auto f = form_factor_matrix(mesh);
  const double expected =
      double(mesh.surface_emission[0].x) / (1.0 - double(mesh.surface_reflectance[0].x));
  const double tolerance = 1e-8;
  const auto d = southwell_accumulating_in<double>(mesh, f, tolerance, 3'000'000);
  const auto s = southwell_accumulating_in<float>(mesh, f, tolerance, 3'000'000);
  double double_error = 0.0, float_error = 0.0;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    for (int c = 0; c < 3; ++c) {
      double_error = std::max(double_error, std::fabs(d.radiosity[i][c] / expected - 1.0));
      float_error = std::max(float_error, std::fabs(s.radiosity[i][c] / expected - 1.0));
    }
  }
  const double surface_difference = max_relative_difference(
      surface_radiosity(scene, mesh, s.radiosity), surface_radiosity(scene, mesh, d.radiosity));
  std::printf(
      "[float vs double, furnace rho=0.999] double: %d shots, max error %.2e; float: %d "
      "shots, max error %.2e; surfaces differ by up to %.2e\n",
      d.steps, double_error, s.steps, float_error, surface_difference);
  EXPECT_LT(d.steps, 3'000'000);
  EXPECT_LT(double_error, 1e-6);
  // Float must still be roughly right (it is the same algorithm); how far it drifts is
  // printed, not asserted: it depends on the rounding of every shot.
  EXPECT_LT(float_error, 0.05);
}

TEST(FloatAccumulationStress, CornellBoxFloatAndDoubleAgreeClosely) {
  Scene scene = stress::cornell_box();
  RadiosityMesh mesh = build_radiosity_mesh(scene, {0.0f, 2});
  mark_covered_elements(&mesh, *build_embree_ray_queries(scene), scene_bounds(scene).radius());
  const auto f = form_factor_matrix(mesh);
  const double tolerance = 1e-7;
  const auto d = southwell_accumulating_in<double>(mesh, f, tolerance, 1'000'000);
  const auto s = southwell_accumulating_in<float>(mesh, f, tolerance, 1'000'000);
  const auto ds = surface_radiosity(scene, mesh, d.radiosity);
  const double difference =
      max_relative_difference(surface_radiosity(scene, mesh, s.radiosity), ds);
  // The copy is faithful: the real solver (float form factors, double state) agrees with it.
  const auto real = testing::solve_scene(scene, {0.0f, 2}, SolverMethod::southwell,
                                         testing::Backend::analytic, tolerance);
  std::printf(
      "[float vs double, Cornell box, %zu elements] %d / %d shots; float differs by up to "
      "%.2e per surface; the solver differs from the double copy by %.2e\n",
      mesh.elements.size(), d.steps, s.steps, difference,
      max_relative_difference(real.surfaces, ds));
  // Low reflectances (ρ ≤ 0.75): few bounces, so float loses little.
  EXPECT_LT(difference, 1e-3);
  EXPECT_LT(max_relative_difference(real.surfaces, ds), 1e-4);
}

}  // namespace
}  // namespace radlab
