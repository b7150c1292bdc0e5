#pragma once

#include "scene/display_mesh.h"
#include "scene/scene.h"

namespace radlab {

// The albedo view: each vertex coloured by its material's base colour (total_albedo)
// and emitted radiance. Drawn with a headlight, it shows the scene's shape
// and materials before any light transport is computed.
DisplayMesh albedo_mesh(const Scene& scene);

}  // namespace radlab
