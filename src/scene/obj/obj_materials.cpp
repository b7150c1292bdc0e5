// MTL materials in glTF's metallic-roughness terms (material.h), as the ray tracer and the
// radiosity solver read them.

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include "scene/finite.h"
#include "scene/obj/obj_model.h"

namespace radlab {
namespace {

std::string format_rgb(glm::vec3 v) {
  std::ostringstream s;
  s << '(' << v.x << ", " << v.y << ", " << v.z << ')';
  return s.str();
}

float luminance(glm::vec3 v) { return 0.2126f * v.x + 0.7152f * v.y + 0.0722f * v.z; }

// A colour the file gives: non-finite refused, negative clamped to 0 with a warning.
glm::vec3 colour(glm::vec3 v, const std::string& material, const char* key,
                 const ObjReport& report) {
  if (!all_finite(v)) report.fail("material '" + material + "': " + key + " is not finite");
  if (glm::any(glm::lessThan(v, glm::vec3(0.0f)))) {
    report.warn("material '" + material + "': negative " + key + " " + format_rgb(v) +
                " clamped to 0");
    v = glm::max(v, glm::vec3(0.0f));
  }
  return v;
}

// illum 3: reflection on, ray trace on; 5: the same with Fresnel reflection.
bool mirror_model(int illum) { return illum == 3 || illum == 5; }
// illum 4, 6, 7: glass (refraction); 9: glass, reflection off.
bool glass_model(int illum) { return illum == 4 || illum == 6 || illum == 7 || illum == 9; }

}  // namespace

Material obj_default_material() {
  Material m;
  m.name = "default";
  m.base_color = glm::vec3(0.8f);
  m.metallic = 0.0f;
  m.reflectance = unclamped_diffuse_reflectance(m);
  return m;
}

Material obj_material(const ObjMaterialValues& v, const ObjReport& report) {
  Material m;
  m.name = v.name.empty() ? "unnamed" : v.name;
  const glm::vec3 kd = colour(v.kd, m.name, "Kd", report);
  const glm::vec3 ks = colour(v.ks, m.name, "Ks", report);
  m.emission = colour(v.ke, m.name, "Ke", report);
  m.metallic = 0.0f;
  m.roughness = 1.0f;
  m.base_color = kd;

  if (!std::isfinite(v.d)) report.fail("material '" + m.name + "': d is not finite");
  const float d = std::clamp(v.d, 0.0f, 1.0f);
  if (d != v.d) {
    report.warn("material '" + m.name + "': d " + std::to_string(v.d) + " clamped to [0, 1]");
  }

  if (mirror_model(v.illum) && luminance(ks) > 0.0f) {
    // A diffuse share Kd and a mirror share Ks, as one base colour split by metallic: exact
    // when the two are grey or of one hue, as MTL files write them.
    m.base_color = glm::min(kd + ks, glm::vec3(1.0f));
    m.metallic = std::clamp(luminance(ks) / std::max(luminance(kd + ks), 1e-6f), 0.0f, 1.0f);
    m.roughness = 0.0f;
  } else if (glass_model(v.illum)) {
    // Clear glass, tinted by Tf where the file gives one.
    const glm::vec3 tf = colour(v.tf, m.name, "Tf", report);
    m.base_color = luminance(tf) > 0.0f ? glm::min(tf, glm::vec3(1.0f)) : glm::vec3(1.0f);
    m.transmission = 1.0f;
    m.roughness = 0.0f;
  } else if (d < 1.0f) {
    // Dissolved: the share 1 − d passes through, undeviated unless Ni says otherwise.
    m.transmission = 1.0f - d;
    m.roughness = 0.0f;
  }

  if (!std::isfinite(v.ni) || v.ni < 1.0f) {
    if (m.transmission > 0.0f) {
      report.warn("material '" + m.name + "': Ni " + std::to_string(v.ni) + " replaced by 1.5");
    }
    m.ior = 1.5f;
  } else {
    m.ior = v.ni;
  }

  const glm::vec3 rho = unclamped_diffuse_reflectance(m);
  // With map_Kd, Kd is the factor the texture multiplies: ρ is clamped per point instead.
  const float ceiling = v.map_kd_texture >= 0 ? 1.0f : kMaxReflectance;
  m.reflectance = glm::clamp(rho, glm::vec3(0.0f), glm::vec3(ceiling));
  if (m.reflectance != rho) {
    report.warn("material '" + m.name + "': diffuse reflectance " + format_rgb(rho) +
                " clamped to [0, 0.999]");
  }
  return m;
}

}  // namespace radlab
