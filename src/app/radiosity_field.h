#pragma once

#include <vector>

#include <glm/vec3.hpp>

#include "radiosity/radiosity_mesh.h"
#include "raytrace/diffuse_field.h"

namespace radlab {

// A radiosity solution as the ray tracer's diffuse field: per-vertex radiance (exitance / π)
// over the radiosity mesh, each triangle tagged with its scene surface. Pass the whole shown
// radiosity for --diffuse gouraud, or its indirect part (indirect_radiosity) for the two-pass
// split, where the tracer adds the direct part itself.
DiffuseField radiosity_field(const RadiosityMesh& mesh,
                             const std::vector<glm::dvec3>& element_radiosity);

}  // namespace radlab
