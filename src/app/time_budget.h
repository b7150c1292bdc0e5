#pragma once

#include <string>

#include "app/cli_options.h"
#include "scene/scene.h"

namespace radlab {

// `render --time-limit S` with the quality options left alone: the configuration that the
// bench's Pareto front (`radlab bench`, on these 2 cores, the Cornell box at 128²) puts at that
// budget, scaled to the scene by its default patch size. The solve still stops at S whatever
// happens; this only chooses what to spend S on. Returns what was chosen, for the log.
//
// From the front (display-referred error against Mitsuba's reference):
//   under 1 s   coarse patches (2 × the default), ray-cast, to 1 %     ~ 20 %
//   1 to 8 s    default patches, ray-cast, to 0.3 %                   ~ 10 %
//   8 s and up  default patches, adaptive meshing, ray-cast            ~ 7.5 %
// Traced modes give the solve a third of S (raytrace's diffuse field) and the passes the rest.
std::string choose_for_time_limit(const Scene& scene, RenderMode mode, double seconds,
                                  RadiosityOptions* radiosity, TraceParams* trace);

}  // namespace radlab
