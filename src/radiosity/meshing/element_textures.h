#pragma once

#include <cstddef>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/scene.h"

namespace radlab {

// Textured surfaces in radiosity: each element's ρ and E are its surface's factors times the
// mean of the baseColorTexture (emissiveTexture) over the element, area-weighted in linear RGB,
// so that colour bleeding follows the texture. The mean is taken on a grid of samples over each
// of the element's polygons, two a texel along its longest edge (a midpoint rule, exact for a
// texture whose texels the element covers in whole pairs), up to 32 × 32 a polygon.
// Fills mesh->element_albedo_scale and element_emission_scale; leaves both empty when no
// surface's material has a texture.
void apply_element_textures(const Scene& scene, RadiosityMesh* mesh);

// Where a point of the mesh lies on the model: the scene surface's triangle of face `source`
// nearest to it and the point's barycentric coordinates (b1, b2) there, clamped into it.
struct SourcePoint {
  std::size_t triangle = 0;
  glm::vec2 bary{0.0f};
};
SourcePoint locate_on_source(const Surface& surface, SourceFace source, glm::vec3 p);

}  // namespace radlab
