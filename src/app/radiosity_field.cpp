#include "app/radiosity_field.h"

#include <numbers>

#include "radiosity/radiosity_result.h"

namespace radlab {

DiffuseField radiosity_field(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_radiosity) {
  DiffuseField field;
  field.positions = mesh.positions;
  field.vertex_radiance = vertex_radiosity(mesh, element_radiosity);
  for (glm::vec3& l : field.vertex_radiance) l /= std::numbers::pi_v<float>;
  for (const Element& e : mesh.elements) {
    field.triangles.emplace_back(e.vertices[0], e.vertices[1], e.vertices[2]);
    field.triangle_surface.push_back(e.surface);
    if (e.vertex_count == 4) {
      field.triangles.emplace_back(e.vertices[0], e.vertices[2], e.vertices[3]);
      field.triangle_surface.push_back(e.surface);
    }
  }
  return field;
}

}  // namespace radlab
