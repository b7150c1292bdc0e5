// Diffuse transmission (KHR_materials_diffuse_transmission) in radiosity: a translucent element
// has a radiosity on each side, B_front = E + ρH_f + τH_b and B_back = ρH_b + τH_f
// (radiosity/translucent_mesh.h). Exact answers from Howell's view factors and from the power
// balance of a closed lampshade; radiosity against the path tracer on a translucent panel.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "howell_view_factors.h"
#include "radiosity/translucent_mesh.h"
#include "radiosity_test_scenes.h"
#include "radiosity_test_support.h"
#include "raytrace/path_tracer.h"
#include "raytrace/trace_scene.h"
#include "raytrace/trace_test_scenes.h"

namespace radlab {
namespace {

using testing::add_closed_box;
using testing::add_disk;
using testing::add_material;
using testing::add_quad;
using testing::add_solid_box;
using testing::Backend;
using testing::solve_scene;

int add_translucent(Scene* scene, float rho, float tau) {
  Material m;
  m.name = "translucent" + std::to_string(scene->materials.size());
  m.metallic = 0.0f;
  m.diffuse_transmission = tau;
  m.base_color = glm::vec3(rho / (1.0f - tau));
  m.reflectance = unclamped_diffuse_reflectance(m);
  m.transmittance = unclamped_diffuse_transmittance(m);
  scene->materials.push_back(m);
  return static_cast<int>(scene->materials.size()) - 1;
}

int surface_index(const Scene& scene, const std::string& name) {
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    if (scene.surfaces[s].name == name) return static_cast<int>(s);
  }
  return -1;
}

// Area-weighted mean of `values` (red channel) over a surface's uncovered elements on one side.
double side_mean(const testing::Solved& solved, int surface, bool back,
                 const std::vector<glm::dvec3>& values) {
  double sum = 0.0, area = 0.0;
  for (std::size_t i = 0; i < solved.mesh.elements.size(); ++i) {
    const Element& e = solved.mesh.elements[i];
    if (e.surface != surface || e.covered || solved.mesh.patches[e.patch].back != back) continue;
    sum += values[i].x * e.area;
    area += e.area;
  }
  return sum / area;
}

void expect_power_balance(const testing::Solved& solved, const std::string& what) {
  const PowerBalance& p = solved.power;
  const double total = p.absorbed.x + p.escaped.x + p.unshot.x;
  EXPECT_NEAR(total / p.emitted.x, 1.0, 1e-9) << what;
  EXPECT_GE(p.absorbed.x, 0.0) << what;
}

TEST(DiffuseTransmissionMaterial, SplitsTheBaseColourAsTheSpecSays) {
  Scene scene;
  const int m = add_translucent(&scene, 0.3f, 0.6f);
  const Material& mat = scene.materials[m];
  EXPECT_NEAR(mat.reflectance.x, 0.3f, 1e-6f);    // baseColor × (1 − diffuseTransmissionFactor)
  EXPECT_NEAR(mat.transmittance.x, 0.6f, 1e-6f);  // colour factor 1 × factor: no baseColor
  EXPECT_TRUE(mat.translucent());
}

TEST(DiffuseTransmissionMesh, EachTranslucentElementHasATwinFacingTheOtherWay) {
  Scene scene;
  const int plate = add_translucent(&scene, 0.2f, 0.5f);
  const int grey = add_material(&scene, glm::vec3(0.5f));
  add_quad(&scene, "plate", plate, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0});
  add_quad(&scene, "floor", grey, {0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1});
  const RadiosityMesh mesh = build_radiosity_mesh(scene, {0.5f, 2});
  ASSERT_TRUE(mesh.translucent());
  std::size_t twins = 0;
  for (const Element& e : mesh.elements) {
    const std::int64_t t = mesh.twin_of(e);
    if (e.surface == 1) {
      EXPECT_EQ(t, -1);
      continue;
    }
    ASSERT_GE(t, 0);
    const Element& twin = mesh.elements[static_cast<std::size_t>(t)];
    EXPECT_EQ(mesh.twin_of(twin), static_cast<std::int64_t>(mesh.index_of(e)));
    EXPECT_NEAR(glm::dot(twin.normal, e.normal), -1.0f, 1e-6f);
    EXPECT_NEAR(glm::length(twin.center - e.center), 0.0f, 1e-6f);
    EXPECT_FLOAT_EQ(twin.area, e.area);
    ++twins;
  }
  EXPECT_EQ(twins, 2u * 16u);  // 4 patches × 4 elements, on each side
}

// A thin translucent plate (disk radius r_t at height h₁ = 0.3, front up) between a black
// emitter above it (disk r_e at 2h₁, facing down, exitance E) and a black receiver below
// (disk r_r at 0, facing up), coaxial. The plate is wider than both, so it blocks every
// straight path from emitter to receiver, and nothing else reflects: the light arriving on
// the plate's front is H_f(x) = E · F(dx → emitter), its back receives nothing, so
//   B_front(x) = ρ·H_f(x),  B_back(x) = τ·H_f(x),
// the plate's mean front radiosity is ρ·E·F(T → E) (Howell C-41) and its back τ·E·F(T → E),
// and the receiver's mean irradiance is
//   H_R = (1/A_R) ∫_T τ E F(dx → E) F(dx → R) dA = (2π τ E / A_R) ∫₀^r_t F_E(r) F_R(r) r dr,
// with F(r) the view factor from a point at radius r to a parallel coaxial disk (Howell B-13
// off its axis): F = ½ [1 − (h² + r² − a²) / √((h² + r² + a²)² − 4a²r²)].
double off_axis_point_to_disk(double r, double h, double a) {
  const double s = h * h + r * r + a * a;
  return 0.5 * (1.0 - (h * h + r * r - a * a) / std::sqrt(s * s - 4.0 * a * a * r * r));
}

class ThinPlate : public ::testing::TestWithParam<SolverMethod> {};

TEST_P(ThinPlate, TransmitsTauOfWhatItReceivesToTheFarSide) {
  const SolverMethod method = GetParam();
  const double rho = 0.3, tau = 0.5, h = 0.3, r_e = 0.3, r_t = 0.5, r_r = 0.4;
  Scene scene;
  const int lamp = add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));
  const int black = add_material(&scene, glm::vec3(0.0f));
  const int plate = add_translucent(&scene, static_cast<float>(rho), static_cast<float>(tau));
  add_disk(&scene, "emitter", lamp, {0, 0, static_cast<float>(2 * h)}, r_e, false);
  add_disk(&scene, "plate", plate, {0, 0, static_cast<float>(h)}, r_t, true);
  add_disk(&scene, "receiver", black, {0, 0, 0}, r_r, true);
  const auto solved = solve_scene(scene, {0.125f, 2}, method, Backend::raycast, 1e-9);
  ASSERT_TRUE(solved.run.converged);

  const double e = std::numbers::pi;  // exitance of radiance 1
  const double f_te = testing::coaxial_disks(r_t, r_e, h);
  const int p = surface_index(scene, "plate"), r = surface_index(scene, "receiver");
  EXPECT_NEAR(side_mean(solved, p, false, solved.state.radiosity) / (rho * e * f_te), 1.0, 0.02);
  EXPECT_NEAR(side_mean(solved, p, true, solved.state.radiosity) / (tau * e * f_te), 1.0, 0.02);
  EXPECT_NEAR(side_mean(solved, p, true, solved.state.irradiance), 0.0, 1e-6);

  // Simpson's rule on the radial integral (smooth: 400 intervals are exact to 1e-9).
  const int n = 400;
  double integral = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double x = r_t * k / n;
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    integral += w * off_axis_point_to_disk(x, h, r_e) * off_axis_point_to_disk(x, h, r_r) * x;
  }
  integral *= r_t / n / 3.0;
  const double expected_h =
      2.0 * std::numbers::pi * tau * e * integral / (std::numbers::pi * r_r * r_r);
  EXPECT_NEAR(side_mean(solved, r, false, solved.state.irradiance) / expected_h, 1.0, 0.02);
  expect_power_balance(solved, solver_method_name(method));
}

INSTANTIATE_TEST_SUITE_P(ShootingAndGathering, ThinPlate,
                         ::testing::Values(SolverMethod::southwell, SolverMethod::gauss_seidel,
                                           SolverMethod::jacobi, SolverMethod::direct),
                         [](const auto& info) {
                           std::string name = solver_method_name(info.param);
                           for (char& c : name)
                             if (c == '-') c = '_';
                           return name;
                         });

// A lampshade: a closed translucent box (ρ, τ) around a point light of power Φ, inside a black
// room. Inside, the shade sees only itself: what its inner side receives, P, is Φ plus ρ·P
// reflected back in, so P = Φ/(1 − ρ); τ·P leaves through it, all of it absorbed by the room,
// and (1 − ρ − τ)·P is absorbed by the shade.
TEST(Lampshade, PassesTauOverOneMinusRhoOfThePowerToTheRoom) {
  const double rho = 0.3, tau = 0.5;
  Scene scene;
  const int black = add_material(&scene, glm::vec3(0.0f));
  const int shade = add_translucent(&scene, static_cast<float>(rho), static_cast<float>(tau));
  add_closed_box(&scene, black, 1.0f);
  add_solid_box(&scene, "shade", shade, glm::vec3(0.3f), glm::vec3(0.7f));
  Light bulb;
  bulb.type = Light::Type::point;
  bulb.position = glm::vec3(0.5f);
  bulb.intensity = 1.0f;
  scene.lights.push_back(bulb);
  for (SolverMethod method : {SolverMethod::southwell, SolverMethod::gauss_seidel}) {
    const auto solved = solve_scene(scene, {0.1f, 2}, method, Backend::raycast, 1e-9);
    ASSERT_TRUE(solved.run.converged);
    expect_power_balance(solved, solver_method_name(method));
    const int s = surface_index(scene, "shade");
    double direct = 0.0, room = 0.0, outer = 0.0;
    for (std::size_t i = 0; i < solved.mesh.elements.size(); ++i) {
      const Element& e = solved.mesh.elements[i];
      if (e.covered) continue;
      if (e.surface != s)
        room += solved.state.irradiance[i].x * e.area;
      else if (solved.mesh.patches[e.patch].back)  // the inner side
        direct += solved.state.direct_irradiance[i].x * e.area;
      else
        outer += solved.state.irradiance[i].x * e.area;
    }
    const double phi = 4.0 * std::numbers::pi;
    EXPECT_NEAR(direct / phi, 1.0, 0.02) << "the bulb's light all falls on the shade's inside";
    EXPECT_NEAR(room / (tau / (1.0 - rho) * direct), 1.0, 0.02) << solver_method_name(method);
    EXPECT_NEAR(outer / direct, 0.0, 1e-9) << "the black room sends nothing back";
  }
}

// Radiosity against the path tracer: an emitter above a translucent panel that hides it from a
// grey floor; the floor's middle is lit through the panel only. Its mean radiance from the
// radiosity solution (Southwell, ray-cast form factors) and from paths traced straight down
// onto the same squares must agree within the mesh's and the paths' error.
TEST(DiffuseTransmissionAgreement, RadiosityAndPathTracerSeeTheSameFloor) {
  Scene scene;
  const int lamp = add_material(&scene, glm::vec3(0.0f), glm::vec3(4.0f));
  const int grey = add_material(&scene, glm::vec3(0.5f));
  const int panel = add_translucent(&scene, 0.2f, 0.6f);
  add_quad(&scene, "emitter", lamp, {-0.2f, -0.2f, 1}, {-0.2f, 0.2f, 1}, {0.2f, 0.2f, 1},
           {0.2f, -0.2f, 1});  // faces −z
  add_quad(&scene, "panel", panel, {-0.5f, -0.5f, 0.6f}, {0.5f, -0.5f, 0.6f}, {0.5f, 0.5f, 0.6f},
           {-0.5f, 0.5f, 0.6f});  // faces +z, towards the emitter
  add_quad(&scene, "floor", grey, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0});
  const auto solved =
      solve_scene(scene, {0.25f, 2}, SolverMethod::southwell, Backend::raycast, 1e-6);
  ASSERT_TRUE(solved.run.converged);
  expect_power_balance(solved, "southwell");

  // The floor's elements (0.125 across) inside the middle square |x|, |y| < 0.25.
  const float half = 0.25f;
  const int floor = surface_index(scene, "floor");
  double sum = 0.0, area = 0.0;
  for (std::size_t i = 0; i < solved.mesh.elements.size(); ++i) {
    const Element& e = solved.mesh.elements[i];
    if (e.surface != floor || std::fabs(e.center.x) > half || std::fabs(e.center.y) > half)
      continue;
    sum += solved.state.radiosity[i].x * e.area;
    area += e.area;
  }
  ASSERT_NEAR(area, 4 * half * half, 1e-4);
  const double radiosity_radiance = sum / area / std::numbers::pi;

  const TraceScene trace(scene);
  TraceParams params;
  params.max_depth = 16;
  const PathTracer tracer(trace, params);
  const int side = 128;
  double traced = 0.0;
  RayCounts counts;
  for (int k = 0; k < side * side; ++k) {
    Sampler sampler(7, static_cast<std::uint32_t>(k), 0);
    const float x = -half + 2 * half * ((k % side) + sampler.uniform()) / side;
    const float y = -half + 2 * half * ((k / side) + sampler.uniform()) / side;
    traced += tracer.radiance({x, y, 0.3f}, {0, 0, -1}, sampler, &counts).x;
  }
  traced /= side * side;
  EXPECT_GT(traced, 0.0);
  EXPECT_NEAR(radiosity_radiance / traced, 1.0, 0.04)
      << "radiosity " << radiosity_radiance << ", path traced " << traced;
}

}  // namespace
}  // namespace radlab
