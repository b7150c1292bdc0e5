#pragma once

#include <string>
#include <vector>

#include "scene/load_limits.h"
#include "scene/scene.h"

namespace radlab {

// Loads a scene file in any format radlab reads, by its extension: .obj (with its .mtl
// libraries) through load_obj, anything else through load_gltf (.gltf and .glb, told apart by
// their content). Throws Error naming the file; appends tolerated oddities to warnings.
Scene load_scene(const std::string& path, std::vector<std::string>* warnings,
                 const LoadLimits& limits = {});

// True when load_scene reads `path` as Wavefront OBJ (its extension is .obj, in any case).
bool is_obj_path(const std::string& path);

}  // namespace radlab
