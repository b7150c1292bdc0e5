// Element sizes 1e4 apart in one scene: a 1 m floor in 1/16 m elements under a 1e-4 m plate
// in 1/16e4 m elements, 0.5 m above it. The tiny plate is as good as a differential area, so
// its view factor to the floor is known exactly; the floor's to the plate follows by
// reciprocity, with form factors near 1e-8.

#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "stress_support.h"

namespace radlab {
namespace {

using testing::add_material;
using testing::add_quad;
using testing::Backend;
using testing::solve_scene;
using testing::surface;

// The plate is one element (a face smaller than the element size is never cut), the floor
// 16 × 16: elements of 1/16 m and 6.25e-6 m, 1e4 apart.
constexpr float kSide = 1.0f, kTiny = 6.25e-6f, kHeight = 0.5f;

// Howell B-3: from a differential area to a parallel rectangle a × b whose corner lies on its
// normal at distance c; four of them make a square centred under the area.
double point_to_corner_rectangle(double a, double b, double c) {
  const double X = a / c, Y = b / c;
  return 1.0 / (2.0 * std::numbers::pi) *
         (X / std::sqrt(1 + X * X) * std::atan(Y / std::sqrt(1 + X * X)) +
          Y / std::sqrt(1 + Y * Y) * std::atan(X / std::sqrt(1 + Y * Y)));
}
double point_to_centred_square(double side, double c) {
  return 4.0 * point_to_corner_rectangle(side / 2, side / 2, c);
}

// floor_emits: the floor is a black emitter and the plate reflects ρ = 0.5, else the other way.
Scene floor_and_tiny_plate(bool floor_emits) {
  Scene scene;
  const int emitter = add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));
  const int receiver = add_material(&scene, glm::vec3(0.5f));
  const float h = kSide / 2, t = kTiny / 2, c = kSide / 2;  // both centred over (0.5, 0.5)
  add_quad(&scene, "floor", floor_emits ? emitter : receiver, {c - h, 0, c - h}, {c - h, 0, c + h},
           {c + h, 0, c + h}, {c + h, 0, c - h});  // faces +y
  add_quad(&scene, "plate", floor_emits ? receiver : emitter, {c - t, kHeight, c - t},
           {c + t, kHeight, c - t}, {c + t, kHeight, c + t}, {c - t, kHeight, c + t});  // faces −y
  return scene;
}

const MeshingParams kMeshing{1.0f, 16};  // one patch each, 16 × 16 elements each

TEST(ElementSizeRatioStress, ReciprocityHoldsAcrossA1e4SizeRatio) {
  const Scene scene = floor_and_tiny_plate(true);
  const RadiosityMesh mesh = build_radiosity_mesh(scene, kMeshing);
  ASSERT_EQ(mesh.patches.size(), 2u);
  double smallest = 1e30, largest = 0.0;
  for (const Element& e : mesh.elements) {
    smallest = std::min(smallest, std::sqrt(double(e.area)));
    largest = std::max(largest, std::sqrt(double(e.area)));
  }
  // 6.25e-6 m elements at 0.5 m from the origin are sized to float's 6e-8 m steps: ~1 % off.
  EXPECT_NEAR(largest / smallest, 1e4, 200.0);
  auto ff = make_analytic_form_factors(mesh);
  std::vector<float> to_floor(mesh.elements.size()), to_plate(mesh.elements.size());
  ff->from_patch(0, to_floor);
  ff->from_patch(1, to_plate);
  double a_f_plate_floor = 0.0, a_f_floor_plate = 0.0;  // A_i F_ij, by quadrature over i
  double plate_area = 0.0;  // as meshed: float positions make it 1e-8 m² only to ~1e-3
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    ASSERT_TRUE(std::isfinite(to_floor[i]) && std::isfinite(to_plate[i]));
    const Element& e = mesh.elements[i];
    if (e.patch == 1) a_f_plate_floor += double(e.area) * to_floor[i];
    if (e.patch == 1) plate_area += e.area;
    if (e.patch == 0) a_f_floor_plate += double(e.area) * to_plate[i];
  }
  const double exact = point_to_centred_square(kSide, kHeight);
  std::printf("[size ratio 1e4] F(plate→floor) %.7f (exact %.7f); A F: %.6e vs %.6e\n",
              a_f_plate_floor / plate_area, exact, a_f_plate_floor, a_f_floor_plate);
  EXPECT_NEAR(a_f_plate_floor / plate_area, exact, 1e-5);
  // 16 × 16 midpoint quadrature of a smooth kernel over the floor: well under 1 %.
  EXPECT_NEAR(a_f_floor_plate / a_f_plate_floor, 1.0, 5e-3);
}

TEST(ElementSizeRatioStress, BothDirectionsSolveFiniteAndConserveEnergy) {
  for (Backend backend : {Backend::analytic, Backend::raycast}) {
    for (bool floor_emits : {true, false}) {
      const Scene scene = floor_and_tiny_plate(floor_emits);
      const auto s = solve_scene(scene, kMeshing, SolverMethod::southwell, backend, 1e-9);
      ASSERT_TRUE(s.run.converged);
      EXPECT_EQ(stress::first_non_finite(s.state.radiosity), -1);
      const double e = std::numbers::pi;  // exitance of radiance 1
      const double f = point_to_centred_square(kSide, kHeight);
      if (floor_emits) {
        // B_plate = ρ E F(plate → floor), the same at each of its elements.
        EXPECT_NEAR(surface(s, "plate").radiosity.x / (0.5 * e * f), 1.0, 1e-4);
      } else {
        // The floor receives E A_plate F(plate → floor) and shows ρ times it, over its area.
        // The plate's area as meshed: its float corners round it by ~1 %.
        const double expected = 0.5 * e * surface(s, "plate").area * f / surface(s, "floor").area;
        EXPECT_NEAR(surface(s, "floor").radiosity.x / expected, 1.0, 5e-3);
      }
      for (int c = 0; c < 3; ++c) {
        const double total = s.power.absorbed[c] + s.power.escaped[c] + s.power.unshot[c];
        EXPECT_NEAR(total / s.power.emitted[c], 1.0, 1e-9);
        EXPECT_GE(s.power.escaped[c], 0.0);  // an open scene: light leaves, none is made
        EXPECT_GE(s.power.absorbed[c], 0.0);
      }
    }
  }
}

}  // namespace
}  // namespace radlab
