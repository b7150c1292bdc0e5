#pragma once

#include <array>
#include <cstddef>

#include "radiosity/meshing/radiosity_mesh.h"
#include "raytrace/tracers/gouraud_frame.h"
#include "scene/scene.h"

// What each stage of `render` costs on these 2 cores, and what fits in what is left of
// `--time-limit S`: the cost models that the chooser (time_budget.h) and render's stages plan
// with, apart from the rows they choose between.

namespace radlab {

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
// The coefficients the chooser uses (GL's fitted on the bench; see stage_costs.cpp).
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
