#pragma once

#include "radiosity/meshing/radiosity_mesh.h"
#include "scene/display_mesh.h"
#include "scene/scene.h"

namespace radlab {

// Shading normals from the model: to a display mesh radiosity_display_mesh made of `mesh`, gives
// each vertex the model's own normal there, interpolated on the model triangle it was cut from
// (area-weighted over the polygons around it), instead of the mesh's flat facet normals. On a
// smooth model a vertex inside a large triangle so gets the normal the model's author meant;
// where the model has hard edges the mesh's one vertex gets the mean of both sides. A vertex
// whose model normal faces away from its polygons (a file's bad normals) keeps the facet normal.
// What the exported glTF carries (solve --export); the Gouraud views shade without normals.
void add_model_normals(const Scene& scene, const RadiosityMesh& mesh, DisplayMesh* display);

}  // namespace radlab
