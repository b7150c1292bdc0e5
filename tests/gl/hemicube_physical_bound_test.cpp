// The hemicube back end against the physical bound B ≤ E + ρ · max_emitter_B (see
// tests/radiosity/physical_bound.h): a hemicube at a patch's centre, turned into F(i → p) by
// reciprocity, blows up for receivers near the shooter and for elements smaller than a cell;
// HemicubeColumnCorrection (radiosity/form_factors/hemicube_column_correction.h) replaces the near
// field by the exact form factor, caps the rest at it, and keeps each receiving surface's power
// where it is within kExactSlack of the exact values' total.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <glm/geometric.hpp>
#include "gl_context_fixture.h"

#include "core/error.h"
#include "gl/gl_context.h"
#include "gl/hemicube_form_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/physical_bound.h"
#include "radiosity/solvers/solve_run.h"
#include "raytrace/embree_ray_queries.h"
#include "scene/gltf/gltf_loader.h"

namespace radlab {
namespace {

using testing::expect_physical_bound;

class HemicubePhysicalBound : public testing::GlContextTest {
 protected:
  // The mesh with its covered elements marked; `group_emitters` turns the emitting patches
  // into grouped ones (no polygon: the shooter is the union of their elements), with no
  // radius, which the back end must then work out itself.
  static RadiosityMesh mesh_of(const Scene& scene, const MeshingParams& meshing,
                               bool group_emitters = false) {
    RadiosityMesh mesh = build_radiosity_mesh(scene, meshing);
    const auto rays = build_embree_ray_queries(scene);
    mark_covered_elements(&mesh, *rays, scene_bounds(scene).radius());
    if (group_emitters) {
      for (Patch& p : mesh.patches) {
        if (mesh.surface_emission[p.surface] == glm::vec3(0.0f)) continue;
        p.corner_count = 0;
        p.radius = 0.0f;
      }
    }
    return mesh;
  }

  static HemicubeParams params(const Scene& scene, int resolution) {
    return HemicubeParams{resolution, false, scene_bounds(scene).radius()};
  }

  // Solves and checks the bound; returns the worst B / bound.
  static double solve_and_check(const Scene& scene, const MeshingParams& meshing,
                                SolverMethod method, int resolution, const std::string& what,
                                bool group_emitters = false, double tolerance = 1e-4) {
    const RadiosityMesh mesh = mesh_of(scene, meshing, group_emitters);
    auto ff = make_hemicube_form_factors(mesh, params(scene, resolution));
    SolverParams solver_params;
    solver_params.method = method;
    auto solver = make_solver(mesh, *ff, solver_params);
    StopCriteria stop;
    stop.tolerance = tolerance;
    run_solver(*solver, mesh, stop, std::chrono::steady_clock::now());
    const std::string name =
        what + " (hemicube " + std::to_string(resolution) + ", " + solver_method_name(method) + ")";
    const testing::PhysicalBound bound = expect_physical_bound(mesh, solver->state(), name);
    std::printf("physical bound: %s: max B / bound %.4f, max irradiance / max emitter B %.4f\n",
                name.c_str(), bound.worst_ratio, bound.worst_irradiance_ratio);
    return bound.worst_ratio;
  }
};

TEST_F(HemicubePhysicalBound, HoldsOnTheCornellBox) {
  std::vector<std::string> warnings;
  const Scene scene = load_gltf(RADLAB_ASSETS_DIR "/cornell_box.gltf", &warnings);
  // The bound holds at every step, so a solve stopped early checks it as well as a full one.
  solve_and_check(scene, MeshingParams{}, SolverMethod::southwell, 256, "Cornell box", false, 1e-3);
  solve_and_check(scene, MeshingParams{0.0f, 4}, SolverMethod::southwell, 128, "Cornell box k4",
                  false, 1e-2);
  solve_and_check(scene, MeshingParams{}, SolverMethod::jacobi, 128, "Cornell box");
}

TEST_F(HemicubePhysicalBound, HoldsNearABrightEmitter) {
  // Before the near field was handled: max B / bound 6.2 here (F(i → p) ≈ 12 under the
  // emitter's centre; the receiver took in 3.7 times its exact power).
  const Scene scene = testing::near_field_scene();
  solve_and_check(scene, MeshingParams{1.0f, 16}, SolverMethod::southwell, 256, "near field");
  solve_and_check(scene, MeshingParams{1.0f, 8}, SolverMethod::jacobi, 128, "near field");
  solve_and_check(scene, MeshingParams{1.0f, 16}, SolverMethod::southwell, 256,
                  "near field, grouped emitter", /*group_emitters=*/true);
}

TEST_F(HemicubePhysicalBound, HoldsOnTinyElementsFarAway) {
  // Before the cap: max B / bound 5.1 (an element that caught one cell got F(i → p) ≈ 5).
  const Scene scene = testing::far_field_scene();
  solve_and_check(scene, MeshingParams{1.0f, 32}, SolverMethod::southwell, 32, "far field");
  solve_and_check(scene, MeshingParams{1.0f, 32}, SolverMethod::southwell, 32,
                  "far field, grouped emitter", /*group_emitters=*/true);
}

// The patch's bounding radius about its centre, whether or not the mesh filled it in.
double bounding_radius(const RadiosityMesh& mesh, const Patch& p) {
  double r = p.radius;
  for (std::uint32_t m = p.first_element; m < p.first_element + p.element_count; ++m) {
    const Element& member = mesh.elements[m];
    for (int v = 0; v < member.vertex_count; ++v) {
      r = std::max<double>(r, glm::length(mesh.positions[member.vertices[v]] - p.center));
    }
  }
  return r;
}

// The bound on F(e → p) that the back end uses for a grouped patch far away: a sphere of
// radius r about the patch's centre seen from the element.
double sphere_bound(const Element& e, const Patch& p, double r) {
  const glm::dvec3 to_center = glm::dvec3(p.center - e.center);
  const double d = glm::length(to_center);
  if (d <= r) return 1.0;
  const double alpha = std::asin(r / d);
  const double cosine = std::clamp(glm::dot(glm::dvec3(e.normal), to_center) / d, -1.0, 1.0);
  const double off = std::max(0.0, std::acos(cosine) - alpha);
  return off >= 0.5 * std::numbers::pi ? 0.0 : (r / d) * (r / d) * std::cos(off);
}

TEST_F(HemicubePhysicalBound, ColumnsNeverExceedTheUnoccludedFormFactor) {
  // Both scenes are convex (nothing between emitter and receiver), so the analytic back end
  // is exact. Near the shooter, where the hemicube carried 3.7 times the receiver's share,
  // the column is the exact value wherever it saw the element; far from it, where it carried
  // 2 % more than the exact values at the elements' centres, it keeps that power (within
  // kExactSlack, 25 %, of them), spread over the elements too small to catch a cell.
  struct Case {
    Scene scene;
    MeshingParams meshing;
    int resolution;
    double slack;  // over the exact value, per element
    double power;  // the column's power (Σ F · A) over the exact one's
  };
  for (const Case& c : {Case{testing::near_field_scene(), {1.0f, 16}, 256, 1e-4, 1.0},
                        Case{testing::far_field_scene(), {1.0f, 32}, 32, 0.25, 1.02}}) {
    const double slack = c.slack;
    const RadiosityMesh mesh = mesh_of(c.scene, c.meshing);
    auto hemicube = make_hemicube_form_factors(mesh, params(c.scene, c.resolution));
    auto exact = make_analytic_form_factors(mesh);
    std::vector<float> got(mesh.elements.size()), want(mesh.elements.size());
    for (std::size_t p = 0; p < mesh.patches.size(); ++p) {
      const Patch& patch = mesh.patches[p];
      if (mesh.surface_emission[patch.surface] == glm::vec3(0.0f)) continue;
      hemicube->from_patch(static_cast<int>(p), got);
      exact->from_patch(static_cast<int>(p), want);
      const double r = bounding_radius(mesh, patch);
      double got_power = 0.0, want_power = 0.0;
      for (std::size_t i = 0; i < got.size(); ++i) {
        const Element& e = mesh.elements[i];
        const bool far = glm::length(e.center - patch.center) >= 3.0 * r;
        const double limit = patch.is_grouped() && far ? sphere_bound(e, patch, r) : want[i];
        EXPECT_LE(got[i], limit * (1.0 + slack) + 1e-7) << "element " << i << " patch " << p;
        got_power += got[i] * e.area;
        want_power += want[i] * e.area;
      }
      std::printf("column power / exact: %.4f\n", got_power / want_power);
      EXPECT_NEAR(got_power / want_power, c.power, 0.01);
    }
    // Rows: the hemicube at each receiver's centre, uncorrected: its cells bound the sum.
    std::vector<float> row(mesh.patches.size());
    for (std::size_t i = 0; i < mesh.elements.size(); i += 7) {
      hemicube->to_patches(static_cast<int>(i), row);
      double sum = 0.0;
      for (float f : row) sum += f;
      EXPECT_LE(sum, 1.0 + 1e-6) << "element " << i;
    }
  }
}

}  // namespace
}  // namespace radlab
