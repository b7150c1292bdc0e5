#pragma once

// Scenes with a translucent surface (KHR_materials_diffuse_transmission) and their exact
// answers, for the radiosity tests of every form-factor back end.

#include <cmath>
#include <numbers>
#include <string>

#include "radiosity/howell_view_factors.h"
#include "radiosity/radiosity_test_scenes.h"
#include "scene/scene.h"

namespace radlab::testing {

// A material that reflects ρ and transmits τ (grey), split as the extension splits it.
inline int add_translucent(Scene* scene, float rho, float tau) {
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

inline int surface_named(const Scene& scene, const std::string& name) {
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    if (scene.surfaces[s].name == name) return static_cast<int>(s);
  }
  return -1;
}

// A thin translucent plate (disk radius r_t at height h = 0.3, front up) between a black
// emitter above it (disk r_e at 2h, facing down, radiance 1: exitance E = π) and a black
// receiver below (disk r_r at 0, facing up), coaxial. The plate is wider than both, so it
// blocks every straight path from emitter to receiver, and nothing else reflects: the light
// arriving on the plate's front is H_f(x) = E · F(dx → emitter), its back receives nothing, so
//   B_front(x) = ρ·H_f(x),  B_back(x) = τ·H_f(x),
// the plate's mean front radiosity is ρ·E·F(T → E) (Howell C-41), its back's τ·E·F(T → E),
// and the receiver's mean irradiance is
//   H_R = (1/A_R) ∫_T τ E F(dx → E) F(dx → R) dA = (2π τ E / A_R) ∫₀^r_t F_E(r) F_R(r) r dr,
// F(r) the view factor from a point at radius r to a parallel coaxial disk (Howell B-13 off
// its axis): F = ½ [1 − (h² + r² − a²) / √((h² + r² + a²)² − 4a²r²)].
struct ThinPlate {
  double rho = 0.3, tau = 0.5, h = 0.3, r_e = 0.3, r_t = 0.5, r_r = 0.4;
  double exitance = std::numbers::pi;
  // The disks are polygons of their areas: 16 sides come closer to the disks' view factors
  // (within 1 %) than 96, whose sliver triangles mesh worse, and keep the direct solve small
  // (600 elements at MeshingParams{0.125, 1}).
  int sides = 16;

  Scene scene() const {
    Scene scene;
    const int lamp = add_material(&scene, glm::vec3(0.0f), glm::vec3(1.0f));
    const int black = add_material(&scene, glm::vec3(0.0f));
    const int plate = add_translucent(&scene, static_cast<float>(rho), static_cast<float>(tau));
    add_disk(&scene, "emitter", lamp, {0, 0, static_cast<float>(2 * h)}, static_cast<float>(r_e),
             false, sides);
    add_disk(&scene, "plate", plate, {0, 0, static_cast<float>(h)}, static_cast<float>(r_t), true,
             sides);
    add_disk(&scene, "receiver", black, {0, 0, 0}, static_cast<float>(r_r), true, sides);
    return scene;
  }

  static double off_axis_point_to_disk(double r, double h, double a) {
    const double s = h * h + r * r + a * a;
    return 0.5 * (1.0 - (h * h + r * r - a * a) / std::sqrt(s * s - 4.0 * a * a * r * r));
  }

  double front_radiosity() const { return rho * exitance * coaxial_disks(r_t, r_e, h); }
  double back_radiosity() const { return tau * exitance * coaxial_disks(r_t, r_e, h); }
  double receiver_irradiance() const {
    // Simpson's rule on the radial integral (smooth: 400 intervals are exact to 1e-9).
    const int n = 400;
    double integral = 0.0;
    for (int k = 0; k <= n; ++k) {
      const double x = r_t * k / n;
      const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
      integral += w * off_axis_point_to_disk(x, h, r_e) * off_axis_point_to_disk(x, h, r_r) * x;
    }
    integral *= r_t / n / 3.0;
    return 2.0 * std::numbers::pi * tau * exitance * integral / (std::numbers::pi * r_r * r_r);
  }
};

// A lampshade: a closed translucent box (ρ, τ; [0.3, 0.7]³, its front outwards) around a point
// light of intensity 1 (power Φ = 4π) at the centre of a black unit room. Inside, the shade
// sees only itself: what its inner side receives, P, is Φ plus ρ·P reflected back in, so
// P = Φ/(1 − ρ); τ·P leaves through it, all of it absorbed by the room, and (1 − ρ − τ)·P is
// absorbed by the shade.
struct Lampshade {
  double rho = 0.3, tau = 0.5;

  Scene scene() const {
    Scene scene;
    const int black = add_material(&scene, glm::vec3(0.0f));
    const int shade = add_translucent(&scene, static_cast<float>(rho), static_cast<float>(tau));
    add_closed_box(&scene, black, 1.0f);
    // The box [0.3, 0.7]³, each face counter-clockwise seen from outside.
    const float lo = 0.3f, hi = 0.7f;
    const glm::vec3 c[8] = {{lo, lo, lo}, {hi, lo, lo}, {hi, hi, lo}, {lo, hi, lo},
                            {lo, lo, hi}, {hi, lo, hi}, {hi, hi, hi}, {lo, hi, hi}};
    const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                             {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
    for (int f = 0; f < 6; ++f) {
      add_quad(&scene, "shade" + std::to_string(f), shade, c[faces[f][0]], c[faces[f][1]],
               c[faces[f][2]], c[faces[f][3]]);
    }
    Light bulb;
    bulb.type = Light::Type::point;
    bulb.position = glm::vec3(0.5f);
    bulb.intensity = 1.0f;
    scene.lights.push_back(bulb);
    return scene;
  }
  double room_share() const { return tau / (1.0 - rho); }  // of the power on the shade's inside
};

}  // namespace radlab::testing
