// Materials, cameras and lights: the parts of a glTF file that are not geometry.

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "scene/finite.h"
#include "scene/gltf/gltf_reader.h"

namespace radlab {
namespace {

std::string format_rgb(glm::vec3 v) {
  std::ostringstream s;
  s << '(' << v.x << ", " << v.y << ", " << v.z << ')';
  return s.str();
}

// A number inside an extension object, or `fallback` when absent.
double extension_number(const tinygltf::ExtensionMap& extensions, const char* extension,
                        const char* key, double fallback) {
  auto it = extensions.find(extension);
  if (it == extensions.end() || !it->second.IsObject() || !it->second.Has(key)) return fallback;
  const tinygltf::Value& v = it->second.Get(key);
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

glm::vec3 rgb_of(const std::vector<double>& v, glm::vec3 fallback) {
  if (v.size() < 3) return fallback;
  return glm::vec3(static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2]));
}

// Clamps a factor glTF defines on [0, 1], warning when the file strays.
float unit_factor(const GltfReader& reader, const std::string& material, const char* name,
                  double value) {
  if (!std::isfinite(value)) reader.fail("material '" + material + "': " + name + " is not finite");
  if (value < 0.0 || value > 1.0) {
    reader.warn("material '" + material + "': " + name + " " + std::to_string(value) +
                " clamped to [0, 1]");
  }
  return static_cast<float>(std::clamp(value, 0.0, 1.0));
}

// KHR_materials_diffuse_transmission: diffuseTransmissionFactor and
// diffuseTransmissionColorFactor, each on [0, 1]. Its textures are not supported.
void read_diffuse_transmission(const GltfReader& reader, const tinygltf::Material& g, Material* m) {
  const char* kName = "KHR_materials_diffuse_transmission";
  auto it = g.extensions.find(kName);
  if (it == g.extensions.end() || !it->second.IsObject()) return;
  const tinygltf::Value& ext = it->second;
  m->diffuse_transmission =
      unit_factor(reader, m->name, "diffuseTransmissionFactor",
                  extension_number(g.extensions, kName, "diffuseTransmissionFactor", 0.0));
  if (ext.Has("diffuseTransmissionColorFactor")) {
    const tinygltf::Value& c = ext.Get("diffuseTransmissionColorFactor");
    if (!c.IsArray() || c.ArrayLen() != 3) {
      reader.fail("material '" + m->name +
                  "': diffuseTransmissionColorFactor must be an array of 3 numbers");
    }
    for (int k = 0; k < 3; ++k) {
      if (!c.Get(k).IsNumber()) {
        reader.fail("material '" + m->name +
                    "': diffuseTransmissionColorFactor must be an array of 3 numbers");
      }
      m->diffuse_transmission_color[k] = unit_factor(
          reader, m->name, "diffuseTransmissionColorFactor", c.Get(k).GetNumberAsDouble());
    }
  }
  for (const char* texture : {"diffuseTransmissionTexture", "diffuseTransmissionColorTexture"}) {
    if (ext.Has(texture))
      reader.warn("material '" + m->name + "': " + texture + " is not supported; ignored");
  }
}

// Fills in the diffuse split and clamps it, as material.h describes. A base colour texture
// multiplies the factor, so that the factor may be 1 (glTF's default) and ρ is clamped where the
// texture is applied instead (read_textures clamps it if the texture is left out).
void finish_material(const GltfReader& reader, Material* m, bool textured) {
  const glm::vec3 rho = unclamped_diffuse_reflectance(*m);
  m->reflectance = glm::clamp(rho, glm::vec3(0.0f), glm::vec3(textured ? 1.0f : kMaxReflectance));
  if (m->reflectance != rho) {
    reader.warn("material '" + m->name + "': diffuse reflectance " + format_rgb(rho) +
                " clamped to [0, 0.999]");
  }
  // Diffuse transmission: ρ + τ must stay below 1 (no closed scene may gain energy); both are
  // scaled down together where they do not.
  m->transmittance = unclamped_diffuse_transmittance(*m);
  const glm::vec3 sum = m->reflectance + m->transmittance;
  bool scaled = false;
  for (int c = 0; c < 3; ++c) {
    if (m->transmittance[c] > 0.0f && sum[c] > kMaxReflectance) {
      m->reflectance[c] *= kMaxReflectance / sum[c];
      m->transmittance[c] *= kMaxReflectance / sum[c];
      scaled = true;
    }
  }
  if (scaled) {
    reader.warn("material '" + m->name + "': diffuse reflectance + transmittance " +
                format_rgb(sum) + " scaled down to 0.999");
  }
  if (m->emission.x < 0.0f || m->emission.y < 0.0f || m->emission.z < 0.0f) {
    reader.warn("material '" + m->name + "': negative emission " + format_rgb(m->emission) +
                " clamped to 0");
    m->emission = glm::max(m->emission, glm::vec3(0.0f));
  }
}

}  // namespace

Material default_material() {
  Material m;
  m.name = "default";
  m.reflectance = unclamped_diffuse_reflectance(m);
  return m;
}

std::vector<Material> read_materials(const GltfReader& reader) {
  std::vector<Material> materials;
  const auto& source = reader.model.materials;
  for (std::size_t i = 0; i < source.size(); ++i) {
    const tinygltf::Material& g = source[i];
    Material m;
    m.name = g.name.empty() ? "material" + std::to_string(i) : g.name;
    const auto& pbr = g.pbrMetallicRoughness;
    m.base_color = rgb_of(pbr.baseColorFactor, glm::vec3(1.0f));
    if (!all_finite(m.base_color))
      reader.fail("material '" + m.name + "': baseColorFactor is not finite");
    if (glm::any(glm::lessThan(m.base_color, glm::vec3(0.0f)))) {
      reader.warn("material '" + m.name + "': negative baseColorFactor clamped to 0");
      m.base_color = glm::max(m.base_color, glm::vec3(0.0f));
    }
    m.metallic = unit_factor(reader, m.name, "metallicFactor", pbr.metallicFactor);
    m.roughness = unit_factor(reader, m.name, "roughnessFactor", pbr.roughnessFactor);
    m.transmission = unit_factor(
        reader, m.name, "transmissionFactor",
        extension_number(g.extensions, "KHR_materials_transmission", "transmissionFactor", 0.0));

    read_diffuse_transmission(reader, g, &m);

    const double ior = extension_number(g.extensions, "KHR_materials_ior", "ior", 1.5);
    if (!std::isfinite(ior) || (ior < 1.0 && ior != 0.0)) {
      reader.warn("material '" + m.name + "': ior " + std::to_string(ior) + " replaced by 1.5");
      m.ior = 1.5f;
    } else {
      m.ior = static_cast<float>(ior);
    }

    const double dispersion =
        extension_number(g.extensions, "KHR_materials_dispersion", "dispersion", 0.0);
    if (!std::isfinite(dispersion) || dispersion < 0.0) {
      reader.fail("material '" + m.name + "': dispersion " + std::to_string(dispersion) +
                  " must be finite and at least 0");
    }
    m.dispersion = static_cast<float>(dispersion);

    const double strength =
        extension_number(g.extensions, "KHR_materials_emissive_strength", "emissiveStrength", 1.0);
    m.emission = rgb_of(g.emissiveFactor, glm::vec3(0.0f)) * static_cast<float>(strength);
    if (!all_finite(m.emission)) reader.fail("material '" + m.name + "': emission is not finite");
    finish_material(reader, &m, pbr.baseColorTexture.index >= 0);
    materials.push_back(m);
  }
  return materials;
}

bool read_camera(const GltfReader& reader, int camera_index, const std::string& node_name,
                 const glm::mat4& world, Camera* camera) {
  const auto& cameras = reader.model.cameras;
  if (camera_index < 0 || static_cast<std::size_t>(camera_index) >= cameras.size()) {
    reader.fail("node '" + node_name + "': camera " + std::to_string(camera_index) +
                " out of range");
  }
  const tinygltf::Camera& g = cameras[camera_index];
  camera->name = !g.name.empty() ? g.name : node_name;
  if (g.type != "perspective") {
    reader.warn("camera '" + camera->name + "': " + g.type + " cameras are not supported; skipped");
    return false;
  }
  double yfov = g.perspective.yfov;
  if (!std::isfinite(yfov) || yfov <= 0.0 || yfov >= 3.1) {
    reader.warn("camera '" + camera->name + "': yfov " + std::to_string(yfov) +
                " replaced by 0.8 rad");
    yfov = 0.8;
  }
  camera->yfov = static_cast<float>(yfov);
  const glm::mat3 basis(world);
  camera->eye = glm::vec3(world[3]);
  const glm::vec3 forward = basis * glm::vec3(0.0f, 0.0f, -1.0f);
  const glm::vec3 up = basis * glm::vec3(0.0f, 1.0f, 0.0f);
  if (!all_finite(camera->eye) || glm::length(forward) < 1e-12f || glm::length(up) < 1e-12f ||
      !all_finite(forward) || !all_finite(up)) {
    reader.warn("camera '" + camera->name + "': degenerate node transform; skipped");
    return false;
  }
  // The target is placed one unit ahead for now; the loader moves it to the scene's depth once
  // the bounds are known, so that orbiting pivots about something sensible.
  camera->target = camera->eye + glm::normalize(forward);
  camera->up = glm::normalize(up);
  return true;
}

bool read_node_light(const GltfReader& reader, const tinygltf::Node& node,
                     const std::string& node_name, const glm::mat4& world, Light* light) {
  auto ext = node.extensions.find("KHR_lights_punctual");
  if (ext == node.extensions.end() || !ext->second.IsObject() || !ext->second.Has("light")) {
    return false;
  }
  const tinygltf::Value& index_value = ext->second.Get("light");
  // Range-checked as a double first: casting 1e300 to int is undefined.
  const double raw = index_value.IsNumber() ? index_value.GetNumberAsDouble() : -1.0;
  const int index = raw >= 0.0 && raw < 1e9 ? static_cast<int>(raw) : -1;
  const auto& lights = reader.model.lights;
  if (index < 0 || static_cast<std::size_t>(index) >= lights.size()) {
    std::ostringstream given;  // what the file says, not the clamped index
    given << raw;
    reader.fail("node '" + node_name + "': light " + given.str() + " out of range");
  }
  const tinygltf::Light& g = lights[index];
  light->name = !g.name.empty() ? g.name : node_name;
  if (g.type == "point")
    light->type = Light::Type::point;
  else if (g.type == "spot")
    light->type = Light::Type::spot;
  else if (g.type == "directional")
    light->type = Light::Type::directional;
  else {
    reader.warn("light '" + light->name + "': unknown type '" + g.type + "'; skipped");
    return false;
  }
  light->color = rgb_of(g.color, glm::vec3(1.0f));
  light->intensity = static_cast<float>(g.intensity);
  light->range = static_cast<float>(g.range);
  light->inner_cone = static_cast<float>(g.spot.innerConeAngle);
  light->outer_cone = static_cast<float>(g.spot.outerConeAngle);
  if (!all_finite(light->color) || !std::isfinite(light->intensity)) {
    reader.fail("light '" + light->name + "': colour and intensity must be finite");
  }
  // Like negative emission: clamped with a warning, so an exporter's sign slip costs a light,
  // not the whole file.
  if (light->intensity < 0.0f || glm::any(glm::lessThan(light->color, glm::vec3(0.0f)))) {
    reader.warn("light '" + light->name + "': negative colour or intensity clamped to 0");
    light->intensity = std::max(light->intensity, 0.0f);
    light->color = glm::max(light->color, glm::vec3(0.0f));
  }
  light->position = glm::vec3(world[3]);
  const glm::vec3 direction = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
  if (!all_finite(light->position) || !all_finite(direction) || glm::length(direction) < 1e-12f) {
    reader.warn("light '" + light->name + "': degenerate node transform; skipped");
    return false;
  }
  light->direction = glm::normalize(direction);
  return true;
}

}  // namespace radlab
