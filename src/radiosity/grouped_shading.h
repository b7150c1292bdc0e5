#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"

namespace radlab {

// Gouraud values at the model's own vertices where small triangles were grouped into
// elements. Averaging the elements around a vertex gives every vertex inside a grouped element
// that element's value, so a tessellated sphere would show flat plateaus with ramps between.
// Instead, each vertex touched by a grouped element blends the nearby uncovered elements of
// its surface by a smooth kernel of the distance to their centres (radius 2 √A, facing
// alike), which is continuous across element borders and equals the plain average where
// elements are small. Overwrites those vertices of `vertex_values`.
void smooth_grouped_vertices(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_values,
                             std::vector<glm::vec3>* vertex_values);

}  // namespace radlab
