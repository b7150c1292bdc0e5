#include "scene/albedo_mesh.h"

#include <algorithm>

namespace radlab {

DisplayMesh albedo_mesh(const Scene& scene) {
  DisplayMesh mesh;
  for (const Surface& surface : scene.surfaces) {
    const Material& material = scene.materials[surface.material];
    const glm::vec3 albedo = total_albedo(material);
    const auto base = static_cast<unsigned>(mesh.positions.size());
    mesh.positions.insert(mesh.positions.end(), surface.positions.begin(), surface.positions.end());
    mesh.normals.insert(mesh.normals.end(), surface.normals.begin(), surface.normals.end());
    mesh.colors.insert(mesh.colors.end(), surface.positions.size(), albedo);
    mesh.emission.insert(mesh.emission.end(), surface.positions.size(), material.emission);
    const std::size_t first = mesh.triangles.size();
    for (const glm::uvec3& t : surface.triangles) mesh.triangles.push_back(t + base);
    if (!material.textured()) continue;
    // The vertices' own coordinates; colour and ρ̄ 1, so that the picture is the albedo at the
    // pixel (base colour × texture, as total_albedo) under the headlight.
    if (mesh.texcoords[0].empty()) {
      for (auto& uv : mesh.texcoords) uv.assign(base, glm::vec2(0.0f));
      mesh.albedo_mean.assign(base, glm::vec3(1.0f));
      mesh.emission_mean.assign(base, glm::vec3(0.0f));
    }
    for (int set = 0; set < 2; ++set) {
      const auto& uv = surface.texcoords[set];
      if (uv.size() == surface.positions.size())
        mesh.texcoords[set].insert(mesh.texcoords[set].end(), uv.begin(), uv.end());
      else
        mesh.texcoords[set].insert(mesh.texcoords[set].end(), surface.positions.size(),
                                   glm::vec2(0.0f));
    }
    std::fill(mesh.colors.begin() + base, mesh.colors.end(), glm::vec3(1.0f));
    mesh.albedo_mean.insert(mesh.albedo_mean.end(), surface.positions.size(), glm::vec3(1.0f));
    mesh.emission_mean.insert(mesh.emission_mean.end(), surface.positions.size(), glm::vec3(0.0f));
    mesh.materials.push_back(
        {material.base_color_texture, material.emissive_texture, albedo, material.emission});
    mesh.textured_ranges.push_back(
        {first, surface.triangles.size(), static_cast<int>(mesh.materials.size()) - 1});
    mesh.textures = &scene.textures;
  }
  // Vertices after the last textured surface.
  if (!mesh.texcoords[0].empty()) {
    for (auto& uv : mesh.texcoords) uv.resize(mesh.positions.size(), glm::vec2(0.0f));
    mesh.albedo_mean.resize(mesh.positions.size(), glm::vec3(1.0f));
    mesh.emission_mean.resize(mesh.positions.size(), glm::vec3(0.0f));
  }
  return mesh;
}

}  // namespace radlab
