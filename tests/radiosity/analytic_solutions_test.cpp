// Whole-pipeline tests with exact answers, computed here from the formulas: the furnace,
// view factors from Howell's catalogue, the CIE 171:2006 integrating cube, energy balance,
// and the four solvers agreeing with one another.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "howell_view_factors.h"
#include "radiosity_test_scenes.h"
#include "radiosity_test_support.h"

namespace radlab {
namespace {

using testing::add_closed_box;
using testing::add_disk;
using testing::add_material;
using testing::add_quad;
using testing::Backend;
using testing::kExactCaseThreshold;
using testing::solve_scene;
using testing::surface;

const SolverMethod kIterative[] = {SolverMethod::southwell, SolverMethod::gauss_seidel,
                                   SolverMethod::jacobi, SolverMethod::hierarchical};
// The solvers of one discrete system (element × patch form factors), which agree to rounding;
// the hierarchical solver links elements to elements and clusters, a finer system of its own.
const SolverMethod kShootingAndGathering[] = {SolverMethod::southwell, SolverMethod::gauss_seidel,
                                              SolverMethod::jacobi};

// --- The furnace: every surface of a closed box emits E and reflects ρ, so B = E/(1 − ρ). ---

class Furnace : public ::testing::TestWithParam<std::tuple<SolverMethod, float>> {};

TEST_P(Furnace, RadiosityIsEmissionOverOneMinusReflectance) {
  const auto [method, rho] = GetParam();
  Scene scene;
  const float radiance = 1.0f;
  const int m = add_material(&scene, glm::vec3(rho), glm::vec3(radiance));
  add_closed_box(&scene, m, 1.0f);
  for (Backend backend : {Backend::analytic, Backend::raycast}) {
    const auto solved = solve_scene(scene, {0.5f, 2}, method, backend, 1e-7);
    ASSERT_TRUE(solved.run.converged);
    const double e = std::numbers::pi * radiance;
    const double expected = e / (1.0 - rho);
    for (std::size_t i = 0; i < solved.mesh.elements.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        ASSERT_NEAR(solved.state.radiosity[i][c] / expected, 1.0, 2e-3)
            << solver_method_name(method) << " ρ=" << rho << " element " << i;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AllSolvers, Furnace,
    ::testing::Combine(::testing::Values(SolverMethod::southwell, SolverMethod::gauss_seidel,
                                         SolverMethod::jacobi, SolverMethod::direct,
                                         SolverMethod::hierarchical),
                       ::testing::Values(0.3f, 0.6f, 0.9f)),
    [](const auto& info) {
      std::string name = solver_method_name(std::get<0>(info.param));
      name += "_rho" + std::to_string(static_cast<int>(std::get<1>(info.param) * 100));
      for (char& c : name)
        if (c == '-') c = '_';
      return name;
    });

// --- View factors: a black emitter E and a receiver of ρ = 0.5 show B = ρ·E·F. ---

struct ViewFactorCase {
  double expected_f = 0.0;
  Scene scene;
};

double receiver_form_factor(const Scene& scene, SolverMethod method) {
  const auto solved = solve_scene(scene, {0.125f, 2}, method);
  const double e = surface(solved, "emitter").emission.x;
  return surface(solved, "receiver").radiosity.x / (0.5 * e);
}

Scene two_surfaces() {
  Scene scene;
  add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));  // 0: black emitter
  add_material(&scene, glm::vec3(0.5f));                   // 1: receiver
  return scene;
}

TEST(ViewFactors, ParallelOpposedRectangles) {
  // Howell C-11: rectangles a × b, directly opposed at distance c.
  const double a = 1.0, b = 0.5, c = 0.4;
  const double f = testing::parallel_rectangles(a, b, c);
  Scene scene = two_surfaces();
  const float fa = a, fb = b, fc = c;
  add_quad(&scene, "receiver", 1, {0, 0, 0}, {fa, 0, 0}, {fa, fb, 0}, {0, fb, 0});     // faces +z
  add_quad(&scene, "emitter", 0, {0, 0, fc}, {0, fb, fc}, {fa, fb, fc}, {fa, 0, fc});  // faces −z
  for (SolverMethod method : kIterative) {
    EXPECT_NEAR(receiver_form_factor(scene, method) / f, 1.0, 0.01) << solver_method_name(method);
  }
}

TEST(ViewFactors, PerpendicularRectanglesWithACommonEdge) {
  // Howell C-14: receiver w × l in the plane z = 0, emitter h × l in the plane y = 0, sharing
  // the edge of length l along x. H = h/l, W = w/l.
  const double l = 1.0, w = 0.6, h = 0.8;
  const double f = testing::perpendicular_rectangles(l, w, h);
  Scene scene = two_surfaces();
  const float fl = l, fw = w, fh = h;
  add_quad(&scene, "receiver", 1, {0, 0, 0}, {fl, 0, 0}, {fl, fw, 0}, {0, fw, 0});  // faces +z
  add_quad(&scene, "emitter", 0, {0, 0, 0}, {0, 0, fh}, {fl, 0, fh}, {fl, 0, 0});   // faces +y
  for (SolverMethod method : kIterative) {
    EXPECT_NEAR(receiver_form_factor(scene, method) / f, 1.0, 0.01) << solver_method_name(method);
  }
}

TEST(ViewFactors, CoaxialParallelDisks) {
  // Howell C-41: receiver radius r1, emitter radius r2, distance h.
  const double r1 = 0.5, r2 = 0.3, h = 0.4;
  const double f = testing::coaxial_disks(r1, r2, h);
  Scene scene = two_surfaces();
  add_disk(&scene, "receiver", 1, {0, 0, 0}, r1, true);
  add_disk(&scene, "emitter", 0, {0, 0, static_cast<float>(h)}, r2, false);
  EXPECT_NEAR(receiver_form_factor(scene, SolverMethod::southwell) / f, 1.0, 0.01);
}

TEST(ViewFactors, DifferentialAreaToADisk) {
  // Howell B-13: a small area on the axis of a parallel disk, F = r²/(h² + r²).
  const double r = 0.5, h = 0.7;
  const double f = testing::point_to_disk(r, h);
  Scene scene = two_surfaces();
  const float s = 0.01f;
  add_quad(&scene, "receiver", 1, {-s, -s, 0}, {s, -s, 0}, {s, s, 0}, {-s, s, 0});
  add_disk(&scene, "emitter", 0, {0, 0, static_cast<float>(h)}, r, false);
  EXPECT_NEAR(receiver_form_factor(scene, SolverMethod::southwell) / f, 1.0, 0.01);
}

// --- CIE 171:2006 test case 5.8: in a closed room of uniform ρ, Σ AᵢBᵢ = Φ/(1 − ρ). ---

TEST(IntegratingCube, TotalRadiosityIsEmittedPowerOverOneMinusReflectance) {
  for (const auto& [rho, method] :
       {std::pair{0.5f, SolverMethod::southwell}, std::pair{0.8f, SolverMethod::southwell},
        std::pair{0.5f, SolverMethod::hierarchical}, std::pair{0.8f, SolverMethod::hierarchical}}) {
    Scene scene;
    const int wall = add_material(&scene, glm::vec3(rho));
    const int lamp = add_material(&scene, glm::vec3(rho), glm::vec3(10.0f));
    add_closed_box(&scene, wall, 2.0f, lamp);
    const auto solved = solve_scene(scene, {0.5f, 2}, method, Backend::raycast, 1e-6);
    double total = 0.0;
    for (const auto& s : solved.surfaces) total += s.radiosity.x * s.area;
    const double emitted = solved.power.emitted.x;
    EXPECT_NEAR(emitted, std::numbers::pi * 10.0 * 4.0,
                1e-3);  // exitance π·L over the 2 × 2 ceiling
    EXPECT_NEAR(total / (emitted / (1.0 - rho)), 1.0, 0.005)
        << "ρ=" << rho << " " << solver_method_name(method);
  }
}

// --- Reciprocity and energy balance. ---

TEST(Reciprocity, AreaTimesFormFactorIsSymmetric) {
  Scene scene = two_surfaces();
  add_quad(&scene, "a", 1, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "b", 1, {0.3f, 0, 0.5f}, {0.3f, 0.8f, 0.9f}, {1.3f, 0.8f, 0.9f},
           {1.3f, 0, 0.5f});
  RadiosityMesh mesh = build_radiosity_mesh(scene, {1.0f, 16});  // one patch each
  ASSERT_EQ(mesh.patches.size(), 2u);
  auto ff = make_analytic_form_factors(mesh);
  std::vector<float> to_a(mesh.elements.size()), to_b(mesh.elements.size());
  ff->from_patch(0, to_a);
  ff->from_patch(1, to_b);
  double a_fab = 0.0, b_fba = 0.0;  // A_a F(a → b) and A_b F(b → a), by quadrature
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (e.patch == 0)
      a_fab += e.area * to_b[i];
    else
      b_fba += e.area * to_a[i];
  }
  ASSERT_GT(a_fab, 0.01);
  EXPECT_NEAR(a_fab / b_fba, 1.0, 0.002);
}

TEST(EnergyBalance, AbsorbedPlusEscapedPlusUnshotIsEmitted) {
  Scene scene = two_surfaces();
  scene.materials[0].reflectance = glm::vec3(0.3f, 0.6f, 0.9f);  // a reflecting emitter
  add_quad(&scene, "receiver", 1, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "emitter", 0, {0, 0, 0.5f}, {0, 1, 0.5f}, {1, 1, 0.5f}, {1, 0, 0.5f});
  for (SolverMethod method :
       {SolverMethod::southwell, SolverMethod::gauss_seidel, SolverMethod::jacobi,
        SolverMethod::direct, SolverMethod::hierarchical}) {
    for (int steps : {1, 3, 50}) {
      const auto s = solve_scene(scene, {0.25f, 2}, method, Backend::raycast, 0.0, false, steps);
      const glm::dvec3 sum = s.power.absorbed + s.power.escaped + s.power.unshot;
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(sum[c] / s.power.emitted[c], 1.0, 1e-9)
            << solver_method_name(method) << " after " << steps << " steps, channel " << c;
        EXPECT_GT(s.power.escaped[c], 0.0);  // an open scene loses light
        EXPECT_GE(s.power.absorbed[c], 0.0);
      }
    }
  }
}

// --- All solvers find the same discrete solution. ---

// A closed box with a coloured wall and a lamp, occlusion by a floating panel.
Scene box_with_a_red_wall_and_a_panel() {
  Scene scene;
  const int white = add_material(&scene, glm::vec3(0.7f, 0.7f, 0.7f));
  const int lamp = add_material(&scene, glm::vec3(0.5f), glm::vec3(5.0f));
  add_closed_box(&scene, white, 1.0f, lamp);
  const int red = add_material(&scene, glm::vec3(0.8f, 0.1f, 0.1f));
  scene.surfaces[2].material = red;
  add_quad(&scene, "panel", white, {0.3f, 0.5f, 0.3f}, {0.3f, 0.5f, 0.7f}, {0.7f, 0.5f, 0.7f},
           {0.7f, 0.5f, 0.3f});
  return scene;
}

TEST(Solvers, AgreeOnTheCornellBoxLikeScene) {
  const Scene scene = box_with_a_red_wall_and_a_panel();
  const auto reference = solve_scene(scene, {0.34f, 1}, SolverMethod::direct);
  for (SolverMethod method : kShootingAndGathering) {
    for (bool overshooting : {false, true}) {
      if (overshooting && method != SolverMethod::southwell) continue;
      const auto s = solve_scene(scene, {0.34f, 1}, method, Backend::raycast, 1e-8, overshooting);
      ASSERT_TRUE(s.run.converged) << solver_method_name(method);
      for (std::size_t i = 0; i < s.state.radiosity.size(); ++i) {
        for (int c = 0; c < 3; ++c) {
          ASSERT_NEAR(s.state.radiosity[i][c], reference.state.radiosity[i][c],
                      1e-5 * (1.0 + reference.state.radiosity[i][c]))
              << solver_method_name(method) << (overshooting ? " overshooting" : "") << " element "
              << i;
        }
      }
    }
  }
}

TEST(Solvers, AgreeWhereABlockCoversPartOfAPatch) {
  // A block standing on the floor of a lit box: the floor elements under it are covered and
  // hold no light, inside patches that are partly lit. Shooting must spread a patch's power
  // over its uncovered part only, as the gathering solvers and the direct solve do; spread
  // over the whole patch, the covered share of every shot was lost (1.5 % of the Cornell
  // box's light).
  Scene scene;
  const int white = add_material(&scene, glm::vec3(0.7f));
  const int lamp = add_material(&scene, glm::vec3(0.5f), glm::vec3(5.0f));
  add_closed_box(&scene, white, 1.0f, lamp);
  const glm::vec3 a(0.3f, 0.0f, 0.3f), b(0.62f, 0.3f, 0.62f);
  add_quad(&scene, "block_top", white, {a.x, b.y, a.z}, {a.x, b.y, b.z}, {b.x, b.y, b.z},
           {b.x, b.y, a.z});
  add_quad(&scene, "block_x0", white, {a.x, a.y, a.z}, {a.x, a.y, b.z}, {a.x, b.y, b.z},
           {a.x, b.y, a.z});
  add_quad(&scene, "block_x1", white, {b.x, a.y, a.z}, {b.x, b.y, a.z}, {b.x, b.y, b.z},
           {b.x, a.y, b.z});
  add_quad(&scene, "block_z0", white, {a.x, a.y, a.z}, {a.x, b.y, a.z}, {b.x, b.y, a.z},
           {b.x, a.y, a.z});
  add_quad(&scene, "block_z1", white, {a.x, a.y, b.z}, {b.x, a.y, b.z}, {b.x, b.y, b.z},
           {a.x, b.y, b.z});
  const MeshingParams meshing{0.5f, 4};
  const auto reference = solve_scene(scene, meshing, SolverMethod::direct);
  std::size_t covered = 0;
  for (const Element& e : reference.mesh.elements) covered += e.covered;
  ASSERT_GT(covered, 0u);
  for (SolverMethod method : kShootingAndGathering) {
    const auto s = solve_scene(scene, meshing, method, Backend::raycast, 1e-9);
    ASSERT_TRUE(s.run.converged) << solver_method_name(method);
    for (std::size_t k = 0; k < s.surfaces.size(); ++k) {
      EXPECT_NEAR(s.surfaces[k].radiosity.x, reference.surfaces[k].radiosity.x,
                  1e-5 * reference.surfaces[k].radiosity.x)
          << solver_method_name(method) << " " << s.surfaces[k].name;
    }
  }
}

// The hierarchical solver solves its own, finer system; at the default threshold its surface
// means stay within 2 % of the direct solve's wherever light arrives, occlusion included.
TEST(Solvers, HierarchicalAgreesWithTheDirectSolveOnSurfaceMeans) {
  const Scene scene = box_with_a_red_wall_and_a_panel();
  const MeshingParams meshing{0.25f, 2};
  const auto reference = solve_scene(scene, meshing, SolverMethod::direct);
  for (double threshold : {kExactCaseThreshold, SolverParams{}.hierarchical_threshold}) {
    const auto s = solve_scene(scene, meshing, SolverMethod::hierarchical, Backend::raycast, 1e-6,
                               false, 0, threshold);
    ASSERT_TRUE(s.run.converged);
    EXPECT_GT(s.state.links, 0u);
    for (std::size_t k = 0; k < s.surfaces.size(); ++k) {
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(s.surfaces[k].radiosity[c] / reference.surfaces[k].radiosity[c], 1.0, 0.02)
            << s.surfaces[k].name << " channel " << c << " threshold " << threshold;
      }
    }
  }
}

TEST(Solvers, OvershootingNeedsFewerShotsInABrightRoom) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.9f));
  const int lamp = add_material(&scene, glm::vec3(0.9f), glm::vec3(1.0f));
  add_closed_box(&scene, m, 1.0f, lamp);
  const auto plain =
      solve_scene(scene, {0.25f, 1}, SolverMethod::southwell, Backend::analytic, 1e-4);
  const auto over =
      solve_scene(scene, {0.25f, 1}, SolverMethod::southwell, Backend::analytic, 1e-4, true);
  ASSERT_TRUE(plain.run.converged);
  ASSERT_TRUE(over.run.converged);
  EXPECT_LT(over.run.iterations, plain.run.iterations);
}

TEST(Solvers, NoEmitterGivesBlackWithoutNaN) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.5f));
  add_closed_box(&scene, m, 1.0f);
  for (SolverMethod method :
       {SolverMethod::southwell, SolverMethod::gauss_seidel, SolverMethod::jacobi,
        SolverMethod::direct, SolverMethod::hierarchical}) {
    const auto s = solve_scene(scene, {0.5f, 1}, method, Backend::raycast, 1e-3, false, 5);
    EXPECT_EQ(s.run.unshot_fraction, 0.0);
    for (const auto& b : s.state.radiosity) EXPECT_EQ(b, glm::dvec3(0.0));
  }
}

TEST(Solvers, AmbientTermBringsAnEarlyStopCloserToTheAnswer) {
  Scene scene;
  const int m = add_material(&scene, glm::vec3(0.8f));
  const int lamp = add_material(&scene, glm::vec3(0.8f), glm::vec3(1.0f));
  add_closed_box(&scene, m, 1.0f, lamp);
  const auto converged =
      solve_scene(scene, {0.25f, 1}, SolverMethod::southwell, Backend::analytic, 1e-8);
  const auto early =
      solve_scene(scene, {0.25f, 1}, SolverMethod::southwell, Backend::analytic, 0.0, false, 10);
  const auto with_ambient = shown_radiosity(early.mesh, early.state, true);
  double error_plain = 0.0, error_ambient = 0.0;
  for (std::size_t i = 0; i < with_ambient.size(); ++i) {
    error_plain += std::fabs(early.state.radiosity[i].x - converged.state.radiosity[i].x);
    error_ambient += std::fabs(with_ambient[i].x - converged.state.radiosity[i].x);
  }
  EXPECT_LT(error_ambient, 0.5 * error_plain);
}

}  // namespace
}  // namespace radlab
