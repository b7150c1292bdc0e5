#pragma once

#include <string>

#include "app/cli_options.h"
#include "scene/scene.h"

namespace radlab {

// Loads a scene for a command, printing each tolerated oddity as
// "warning: FILE: what" on stderr. Throws Error on a bad file, or one of over `max_triangles`.
Scene load_scene_for_command(const std::string& path,
                             std::size_t max_triangles = GltfLoadLimits{}.max_triangles);

// The camera the options ask for. Throws Error(scene file) for an unknown camera name.
Camera choose_camera(const Scene& scene, const CameraOptions& options);

}  // namespace radlab
