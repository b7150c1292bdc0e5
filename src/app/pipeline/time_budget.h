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
// From the front (display-referred error against Mitsuba's reference), every row final
// gathering at the vertices over a ray-cast Southwell solve (see time_budget.cpp's table):
//   0.15 s ~ 7 %, 0.27 s ~ 4.5 %, 0.6 s ~ 3.2 %, 1.1 s ~ 2.6 %, 1.8 s ~ 2.4 %, 3.1 s ~ 2.0 %,
//   5.3 s ~ 1.9 %.
// Traced modes give the solve a third of S (raytrace's diffuse field) and the passes the rest.
// choose_diffuse (no --diffuse given): raytrace's diffuse term too (--diffuse gather from 3 s).
std::string choose_for_time_limit(const Scene& scene, RenderMode mode, double seconds,
                                  RadiosityOptions* radiosity, TraceParams* trace,
                                  bool choose_diffuse = false);

// The Gouraud view's samples a pixel along each axis under `render --time-limit`: as the
// references are antialiased (16 × 16, as large as GL allows) where a tenth of S pays for it.
int supersample_for_time_limit(const Scene& scene, double seconds, int width, int height);

// About what drawing the Gouraud view at ss × ss samples a pixel takes (a headless context, the
// mesh, the samples, the box filter, the file), on llvmpipe on these 2 cores, a little loaded.
double predicted_render_seconds(const Scene& scene, int ss, int width, int height);

// The most samples a pixel (up to `at_most` along each axis) whose render fits in `seconds`.
int supersample_within(const Scene& scene, double seconds, int width, int height, int at_most);

// What a vertex gather costs before and after its rays (the ray scene's BVH, the points, the
// noise filter), which no cut in rays saves: below this budget render skips the gather.
double gather_overhead_seconds(const Scene& scene, std::size_t vertices);

// What `render --time-limit S` keeps back for writing the file and the process's exit.
double exit_margin_seconds(double seconds);

// `render --time-limit S`, the Gouraud view, once the solve has stopped `elapsed` seconds in:
// what the vertex gather may take, leaving the render at ss × ss its time and a margin for the
// file and the exit (≤ 0: no time for a gather).
double gather_budget_for_time_limit(const Scene& scene, double seconds, double elapsed, int ss,
                                    int width, int height);

}  // namespace radlab
