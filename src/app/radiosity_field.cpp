#include "app/radiosity_field.h"

#include "radiosity/radiosity_result.h"

namespace radlab {

DiffuseField radiosity_field(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_radiosity) {
  DiffuseField field;
  field.positions = mesh.positions;
  field.vertex_radiance = vertex_radiance(mesh, element_radiosity);
  for (const Element& e : mesh.elements) {
    element_triangles(e, &field.triangles);
    field.triangle_surface.resize(field.triangles.size(), e.surface);
  }
  return field;
}

}  // namespace radlab
