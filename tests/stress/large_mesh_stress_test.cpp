// 100k elements: Southwell needs O(n) memory (the mesh, four per-element vectors, one column of
// form factors), while Jacobi, Gauss–Seidel and the direct solve would need the element × patch
// matrix or more, and refuse with the budget message before allocating anything.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "app/pipeline/radiosity_pipeline.h"
#include "core/error.h"
#include "stress_support.h"

#if defined(__SANITIZE_ADDRESS__)
#define RADLAB_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RADLAB_SANITIZED 1
#endif
#endif

namespace radlab {
namespace {

#ifdef RADLAB_SANITIZED
// Sanitizers make each shot 3–5× slower and keep freed memory in quarantine (so the resident
// set says little): fewer shots, and only the counted bytes are checked.
constexpr int kShots = 40;
constexpr bool kCheckResidentSet = false;
#else
constexpr int kShots = 200;
constexpr bool kCheckResidentSet = true;
#endif

constexpr double kElements = 100'000;

std::size_t resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
}

// The patch size that gives at least 100k elements (k = 2) in the Cornell box.
MeshingParams meshing_for_100k(const Scene& scene) {
  MeshingParams m{0.02f, 2};
  while (estimate_element_count(scene, m) < kElements) m.patch_size *= 0.97f;
  return m;
}

template <class T>
std::size_t bytes_of(const std::vector<T>& v) {
  return v.capacity() * sizeof(T);
}

TEST(LargeMeshStress, SouthwellOn100kElementsNeedsLinearMemory) {
  const Scene scene = stress::cornell_box();
  const MeshingParams meshing = meshing_for_100k(scene);
  const auto started = std::chrono::steady_clock::now();
  const std::size_t rss_before = resident_bytes();

  RadiosityMesh mesh = build_radiosity_mesh(scene, meshing);
  const auto rays = build_embree_ray_queries(scene);
  const std::size_t covered = mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius());
  const double n = static_cast<double>(mesh.elements.size());
  ASSERT_GE(n, kElements);
  auto ff = make_analytic_form_factors(mesh);
  auto solver = make_solver(mesh, *ff, {});
  for (int i = 0; i < kShots; ++i) solver->step();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const std::size_t rss_growth = resident_bytes() - rss_before;

  const SolverState& s = solver->state();
  EXPECT_EQ(s.iterations, kShots);
  EXPECT_EQ(stress::first_non_finite(s.radiosity), -1);
  // What is held, counted: the mesh, the state, and Southwell's own column (float per element)
  // and per-patch unshot power.
  const std::size_t counted = bytes_of(mesh.positions) + bytes_of(mesh.patches) +
                              bytes_of(mesh.elements) + bytes_of(s.radiosity) + bytes_of(s.unshot) +
                              bytes_of(s.irradiance) + bytes_of(s.direct_irradiance) +
                              mesh.elements.size() * sizeof(float) +
                              mesh.patches.size() * sizeof(glm::dvec3);
  std::printf(
      "[100k elements] %.0f elements, %zu patches, %zu covered, patch size %.4f m; "
      "%d shots in %.2f s; counted %.0f B/element, resident set grew %.0f B/element\n",
      n, mesh.patches.size(), covered, meshing.patch_size, kShots, seconds, counted / n,
      rss_growth / n);
  EXPECT_LT(counted / n, 400.0);
  if (kCheckResidentSet) {
    EXPECT_LT(rss_growth / n, 2048.0);
  }
}

TEST(LargeMeshStress, FullMatrixSolversRefuse100kElementsWithTheBudgetMessage) {
  Scene scene = stress::cornell_box();
  scene.source = "cornell_box.gltf";
  RadiosityOptions options;
  options.meshing = meshing_for_100k(scene);
  options.form_factors = FormFactorMethod::analytic;
  for (SolverMethod method :
       {SolverMethod::gauss_seidel, SolverMethod::jacobi, SolverMethod::direct}) {
    options.solver.method = method;
    try {
      prepare_radiosity(scene, options);
      ADD_FAILURE() << solver_method_name(method) << " accepted 100k elements";
    } catch (const Error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(std::string(solver_method_name(method)) + " needs "), std::string::npos)
          << what;
      EXPECT_NE(what.find("budget; use --method southwell"), std::string::npos) << what;
      if (method == SolverMethod::gauss_seidel) std::printf("[100k elements] %s\n", what.c_str());
    }
  }
  // Southwell is accepted at the same size: it needs no matrix.
  options.solver.method = SolverMethod::southwell;
  const PreparedRadiosity prepared = prepare_radiosity(scene, options);
  EXPECT_EQ(solver_matrix_bytes(SolverMethod::southwell, prepared.mesh), 0u);
  EXPECT_GT(solver_matrix_bytes(SolverMethod::jacobi, prepared.mesh), options.matrix_memory_budget);
}

}  // namespace
}  // namespace radlab
