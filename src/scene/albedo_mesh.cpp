#include "scene/albedo_mesh.h"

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
    for (const glm::uvec3& t : surface.triangles) mesh.triangles.push_back(t + base);
  }
  return mesh;
}

}  // namespace radlab
