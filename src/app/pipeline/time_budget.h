#pragma once

#include <array>
#include <string>

#include "app/cli_options.h"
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

// The Gouraud view's samples a pixel along each axis under `render --time-limit`: as the
// references are antialiased (16 × 16, as large as GL allows) where a tenth of S pays for it.
// drawn_triangles: the display mesh's (drawn_triangles_estimate before the solve).
int supersample_for_time_limit(double drawn_triangles, double seconds, int width, int height,
                               FrameRenderer renderer = FrameRenderer::opengl);

// The triangles the Gouraud view will draw for the scene meshed so: its elements' (two a quad).
// The render's cost follows these, not the scene's triangles: the Cornell box's 32 become 2 000
// to 8 000 elements' triangles, the teapot box's 6 332 become 21 000.
double drawn_triangles_estimate(const Scene& scene, const MeshingParams& meshing);

// The Gouraud render's cost model, linear in its coefficients so that `radlab bench` can fit them
// to what its `render --time-limit` runs measured (bench/bench_cost_model.cpp):
//   seconds = c0 + c1·T + c2·(D − 1)·T + c3·N + c4·N·T + c5·D
// T triangles drawn (the display mesh's), D draws of the scene (16 for the shifted grids of ss a
// multiple of 4, else 1), N samples (pixels × ss²). c0 is the headless context, the shaders'
// compilation and reading the frame back; c1 the mesh's upload and first draw; c2 each further
// draw's triangles; c3 and c4 the samples, dearer with depth complexity; c5 what each draw costs
// whatever it draws (its clears, its box filter, llvmpipe's start and finish of a frame). The
// emitters' edges drawn again (Renderer::refine, edge_ss × edge_ss samples on edge_pixels pixels)
// add their draws and samples to D − 1, D and N.
constexpr int kRenderCostTerms = 6;
using RenderCostTerms = std::array<double, kRenderCostTerms>;
//
// The camera rays' frame (FrameRenderer::embree, render_gouraud_frame) has the same terms with
// no draws (the c2 and c5 terms 0) and its edges' samples counted in full: c0 the device and
// the BVH's start, c1 the BVH a triangle, c3 a sample's ray.
RenderCostTerms render_cost_terms(double triangles, int ss, int width, int height, int edge_ss = 0,
                                  long long edge_pixels = 0,
                                  FrameRenderer renderer = FrameRenderer::opengl);
// The coefficients the chooser uses (GL's fitted on the bench; see time_budget.cpp).
const RenderCostTerms& render_cost_coefficients(FrameRenderer renderer = FrameRenderer::opengl);

// About what drawing the Gouraud view (drawn_triangles triangles) at ss × ss samples a pixel
// takes (a headless context, the mesh, the samples, the box filter), on llvmpipe on these 2
// cores, a little loaded: the model above with render_cost_coefficients().
double predicted_render_seconds(double drawn_triangles, int ss, int width, int height,
                                FrameRenderer renderer = FrameRenderer::opengl);

// The same for what `render` does before the solve (the file's load, meshing, the ray queries'
// BVH): seconds = c0 + c1·T.
using SetupCostTerms = std::array<double, 2>;
const SetupCostTerms& setup_cost_coefficients();
double predicted_setup_seconds(const Scene& scene);

// What drawing `pixels` pixels again at ss × ss samples takes (Renderer::refine: the emitters'
// edges): what they add to the render's model.
double predicted_refine_seconds(double drawn_triangles, int ss, long long pixels,
                                FrameRenderer renderer = FrameRenderer::opengl);

// The samples a pixel along each axis for the emitters' rectangles (`pixels` in all) that fit
// in `seconds` and are more than the frame's `frame_ss`: 32 or 16, else 0 (none).
int light_edge_supersample_within(double drawn_triangles, double seconds, long long pixels,
                                  int frame_ss, FrameRenderer renderer = FrameRenderer::opengl);
// The most samples a pixel (up to `at_most` along each axis) whose render fits in `seconds`.
int supersample_within(double drawn_triangles, double seconds, int width, int height, int at_most,
                       FrameRenderer renderer = FrameRenderer::opengl);

// The most of what is left that the emitters' edges may take under `render --time-limit`.
constexpr double kEdgeShareOfWhatIsLeft = 0.25;

// The Gouraud view's samples a pixel and the emitters' edges' under `render --time-limit`, once
// the gather is done and `left` seconds remain for the render: the frame's samples that fit
// (more than `planned` only where three quarters of `left` pay for them), and with
// edge_pixels > 0 the edges' 32 × 32 or 16 × 16 (0: none) within `reserved` (what was kept for
// them before the gather) or a quarter of `left`, the frame taking what they leave.
struct FramePlan {
  int supersample = 1;
  int edge_supersample = 0;
};
FramePlan plan_frame_within(double drawn_triangles, double left, int planned, long long edge_pixels,
                            double reserved, int width, int height,
                            FrameRenderer renderer = FrameRenderer::opengl);

// What a vertex gather costs before and after its rays (the ray scene's BVH, the points, the
// noise filter), which no cut in rays saves: below this budget render skips the gather.
double gather_overhead_seconds(const Scene& scene, std::size_t vertices);

// What `render --time-limit S` keeps back for writing the file and the process's exit.
double exit_margin_seconds(double seconds, FrameRenderer renderer = FrameRenderer::opengl);

// The traced view under --time-limit, after its first pass (`pass_seconds`, with `left_seconds`
// still to go, `gather_rays` a sample): the gather rays a pixel its passes would come to, and
// whether an irradiance cache over the camera's first hits pays (app/render_traced.cpp): where
// they would be few, each sample's own leave grain on every flat wall that a record's 256 rays
// interpolated do not. The furnished room, `render --time-limit S` at 128², per-sample gathers /
// the cache (256 rays a record, 4 camera rays a pixel a pass): S = 0.25 9.7 / 5.9 %, S = 0.5
// 4.6 / 3.3 %, S = 1 3.4 / 2.8 %, S = 2 (about 160 gather rays a pixel) 1.9 / 2.0 %; on the
// teapot box at S = 1.5, whose passes read the gathered vertices and leave 1 400 rays a pixel,
// the cache's interpolation only cost accuracy (1.3 -> 2.0 %).
double predicted_gather_rays_a_pixel(double pass_seconds, double left_seconds, int gather_rays);
bool irradiance_cache_pays(double pass_seconds, double left_seconds, int gather_rays);
constexpr double kCacheBelowGatherRays = 128.0;
constexpr int kCacheRecordRays = 256;
constexpr int kCachedVisibilitySamples = 4;
// The share of the time left after the first pass that the cache may take.
constexpr double kCacheTimeShare = 0.3;

// `render --time-limit S`, the Gouraud view, once the solve has stopped `elapsed` seconds in:
// what the vertex gather may take, leaving the render at ss × ss its time and a margin for the
// file and the exit (≤ 0: no time for a gather).
double gather_budget_for_time_limit(double drawn_triangles, double seconds, double elapsed, int ss,
                                    int width, int height,
                                    FrameRenderer renderer = FrameRenderer::opengl);

// What the work after the Gouraud view's gather could use beyond what
// gather_budget_for_time_limit kept for it (the frame at `planned` samples a pixel, `reserved`
// for the emitters' edges): the frame's samples up to 16 × 16 and the edges' up to 32 × 32,
// the per-pixel lights' pass, and the area lights' shadows per pixel at 64 samples (at most
// the share of S that they may take). The gather's rays take the rest of what they leave
// (VertexGatherParams::after_most_seconds): with half of it kept back, the Cornell box at
// S = 1 ended at 0.7 s, its frame at 12 × 12.
double after_gather_most_seconds(const Scene& scene, double drawn_triangles, int planned,
                                 long long edge_pixels, double reserved, double seconds, int width,
                                 int height, FrameRenderer renderer = FrameRenderer::opengl);

}  // namespace radlab
