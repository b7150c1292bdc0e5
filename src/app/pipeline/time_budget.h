#pragma once

#include <array>
#include <string>

#include "app/cli_options.h"
#include "app/pipeline/stage_costs.h"
#include "raytrace/tracers/gouraud_frame.h"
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
// choose_diffuse (no --diffuse given): raytrace's diffuse term too (--diffuse gather from 3 s,
// and on a model at every S); choose_gather_rays (no --gather-rays given): that gather's rays a
// sample too (kModelGatherRays on a model, else one). choose_overshooting (no --overshooting
// given): the Gouraud view's solve overshoots on the default patches' rows to 5 %.
std::string choose_for_time_limit(const Scene& scene, RenderMode mode, double seconds,
                                  RadiosityOptions* radiosity, TraceParams* trace,
                                  bool choose_diffuse = false, bool choose_gather_rays = false,
                                  bool choose_overshooting = false);

// The final gather's rays a camera sample in a model's traced view under --time-limit: its noise
// is most of the view's error, and four rays a sample cost half its samples (`--mode raytrace
// --time-limit S --gather-rays 1 / 4`, 128², one run each, S = 1.5 and 3: the teapot box 1.78 /
// 1.55, 1.18 / 1.11 %; the sphere box 1.70 / 1.60, 1.47 / 1.28 %; the occluded box 8.65 / 8.06,
// 5.35 / 4.96 %; the furnished room 4.11 / 3.93, 2.76 / 2.52 %; nine rays were worse again).
// The Cornell box, whose light's edge in view wants the camera's samples, keeps one (S = 8:
// 1.34 / 1.74 %, S = 16: 0.95 / 1.00 %).
constexpr int kModelGatherRays = 4;

// A scene of more triangles than this is a model (tessellated curved objects, a furnished
// room), whose radiosity mesh is coarse beside its geometry; fewer are a few large polygons
// (the Cornell box's 32), which the mesh follows.
constexpr std::size_t kFewPolygonsTriangles = 1000;
bool is_model(const Scene& scene);

// The view `render --time-limit S` draws where neither --mode nor an option only one view reads
// was given: the ray-traced two-pass view (direct light by shadow rays a pixel, the radiosity
// solution's indirect light; a final gather a sample from 3 s, on a model at every S) from
// kTracedViewFromSeconds (kModelTracedViewFromSeconds on a model), or wherever no emitter shows
// on the image (emitter_in_view); else the Gouraud view. Measured in time_budget.cpp.
constexpr double kTracedViewFromSeconds = 8.0;
constexpr double kModelTracedViewFromSeconds = 1.2;
RenderMode view_for_time_limit(bool emitter_in_view, double seconds, bool model = false);

// What meshing the scene for radiosity takes at the coarsest setting the chooser has (its first
// row's coarse patches, one element each), and whether that fits `render --time-limit S` at
// all: within a third of S, what a traced view gives its solve. Where it does not (a model of a
// million small triangles, each its own patch), no radiosity view or diffuse field can keep S:
// `render` draws the path tracer's view instead, and `--mode raytrace` direct light with an
// ambient term (choose_for_time_limit).
double predicted_coarsest_mesh_seconds(const Scene& scene);
bool radiosity_fits_time_limit(const Scene& scene, double seconds);

}  // namespace radlab
