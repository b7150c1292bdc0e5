#pragma once

// The physical bound on a radiosity solution, for any back end and solver: no element's
// irradiance can exceed the largest radiosity in the scene (which holds when Σ_p F(i → p) ≤ 1
// for every element i), and the largest radiosity is an emitter's, so every element has
//   B ≤ E + ρ · (H_d + max_emitter_B) + τ · (H_d,twin + max_emitter_B)
// per channel (H_d: what the point and spot lights, the sky and the sun deliver directly, 0
// without them; τ and H_d,twin: a translucent element passes on τ of what its other side
// receives, and since ρ + τ < 1 the largest B is still an emitter's). Under a sky and a sun
// (scene/sky.h) the brightest source may be the sky itself, or a surface that they light
// directly, whose B is at most the largest direct irradiance π L_zenith + E_sun: max_emitter_B
// is then max(max_emitter_B, that). Form factors that blow up near a shooter or on tiny
// elements break it by whole factors.
// Also: the near-field stress scenes that the back ends are checked on.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/radiosity_test_scenes.h"
#include "radiosity/solvers/solver.h"

namespace radlab::testing {

struct PhysicalBound {
  double worst_ratio = 0.0;  // max over uncovered elements and channels of B / bound
  std::size_t worst_element = 0;
  int worst_channel = 0;
  // max over uncovered elements and channels with ρ + τ > 0 of (B − E) over its bound's
  // ρ · (H_d + max B) + τ · (H_d,twin + max B):
  // the share of the largest physical irradiance that the worst element gets
  double worst_irradiance_ratio = 0.0;
  std::size_t violations = 0;  // element channels over the bound by more than the slack
  // The largest B of an uncovered emitting element, or the sky and sun's largest irradiance.
  glm::dvec3 max_emitter_b{0.0};
  std::string describe(const RadiosityMesh& mesh, const SolverState& state) const {
    std::ostringstream out;
    const std::size_t i = worst_element;
    out << "worst B / bound " << worst_ratio << " at element " << i << " (surface "
        << mesh.elements[i].surface << ", channel " << worst_channel << ", B "
        << state.radiosity[i][worst_channel] << ", max emitter B " << max_emitter_b[worst_channel]
        << "), worst irradiance / max B " << worst_irradiance_ratio << "; " << violations
        << " element channels over";
    return out.str();
  }
};

// B / bound over every uncovered element and channel, with B the solver's radiosity without
// the ambient term (SolverState::radiosity); `sky` the sky and sun the solver shot.
inline PhysicalBound physical_bound(const RadiosityMesh& mesh, const SolverState& state,
                                    double slack = 1e-3, const Sky& sky = {}) {
  PhysicalBound out;
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (e.covered || mesh.emission(e) == glm::vec3(0.0f)) continue;
    out.max_emitter_b = glm::max(out.max_emitter_b, state.radiosity[i]);
  }
  out.max_emitter_b = glm::max(out.max_emitter_b, glm::dvec3(sky.max_irradiance()));
  const double scale = std::max({out.max_emitter_b.x, out.max_emitter_b.y, out.max_emitter_b.z});
  for (std::size_t i = 0; i < mesh.elements.size(); ++i) {
    const Element& e = mesh.elements[i];
    if (e.covered) continue;
    // A translucent element also sends on τ of what its twin receives (B = E + ρH + τH_twin),
    // and the twin's direct light is its own: the bound is E + ρ(H_d + M) + τ(H_d,twin + M).
    const glm::dvec3 emission(mesh.emission(e)), rho(mesh.reflectance(e)),
        tau(mesh.transmittance(e));
    auto direct_on = [&](std::size_t k) {
      return k < state.direct_irradiance.size() ? state.direct_irradiance[k] : glm::dvec3(0.0);
    };
    const glm::dvec3 direct = direct_on(i);
    const glm::dvec3 twin_direct = tau == glm::dvec3(0.0)
                                       ? glm::dvec3(0.0)
                                       : direct_on(static_cast<std::size_t>(mesh.twin_of(e)));
    for (int c = 0; c < 3; ++c) {
      const double reflected = rho[c] * (direct[c] + out.max_emitter_b[c]) +
                               tau[c] * (twin_direct[c] + out.max_emitter_b[c]);
      const double bound = emission[c] + reflected;
      const double b = state.radiosity[i][c];
      // Rounding only where the bound itself is 0 (a black element must stay black).
      const double allowed = bound * (1.0 + slack) + 1e-9 * scale;
      const double ratio =
          bound > 0.0 ? b / bound : (b > allowed ? std::numeric_limits<double>::infinity() : 0.0);
      if (b > allowed) ++out.violations;
      if (reflected > 0.0) {
        out.worst_irradiance_ratio =
            std::max(out.worst_irradiance_ratio, (b - emission[c]) / reflected);
      }
      if (ratio > out.worst_ratio) {
        out.worst_ratio = ratio;
        out.worst_element = i;
        out.worst_channel = c;
      }
    }
  }
  return out;
}

// Checks every uncovered element: B ≤ (E + ρ · (H_d + max_emitter_B)
// + τ · (H_d,twin + max_emitter_B)) · (1 + slack), the sky and sun counted as above. One
// failure for the whole mesh, naming the worst element.
inline PhysicalBound expect_physical_bound(const RadiosityMesh& mesh, const SolverState& state,
                                           const std::string& what = "", double slack = 1e-3,
                                           const Sky& sky = {}) {
  const PhysicalBound b = physical_bound(mesh, state, slack, sky);
  EXPECT_EQ(b.violations, 0u) << what << ": " << b.describe(mesh, state);
  return b;
}

// A near-field stress scene: a bright 1 × 1 emitter facing down (one patch at patch size 1,
// ρ 0.5 so it takes part in the bounces) with a 0.5 × 0.5 receiver tilted by 30° close under
// it, from 0.28 below its plane up to 0.03 below it. A hemicube at the emitter's centre sees
// the receiver's middle 0.155 away and by reciprocity gives it F(i → p) ≈ A_p cos / (π d²)
// ≈ 11, where no form factor can exceed 1.
inline Scene near_field_scene() {
  Scene scene;
  const int lamp = add_material(&scene, glm::vec3(0.5f), glm::vec3(4.0f));
  const int white = add_material(&scene, glm::vec3(0.8f, 0.6f, 0.4f));
  add_quad(&scene, "emitter", lamp, {-0.5f, -0.5f, 0.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 0.0f},
           {0.5f, -0.5f, 0.0f});  // normal −z
  const float c = std::cos(0.5236f) * 0.25f, s = std::sin(0.5236f) * 0.25f, z = -0.155f;
  // Tilted about the x axis: its +y edge rises towards the emitter; the normal leans to −y.
  add_quad(&scene, "receiver", white, {-0.25f, -c, z - s}, {0.25f, -c, z - s}, {0.25f, c, z + s},
           {-0.25f, c, z + s});
  return scene;
}

// The far-field stress scene: the same emitter, and a 0.5 × 0.5 receiver 4 below it (well
// past the near field) in elements much smaller than what one hemicube cell covers there (at
// MeshingParams{1, 32} and resolution 32, a cell covers 0.25 × 0.25, an element at most
// 0.03 across): an element that catches a cell gets the cell's whole delta form factor over
// its own area, F(i → p) ≈ 1.3 to 5 where the exact value is 0.02.
inline Scene far_field_scene() {
  Scene scene;
  const int lamp = add_material(&scene, glm::vec3(0.5f), glm::vec3(4.0f));
  const int white = add_material(&scene, glm::vec3(0.8f));
  add_quad(&scene, "emitter", lamp, {-0.5f, -0.5f, 0.0f}, {-0.5f, 0.5f, 0.0f}, {0.5f, 0.5f, 0.0f},
           {0.5f, -0.5f, 0.0f});
  const float h = 0.25f, z = -4.0f;
  add_quad(&scene, "receiver", white, {-h, -h, z}, {h, -h, z}, {h, h, z}, {-h, h, z});
  return scene;
}

}  // namespace radlab::testing
