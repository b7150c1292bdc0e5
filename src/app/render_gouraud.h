#pragma once

#include <chrono>

#include <glm/mat4x4.hpp>

#include "app/cli_options.h"
#include "scene/camera.h"
#include "scene/scene.h"

namespace radlab {

class HeadlessRendererPreload;

// The frame's view-projection, as the renderer draws it.
glm::mat4 frame_view_projection(const Scene& scene, const Camera& camera,
                                const RenderOptions& options);

// Whether the radiosity view's frame is drawn by camera rays (render_gouraud_frame) rather than
// GL: where --frame-renderer says so, and under --time-limit (its own choice of the quality)
// wherever the rays draw the scene, which is all but a textured one. No GL context is made
// then: its making (Mesa's and LLVM's libraries opened, every pass's shaders compiled) takes
// 70-110 ms of one of these 2 cores, beside the solve and the gather that want both, and its
// teardown another few ms at the exit. `scene` null: before the load, what the options ask.
bool frame_by_rays(const RenderOptions& options, RenderMode mode, const Scene* scene);

// `render --mode radiosity` (the solve, the vertex gather and the per-pixel lights where asked
// or chosen, the Gouraud frame by GL or by camera rays) or `--mode albedo`, written to the
// output and compared where --compare asks; under --time-limit each stage takes what the ones
// before it left (app/pipeline/time_budget.h) and the stages' times are logged for the bench.
// drawn_estimate: drawn_triangles_estimate for options' meshing where already known, else < 0.
// gl_preload: the renderer, being made on another thread (or none). Returns the exit status.
int render_gouraud(const Scene& scene, const Camera& camera, const RenderOptions& options,
                   std::chrono::steady_clock::time_point started, double drawn_estimate,
                   HeadlessRendererPreload* gl_preload);

}  // namespace radlab
