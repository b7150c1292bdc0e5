#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace radlab {

// Light from outside the scene (issue 15: unlit models opened lit): a sky at infinity over the
// upper hemisphere and a distant sun. +Y is up, as in glTF; below the horizon nothing shines
// (the model floats over a black ground). Shared by radiosity (which receives it through
// ray-cast visibility, as direct light) and the ray tracers (escaping rays see the sky, the sun
// is a directional light), so that all of them light a scene alike. White: the radiances and
// the irradiance are per unit of colour.

enum class SkyModel {
  none,
  uniform,   // the same radiance from every direction above the horizon
  overcast,  // the CIE standard overcast sky: L(θ) = L_z (1 + 2 cos θ) / 3, θ from the zenith
};

const char* sky_model_name(SkyModel model);
bool parse_sky_model(const std::string& text, SkyModel* model);

struct Sun {
  bool on = false;
  // Degrees. Azimuth: from +Z (where a glTF model's front faces) towards +X; elevation: above
  // the horizon.
  float azimuth_deg = 0.0f;
  float elevation_deg = 45.0f;
  float irradiance = 1.0f;  // W/m² on a surface facing the sun, unoccluded
  // Unit, from the scene towards the sun.
  glm::vec3 direction() const;
};

struct Sky {
  SkyModel model = SkyModel::none;
  // The zenith radiance, W·m⁻²·sr⁻¹; 0 picks the model's default (default_zenith_radiance).
  float zenith_radiance = 0.0f;
  Sun sun;

  bool has_sky() const { return model != SkyModel::none; }
  // Whether the sky or the sun lights anything.
  bool lights() const { return has_sky() || sun.on; }
  // The zenith radiance in effect.
  float zenith() const;
  // The sky's radiance arriving from direction w (unit, pointing away from the receiver);
  // 0 at and below the horizon, and without a sky.
  float radiance(const glm::vec3& w) const;
  // The largest radiance of any direction (the zenith's).
  float max_radiance() const { return has_sky() ? zenith() : 0.0f; }
  // In closed form: the irradiance on an unoccluded surface of unit normal n from the sky
  // alone (no sun): ∫ L(w) max(0, n·w) dω over the upper hemisphere. Horizontal and facing up:
  // π L for the uniform sky, (7/9) π L_z for the overcast one.
  double unoccluded_irradiance(const glm::vec3& n) const;
  // Sky and sun at their most: the largest irradiance any surface can receive directly.
  double max_irradiance() const;

  bool operator==(const Sky& other) const;
};

// The default zenith radiance: 1/π for the uniform sky and 9/(7π) for the overcast one, so
// that an unoccluded horizontal floor receives E = 1 W/m² under either.
float default_zenith_radiance(SkyModel model);

// Tangents t and b of the unit normal n, (t, b, n) right-handed and orthonormal: Duff et al.
// 2017, without a branch on the pole.
inline void tangent_frame(const glm::vec3& n, glm::vec3* t, glm::vec3* b) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float c = n.x * n.y * a;
  *t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * c, -sign * n.x);
  *b = glm::vec3(c, sign + n.y * n.y * a, -n.y);
}

// A cosine-weighted direction about the unit normal n from (u1, u2) in the unit square (the
// sampling both radiosity and the ray tracer estimate the sky's visible part with): sin²θ = u1,
// φ = 2π·u2 from tangent_frame's t towards its b.
inline glm::vec3 cosine_weighted_direction(const glm::vec3& n, float u1, float u2) {
  const float r = std::sqrt(u1);
  const float phi = 2.0f * std::numbers::pi_v<float> * u2;
  const float x = r * std::cos(phi), y = r * std::sin(phi);
  const float z = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y));
  glm::vec3 t, bt;
  tangent_frame(n, &t, &bt);
  return glm::normalize(x * t + y * bt + z * n);
}

}  // namespace radlab
