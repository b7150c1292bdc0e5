#pragma once

#include <chrono>

#include "app/cli_options.h"
#include "core/image.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace radlab {

// `render --mode raytrace` (Whitted, with the diffuse term --diffuse asks for: the radiosity
// solution's field, a final gather over it, or direct light and an ambient term) or
// `--mode pathtrace`: the passes averaged until options' spp, or under --time-limit until the
// time counted from `started` is up (the first pass always runs). Logs the passes and rays.
Image render_traced(const Scene& scene, const Camera& camera, const RenderOptions& options,
                    std::chrono::steady_clock::time_point started);

}  // namespace radlab
