#pragma once

#include <string>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "scene/texture.h"

namespace radlab {

// A surface material, as glTF's metallic-roughness model describes it, plus the diffuse split
// that radiosity needs.
struct Material {
  std::string name;
  glm::vec3 base_color{1.0f};  // baseColorFactor RGB
  float metallic = 1.0f;       // glTF defaults
  float roughness = 1.0f;
  float transmission = 0.0f;  // KHR_materials_transmission
  float ior = 1.5f;           // KHR_materials_ior
  // KHR_materials_diffuse_transmission: the share of the diffuse light that goes through to
  // the far hemisphere, scattered evenly (a Lambertian transmission lobe), and its tint.
  float diffuse_transmission = 0.0f;
  glm::vec3 diffuse_transmission_color{1.0f};
  // KHR_materials_dispersion: 20 / V_d, V_d the Abbe number at the d line; 0: none (the ior
  // is the same at every wavelength). The tracers fit Cauchy's n(λ) through ior (spectrum.h).
  float dispersion = 0.0f;
  // Emitted radiance in W·sr⁻¹·m⁻²: emissiveFactor × KHR_materials_emissive_strength. Reports
  // speak of exitance, which is π times this on a Lambertian emitter.
  glm::vec3 emission{0.0f};
  // Diffuse reflectance ρ = base_color × (1 − metallic) × (1 − transmission), clamped to
  // [0, 0.999] so that no closed scene can gain energy. With a base colour texture it is the
  // factor the texture multiplies, clamped to [0, 1]: ρ is clamped where the texture is applied
  // (textured_reflectance).
  glm::vec3 reflectance{0.0f};
  // Diffuse transmittance τ = diffuse_transmission_color × diffuse_transmission × (1 − metallic)
  // × (1 − transmission) (the spec's: it does not take the base colour), ρ + τ clamped below
  // kMaxReflectance.
  glm::vec3 transmittance{0.0f};
  // baseColorTexture and emissiveTexture: they multiply base_color (so ρ) and emission where
  // used. The Surface's texcoords hold the sets they name.
  TextureRef base_color_texture;
  TextureRef emissive_texture;

  bool textured() const { return base_color_texture.used() || emissive_texture.used(); }
  bool translucent() const {
    return transmittance.x > 0.0f || transmittance.y > 0.0f || transmittance.z > 0.0f;
  }
  bool emits() const { return emission.x > 0.0f || emission.y > 0.0f || emission.z > 0.0f; }
};

constexpr float kMaxReflectance = 0.999f;

// ρ before clamping, as glTF's own model splits the base colour.
inline glm::vec3 unclamped_diffuse_reflectance(const Material& m) {
  return m.base_color * (1.0f - m.metallic) * (1.0f - m.transmission) *
         (1.0f - m.diffuse_transmission);
}

// τ before clamping (KHR_materials_diffuse_transmission's diffuse BTDF weight). It is a share
// of the dielectric's diffuse part, as ρ is: metal and specular transmission take theirs first.
inline glm::vec3 unclamped_diffuse_transmittance(const Material& m) {
  return m.diffuse_transmission_color *
         (m.diffuse_transmission * (1.0f - m.metallic) * (1.0f - m.transmission));
}

// ρ at a point of a textured surface: the factor times the texture, clamped as ρ must be.
inline glm::vec3 textured_reflectance(const Material& m, glm::vec3 texture_factor) {
  return glm::min(m.reflectance * texture_factor, glm::vec3(kMaxReflectance));
}

// What the albedo view shows: the base colour, whatever share of it is diffuse, specular or
// transmitted. Mirrors, glass and glTF's default material (metallic 1) would otherwise look black.
inline glm::vec3 total_albedo(const Material& m) { return m.base_color; }

}  // namespace radlab
