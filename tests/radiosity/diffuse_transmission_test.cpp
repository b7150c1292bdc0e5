// Diffuse transmission (KHR_materials_diffuse_transmission) in radiosity: a translucent element
// has a radiosity on each side, B_front = E + ρH_f + τH_b and B_back = ρH_b + τH_f
// (radiosity/meshing/translucent_mesh.h). Exact answers from Howell's view factors and from the
// power balance of a closed lampshade (radiosity/translucent_test_scenes.h); radiosity against the
// path tracer on a translucent panel.

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "radiosity/meshing/translucent_mesh.h"
#include "radiosity/translucent_test_scenes.h"
#include "radiosity_test_scenes.h"
#include "radiosity_test_support.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/path_tracer.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;
using testing::add_translucent;
using testing::Backend;
using testing::solve_scene;
using testing::surface_named;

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
  // Both are shares of the dielectric's diffuse part: metal and specular transmission first.
  Material half = mat;
  half.metallic = 0.5f;
  half.transmission = 0.5f;
  EXPECT_NEAR(unclamped_diffuse_reflectance(half).x, 0.3f * 0.25f, 1e-6f);
  EXPECT_NEAR(unclamped_diffuse_transmittance(half).x, 0.6f * 0.25f, 1e-6f);
  half.diffuse_transmission_color = glm::vec3(1.0f, 0.5f, 0.25f);
  EXPECT_NEAR(unclamped_diffuse_transmittance(half).z, 0.25f * 0.6f * 0.25f, 1e-6f);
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

// The plate between an emitter and a receiver (testing::ThinPlate): each side's mean radiosity
// and the receiver's irradiance against Howell's view factors.
class ThinPlate : public ::testing::TestWithParam<SolverMethod> {};

TEST_P(ThinPlate, TransmitsTauOfWhatItReceivesToTheFarSide) {
  const SolverMethod method = GetParam();
  const testing::ThinPlate plate;
  const Scene scene = plate.scene();
  const auto solved = solve_scene(scene, {0.125f, 1}, method, Backend::raycast, 1e-9);
  ASSERT_TRUE(solved.run.converged);
  const int p = surface_named(scene, "plate"), r = surface_named(scene, "receiver");
  const auto& b = solved.state.radiosity;
  EXPECT_NEAR(side_mean(solved, p, false, b) / plate.front_radiosity(), 1.0, 0.02);
  EXPECT_NEAR(side_mean(solved, p, true, b) / plate.back_radiosity(), 1.0, 0.02);
  EXPECT_NEAR(side_mean(solved, p, true, solved.state.irradiance), 0.0, 1e-6);
  EXPECT_NEAR(side_mean(solved, r, false, solved.state.irradiance) / plate.receiver_irradiance(),
              1.0, 0.02);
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

// The lampshade (testing::Lampshade): τ/(1 − ρ) of the power on its inside reaches the room.
TEST(Lampshade, PassesTauOverOneMinusRhoOfThePowerToTheRoom) {
  const testing::Lampshade lampshade;
  const Scene scene = lampshade.scene();
  for (SolverMethod method : {SolverMethod::southwell, SolverMethod::gauss_seidel}) {
    const auto solved = solve_scene(scene, {0.2f, 2}, method, Backend::raycast, 1e-9);
    ASSERT_TRUE(solved.run.converged);
    expect_power_balance(solved, solver_method_name(method));
    double direct = 0.0, room = 0.0, outer = 0.0;
    for (std::size_t i = 0; i < solved.mesh.elements.size(); ++i) {
      const Element& e = solved.mesh.elements[i];
      if (e.covered) continue;
      if (solved.mesh.patches[e.patch].twin < 0)
        room += solved.state.irradiance[i].x * e.area;
      else if (solved.mesh.patches[e.patch].back)  // the inner side
        direct += solved.state.direct_irradiance[i].x * e.area;
      else
        outer += solved.state.irradiance[i].x * e.area;
    }
    EXPECT_NEAR(direct / (4.0 * std::numbers::pi), 1.0, 0.02)
        << "the bulb's light all falls on the shade's inside";
    EXPECT_NEAR(room / (lampshade.room_share() * direct), 1.0, 0.02) << solver_method_name(method);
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
  const int floor = surface_named(scene, "floor");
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
  std::printf("translucent panel: floor radiance %.5f by radiosity, %.5f path traced\n",
              radiosity_radiance, traced);
  EXPECT_GT(traced, 0.0);
  EXPECT_NEAR(radiosity_radiance / traced, 1.0, 0.04)
      << "radiosity " << radiosity_radiance << ", path traced " << traced;
}

}  // namespace
}  // namespace radlab
