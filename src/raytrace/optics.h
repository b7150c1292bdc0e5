#pragma once

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "scene/material.h"
#include "scene/sky.h"

namespace radlab {

// Ideal specular optics, shared by the Whitted and path tracers. Directions are unit vectors;
// `incident` travels towards the surface; `normal` faces the side the incident ray comes from
// (dot(incident, normal) < 0).

// A cosine-weighted direction about the unit normal n from (u1, u2) in the unit square
// (Malley's method: a uniform disk point lifted up); its density is cos θ / π.
inline glm::vec3 cosine_direction(const glm::vec3& n, float u1, float u2) {
  return cosine_weighted_direction(n, u1, u2);  // the sky's sampling (scene/sky.h)
}

inline glm::vec3 reflect_direction(const glm::vec3& incident, const glm::vec3& normal) {
  return incident - 2.0f * glm::dot(incident, normal) * normal;
}

// Snell's law with η = n_from / n_to: t = η·i + (η·c − √(1 + η²(c² − 1)))·n, c = −i·n.
// Returns false on total internal reflection (the root's argument is negative).
inline bool refract_direction(const glm::vec3& incident, const glm::vec3& normal, float eta,
                              glm::vec3* transmitted) {
  const float c = -glm::dot(incident, normal);
  const float k = 1.0f + eta * eta * (c * c - 1.0f);
  if (k < 0.0f) return false;
  *transmitted = glm::normalize(eta * incident + (eta * c - std::sqrt(k)) * normal);
  return true;
}

// The unpolarised Fresnel reflectance of a dielectric interface, for cos θ_i = cos_i ≥ 0 and
// η = n_from / n_to; 1 under total internal reflection.
inline float fresnel_dielectric(float cos_i, float eta) {
  cos_i = std::clamp(cos_i, 0.0f, 1.0f);
  const float sin2_t = eta * eta * (1.0f - cos_i * cos_i);
  if (sin2_t >= 1.0f) return 1.0f;
  const float cos_t = std::sqrt(1.0f - sin2_t);
  // With n_from = η, n_to = 1 (only the ratio matters).
  const float r_s = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
  const float r_p = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
  return 0.5f * (r_s * r_s + r_p * r_p);
}

// Schlick's approximation for a metal of normal-incidence reflectance f0.
inline glm::vec3 schlick(const glm::vec3& f0, float cos_i) {
  const float m = 1.0f - std::clamp(cos_i, 0.0f, 1.0f);
  const float m5 = (m * m) * (m * m) * m;
  return f0 + (glm::vec3(1.0f) - f0) * m5;
}

// How a glTF material scatters, split into the lobes the tracers know.
struct SurfaceResponse {
  glm::vec3 diffuse{0.0f};  // Lambertian ρ (Material::reflectance)
  // Lambertian transmittance τ into the far hemisphere (Material::transmittance,
  // KHR_materials_diffuse_transmission).
  glm::vec3 translucent{0.0f};
  glm::vec3 metal{0.0f};  // mirror f0: base × metallic (Schlick on top)
  glm::vec3 glass{0.0f};  // tint of the dielectric lobe: base × transmission × (1 − metallic)
  float ior = 1.5f;
  float dispersion = 0.0f;  // Material::dispersion: the glass lobe's ior varies by wavelength
  // Phong highlights on glossy, not mirror-smooth surfaces: exponent 2/r² − 2 (the Blinn–
  // Beckmann correspondence), weight the glTF specular share.
  float phong_exponent = 0.0f;
  glm::vec3 phong{0.0f};
};

// Rougher than this, a surface is too dull for a highlight; smoother, it is a perfect mirror.
constexpr float kMirrorRoughness = 0.05f;
constexpr float kDullRoughness = 0.9f;

inline SurfaceResponse surface_response(const Material& m) {
  SurfaceResponse r;
  r.diffuse = m.reflectance;
  r.translucent = m.transmittance;
  r.metal = m.base_color * m.metallic;
  r.glass = m.base_color * (m.transmission * (1.0f - m.metallic));
  r.ior = std::max(m.ior, 1.0f);
  r.dispersion = m.dispersion;
  if (m.roughness > kMirrorRoughness && m.roughness < kDullRoughness) {
    r.phong_exponent = 2.0f / (m.roughness * m.roughness) - 2.0f;
    // A glossy metal's highlight is its colour; a dielectric's is glTF's 4 % F0.
    r.phong = glm::mix(glm::vec3(0.04f), m.base_color, m.metallic) * (1.0f - m.transmission);
    r.metal = glm::vec3(0.0f);  // glossy, not a mirror: the highlight stands in for it
  }
  return r;
}

inline float max_component(const glm::vec3& v) { return std::max(v.x, std::max(v.y, v.z)); }

// A textured translucent surface's ρ is kept below 1 − τ, as radiosity keeps it.
inline glm::vec3 diffuse_beside_transmission(const SurfaceResponse& r) {
  return glm::min(r.diffuse, glm::vec3(kMaxReflectance) - r.translucent);
}

inline bool finite_rgb(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace radlab
