// Diffuse transmission through the GPU hemicube: each layer of a translucent surface is seen,
// and shoots, from its own hemisphere only (the two coincident layers are drawn one-sided).
// The exact cases of radiosity/translucent_test_scenes.h, looser than the ray-cast back end's.

#include <chrono>
#include <numbers>

#include <gtest/gtest.h>

#include "gl_context_fixture.h"

#include "gl/hemicube_form_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/physical_bound.h"
#include "radiosity/solvers/solve_run.h"
#include "radiosity/translucent_test_scenes.h"
#include "raytrace/embree_ray_queries.h"

namespace radlab {
namespace {

class HemicubeTranslucentTest : public testing::GlContextTest {
 protected:
  struct Solved {
    RadiosityMesh mesh;
    SolverState state;
  };
  static Solved solve(const Scene& scene, const MeshingParams& meshing, SolverMethod method) {
    Solved out;
    out.mesh = build_radiosity_mesh(scene, meshing);
    const auto rays = build_embree_ray_queries(scene);
    const float radius = scene_bounds(scene).radius();
    mark_covered_elements(&out.mesh, *rays, radius);
    auto ff = make_hemicube_form_factors(out.mesh, HemicubeParams{256, false, radius});
    SolverParams params;
    params.method = method;
    auto solver = make_solver(out.mesh, *ff, params);
    StopCriteria stop;
    stop.tolerance = 1e-8;
    run_solver(*solver, out.mesh, stop, std::chrono::steady_clock::now());
    out.state = solver->state();
    const PowerBalance p = power_balance(out.mesh, out.state);
    EXPECT_NEAR((p.absorbed.x + p.escaped.x + p.unshot.x) / p.emitted.x, 1.0, 1e-9);
    // ρ + τ of the brightest emitter at most (the bound counts no point light's relays).
    if (out.mesh.lights.empty()) testing::expect_physical_bound(out.mesh, out.state, "hemicube");
    return out;
  }
  // Σ values·A over a surface's uncovered elements on one side (and the area, in *area).
  static double side_sum(const Solved& s, int surface, bool back,
                         const std::vector<glm::dvec3>& values, double* area) {
    double sum = 0.0;
    *area = 0.0;
    for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
      const Element& e = s.mesh.elements[i];
      if (e.covered || (surface >= 0 && e.surface != surface) ||
          s.mesh.patches[e.patch].back != back)
        continue;
      sum += values[i].x * e.area;
      *area += e.area;
    }
    return sum;
  }
};

TEST_F(HemicubeTranslucentTest, ThinPlateTransmitsToItsFarSide) {
  const testing::ThinPlate plate;
  const Scene scene = plate.scene();
  for (SolverMethod method : {SolverMethod::southwell, SolverMethod::jacobi}) {
    const Solved s = solve(scene, {0.125f, 1}, method);
    const int p = testing::surface_named(scene, "plate");
    const int r = testing::surface_named(scene, "receiver");
    double area = 0.0;
    const double front = side_sum(s, p, false, s.state.radiosity, &area) / area;
    EXPECT_NEAR(front / plate.front_radiosity(), 1.0, 0.03) << solver_method_name(method);
    const double back = side_sum(s, p, true, s.state.radiosity, &area) / area;
    EXPECT_NEAR(back / plate.back_radiosity(), 1.0, 0.03) << solver_method_name(method);
    const double h = side_sum(s, r, false, s.state.irradiance, &area) / area;
    EXPECT_NEAR(h / plate.receiver_irradiance(), 1.0, 0.04) << solver_method_name(method);
  }
}

TEST_F(HemicubeTranslucentTest, LampshadePassesItsShareToTheRoom) {
  const testing::Lampshade lampshade;
  const Scene scene = lampshade.scene();
  const Solved s = solve(scene, {0.2f, 2}, SolverMethod::southwell);
  double direct = 0.0, room = 0.0;
  for (std::size_t i = 0; i < s.mesh.elements.size(); ++i) {
    const Element& e = s.mesh.elements[i];
    if (e.covered) continue;
    if (s.mesh.patches[e.patch].twin < 0) room += s.state.irradiance[i].x * e.area;
    if (s.mesh.patches[e.patch].back) direct += s.state.direct_irradiance[i].x * e.area;
  }
  EXPECT_NEAR(direct / (4.0 * std::numbers::pi), 1.0, 0.03);
  EXPECT_NEAR(room / (lampshade.room_share() * direct), 1.0, 0.03);
}

}  // namespace
}  // namespace radlab
