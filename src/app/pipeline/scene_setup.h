#pragma once

#include <string>

#include "app/cli_options.h"
#include "app/sky_options.h"
#include "scene/scene.h"

namespace radlab {

// Loads a scene for a command, printing each tolerated oddity as
// "warning: FILE: what" on stderr. Throws Error on a bad file, or one of over `max_triangles`.
Scene load_scene_for_command(const std::string& path,
                             std::size_t max_triangles = GltfLoadLimits{}.max_triangles);

// Sets the scene's sky as the options give it (resolve_sky), and prints the note of a sky
// turned on for an unlit scene as "note: FILE: ..." on stdout (unless `quiet`). Returns the
// note, or empty.
std::string apply_sky_options(Scene* scene, const SkyOptions& options, bool quiet = false);

// The camera the options ask for. Throws Error(scene file) for an unknown camera name.
Camera choose_camera(const Scene& scene, const CameraOptions& options);

}  // namespace radlab
