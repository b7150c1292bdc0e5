#pragma once

#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/display_mesh.h"
#include "scene/scene.h"

namespace radlab {

// Textures on the radiosity view: to a display mesh radiosity_display_mesh made of `mesh`,
// adds the textured surfaces' texture coordinates at its vertices (found on the model's
// triangles each vertex was cut from), their elements' mean ρ̄ and E per vertex, and their
// triangle ranges, so that the renderer shows the irradiance B/ρ̄ times the texture's albedo at
// each pixel (DisplayMesh). Nothing changes where no surface is textured. At a texture seam
// the vertices on it are shared by the model's two sides, and one side's coordinates win.
void add_display_textures(const Scene& scene, const RadiosityMesh& mesh, DisplayMesh* display);

}  // namespace radlab
