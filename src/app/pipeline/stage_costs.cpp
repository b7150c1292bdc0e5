#include "app/pipeline/stage_costs.h"

#include <algorithm>
#include <cmath>

#include "app/pipeline/pixel_light_choice.h"
#include "gl/pixel_lights.h"

namespace radlab {

namespace {

// The scene's draws at ss × ss samples: 16 shifted grids for a multiple of 4 (gl/renderer.cpp).
double scene_draws(int ss) { return ss >= 4 && ss % 4 == 0 ? 16.0 : 1.0; }

}  // namespace

RenderCostTerms render_cost_terms(double triangles, int ss, int width, int height, int edge_ss,
                                  long long edge_pixels, FrameRenderer renderer) {
  const bool edges = edge_ss > 0 && edge_pixels > 0;
  if (renderer == FrameRenderer::embree) {
    // Every sample one camera ray, the edges' as the frame's; one pass.
    const double samples = static_cast<double>(width) * height * ss * ss +
                           (edges ? static_cast<double>(edge_pixels) * edge_ss * edge_ss : 0.0);
    return {1.0, triangles, 0.0, samples, samples * triangles, 0.0};
  }
  // The edges' draws and samples count a third of the frame's: their windows are small, so
  // most triangles are clipped before they are set up, and the targets are a few tiles (the
  // Cornell box, the teapot box at 2 000–21 000 triangles drawn: 13–27 ms measured for 32 × 32
  // samples, 0.33–0.34 of what the frame's terms said).
  constexpr double kEdgeShare = 0.34;
  const double edge_draws = edges ? kEdgeShare * scene_draws(edge_ss) : 0.0;
  const double samples =
      static_cast<double>(width) * height * ss * ss +
      (edges ? kEdgeShare * static_cast<double>(edge_pixels) * edge_ss * edge_ss : 0.0);
  const double draws = scene_draws(ss) + edge_draws;
  return {1.0, triangles, (draws - 1.0) * triangles, samples, samples * triangles, draws};
}

const RenderCostTerms& render_cost_coefficients(FrameRenderer renderer) {
  if (renderer == FrameRenderer::embree) {
    // Measured (render --mode radiosity --frame-renderer embree --supersample N at 128², the
    // frame alone, quiet), since the rays went in packets of 16: a sample's ray 25 ns on the
    // Cornell and the teapot box (4 600 and 7 800 triangles drawn), 27 ns on the furnished room
    // (41 000), 40 ns on the 100 000-triangle object grid; the device and the BVH 6 ms, 15 ms
    // and 22 ms. Priced here at 30 ns and 0.15 ps a sample and triangle drawn (within 1.1× of
    // the slowest, 1.3× of the fastest at 16 × 16) and 0.3 µs a triangle: the 60 ns before,
    // measured one pixel's samples a packet, left a third of S unspent.
    static constexpr RenderCostTerms kRays = {0.0015, 3e-7, 0.0, 3e-8, 1.5e-13, 0.0};
    return kRays;
  }
  // Fitted as `radlab bench`'s cost-model section fits them (least squares on the relative
  // error, non-negative) to 60 quiet `render --time-limit` runs of the five referenced scenes at
  // 128², S = 0.25 … 16, on these 2 cores, all Gouraud renders then (the view is chosen now:
  // `--mode radiosity` repeats them): within 1.5× of every run (the earlier five terms, on
  // the scene's triangles and without the edges, were off by up to 3.4×). c5: 0.7 ms a draw
  // whatever it draws; c2: 0.17 µs a triangle each further draw (the teapot box's 21 000
  // triangles drawn 16 times at 4 × 4 samples: 60 ms). c0 was 30 ms then, for the context
  // and the shaders' compilation: both are made beside the solve now (HeadlessRendererPreload),
  // and 10 ms is left for the upload, the read-back and the file. On 35 runs since (the same
  // scenes and S, --mode radiosity) the fit gives 0 for it and is within 1.85× of every run;
  // these coefficients over-predict the small renders by up to 2.1× and under-predict none by
  // more than 1.41× (the Cornell box's 12 × 12 at S = 1, whose passes the deadline may cut).
  static constexpr RenderCostTerms kCoefficients = {0.010, 3.45e-7, 1.73e-7, 7.11e-8, 0.0, 7e-4};
  return kCoefficients;
}

double drawn_triangles_estimate(const Scene& scene, const MeshingParams& meshing) {
  return 2.0 * estimate_element_count(scene, meshing);
}

double predicted_render_seconds(double drawn_triangles, int ss, int width, int height,
                                FrameRenderer renderer) {
  const RenderCostTerms terms =
      render_cost_terms(drawn_triangles, ss, width, height, 0, 0, renderer);
  const RenderCostTerms& c = render_cost_coefficients(renderer);
  double seconds = 0.0;
  for (int i = 0; i < kRenderCostTerms; ++i) seconds += c[i] * terms[i];
  return seconds;
}

double predicted_refine_seconds(double drawn_triangles, int ss, long long pixels,
                                FrameRenderer renderer) {
  // The render's model with and without the edges, at one sample a pixel on one pixel: the
  // difference is theirs alone.
  const RenderCostTerms with = render_cost_terms(drawn_triangles, 1, 1, 1, ss, pixels, renderer);
  const RenderCostTerms without = render_cost_terms(drawn_triangles, 1, 1, 1, 0, 0, renderer);
  const RenderCostTerms& c = render_cost_coefficients(renderer);
  double seconds = 0.0;
  for (int i = 0; i < kRenderCostTerms; ++i) seconds += c[i] * (with[i] - without[i]);
  return seconds;
}

int light_edge_supersample_within(double drawn_triangles, double seconds, long long pixels,
                                  int frame_ss, FrameRenderer renderer) {
  // 32 × 32 samples: 128 distinct rows and columns a pixel, so that the coverage that turns an
  // edge pixel white (4 % on the Cornell box) is resolved; 16 × 16 (64) where that does not fit.
  if (pixels <= 0) return 0;  // nothing to draw again
  for (int ss : {32, 16}) {
    if (ss <= frame_ss) break;
    if (predicted_refine_seconds(drawn_triangles, ss, pixels, renderer) <= seconds) return ss;
  }
  return 0;
}

const SetupCostTerms& setup_cost_coefficients() {
  // Loading, the ray queries' BVH, meshing and drawing grow with the triangles (about 8 µs
  // each here, measured on the furnished room).
  static constexpr SetupCostTerms kCoefficients = {0.05, 8e-6};
  return kCoefficients;
}

double predicted_setup_seconds(const Scene& scene) {
  const SetupCostTerms& c = setup_cost_coefficients();
  return c[0] + c[1] * static_cast<double>(triangle_count(scene));
}

int supersample_within(double drawn_triangles, double seconds, int width, int height, int at_most,
                       FrameRenderer renderer) {
  const int largest = std::max(1, std::min({16, 8192 / std::max(width, height), at_most}));
  // The samples' cost varies with depth complexity the model does not see (the occluded box
  // draws its 8 × 8 samples twice as slowly as the Cornell box), and the render's deadline cuts
  // its passes where they run late: 15 % in hand. Half again as much had been for the earlier
  // model's errors (up to 3.4×); on this one it left the Cornell box at S = 0.5 with 3 × 3
  // samples and 4.6 % where 4 × 4 fitted (3.8 %).
  constexpr double kSafety = 1.15;
  // Above 3, only multiples of 4: the renderer draws those as shifted grids with 4N distinct
  // rows (gl/renderer.cpp), a plain grid's N rows quantise the coverage of a horizontal edge.
  // On the Cornell box's light that made `render --time-limit 1` swing from 2.4 % to 6.2 %
  // between runs as the time left gave 16, 13 or 12 samples.
  auto drawable = [](int n) { return n < 4 || n % 4 == 0; };
  int ss = largest;
  while (ss > 1 && (!drawable(ss) || kSafety * predicted_render_seconds(drawn_triangles, ss, width,
                                                                        height, renderer) >
                                         seconds))
    --ss;
  return ss;
}

int supersample_for_time_limit(double drawn_triangles, double seconds, int width, int height,
                               FrameRenderer renderer) {
  // A tenth of S for the samples, beyond what one sample a pixel takes anyway; what the gather
  // leaves over goes to more (render_command re-picks with supersample_within). A fifth gave
  // the Cornell box 12 × 12 samples at S = 0.5 and 4.0 % instead of 5.3 % (its error at fixed
  // settings: 6.3 % at 4 × 4 samples, 4.1 % at 8 × 8, 2.1 % at 12 × 12, from the light's edge),
  // but took from the furnished room's gather what its samples cost (14.9 -> 19.2 %).
  return supersample_within(
      drawn_triangles,
      predicted_render_seconds(drawn_triangles, 1, width, height, renderer) + 0.1 * seconds, width,
      height, 16, renderer);
}

FramePlan plan_frame_within(double drawn_triangles, double left, int planned, long long edge_pixels,
                            double reserved, int width, int height, FrameRenderer renderer) {
  // More samples only where three quarters of what is left pay for them: a render the
  // deadline cuts short is far worse than a smaller one drawn whole (the Cornell box at
  // S = 2: 16 x 16 samples cut to 8 of their 16 passes, 3.6 %; 12 x 12 drawn whole,
  // 2.6-2.8 %; at fixed settings the two differ by 0.05 %). Half made the low budgets
  // worse (the Cornell box at S = 0.25: 7.5 -> 10.8 %). Fewer only where the gather took
  // the render's time.
  auto samples_within = [&](double seconds) {
    return std::max(
        supersample_within(drawn_triangles, 0.75 * seconds, width, height, 16, renderer),
        supersample_within(drawn_triangles, seconds, width, height, planned, renderer));
  };
  FramePlan plan;
  const int without_edges = samples_within(left);
  plan.supersample = without_edges;
  if (edge_pixels <= 0) return plan;
  // What was kept back for the edges before the gather stays theirs while it is left: they
  // are worth more than the frame's samples, which the gather's overrun cuts first.
  const double for_edges = std::max(kEdgeShareOfWhatIsLeft * left, std::min(left, reserved));
  const int edges =
      light_edge_supersample_within(drawn_triangles, for_edges, edge_pixels, 1, renderer);
  if (edges == 0) return plan;
  const int with_edges = samples_within(
      left - predicted_refine_seconds(drawn_triangles, edges, edge_pixels, renderer));
  // Not at the price of a frame of one sample a pixel that would have had 3 × 3 or more: its
  // aliasing everywhere then costs more than the edges gain (the sphere box at S = 0.25: 3 × 3
  // samples, 4.9 %; 1 × 1 with the edges at 32 × 32, 7.5 %). Otherwise the edges win: a frame
  // of a few rows of samples a pixel can put a light's edge at a third or half coverage, white
  // on display. At fixed settings (3x3 elements, vertex gather 64 rays), 3 × 3 without them
  // against 2 × 2 with them: the Cornell box 38.1 against 5.4 %, the sphere box 3.5 against
  // 4.0 %, the teapot box 5.2 against 5.6 %. And 4 × 4 without them lost to 3 × 3 with them
  // everywhere (the Cornell box at S = 0.25: 10.8 against 6.6 %, the teapot box at S = 1: 6.6
  // against 4.6 %, the sphere box at S = 2: 5.2 against 2.0 %).
  if (without_edges >= 3 && with_edges < 2) return plan;
  // Edges no finer than the frame's own samples draw nothing new.
  if (edges <= with_edges) return plan;
  return {with_edges, edges};
}

double gather_overhead_seconds(const Scene& scene, std::size_t vertices) {
  // The furnished room, 35 700 triangles and 24 000 vertices, with the other core busy: 50 ms
  // for the ray scene and 60 ms for the filter, 20 ms more for the rest.
  return 1.5e-6 * static_cast<double>(triangle_count(scene)) + 3.3e-6 * vertices;
}

// The process's start before the clock (8–10 ms here since OSMesa is opened on demand; 30–40 ms
// when it was linked), the file, the exit's teardown; kept at its old size, as a margin.
// With the frame by camera rays there is no GL context to tear down: the process's start (6-7 ms
// for its 27 libraries; `radlab --help` takes 7 ms) and the exit (3 ms) are 9-10 ms outside the
// clock (render --time-limit 0.15-0.25 on the Cornell box), the file inside it.
double exit_margin_seconds(double seconds, FrameRenderer renderer) {
  if (renderer == FrameRenderer::embree) return 0.015 + 0.03 * seconds;
  return 0.03 + 0.03 * seconds;
}

double predicted_gather_rays_a_pixel(double pass_seconds, double left_seconds, int gather_rays) {
  // Gather rays a sample are a square (WhittedTracer::gathered_radiance), the vertices' a
  // square or a rectangle (gather_grid).
  const double k = std::ceil(std::sqrt(static_cast<double>(std::max(gather_rays, 1))));
  return (1.0 + std::max(0.0, left_seconds) / std::max(pass_seconds, 1e-6)) * k * k;
}

bool irradiance_cache_pays(double pass_seconds, double left_seconds, int gather_rays) {
  // With no time left the first pass is the image: nothing to make a cache for.
  return left_seconds > 0.0 && predicted_gather_rays_a_pixel(pass_seconds, left_seconds,
                                                             gather_rays) < kCacheBelowGatherRays;
}

double gather_budget_for_time_limit(double drawn_triangles, double seconds, double elapsed, int ss,
                                    int width, int height, FrameRenderer renderer) {
  return seconds - elapsed - exit_margin_seconds(seconds, renderer) -
         predicted_render_seconds(drawn_triangles, ss, width, height, renderer);
}

double after_gather_most_seconds(const Scene& scene, double drawn_triangles, int planned,
                                 long long edge_pixels, double reserved, double seconds, int width,
                                 int height, FrameRenderer renderer) {
  constexpr int kMostFrameSamples = 16, kMostEdgeSamples = 32, kShadowSamples = 64;
  const double frame =
      predicted_render_seconds(drawn_triangles, kMostFrameSamples, width, height, renderer) -
      predicted_render_seconds(drawn_triangles, planned, width, height, renderer);
  const double edges = edge_pixels > 0 ? predicted_refine_seconds(drawn_triangles, kMostEdgeSamples,
                                                                  edge_pixels, renderer) -
                                             reserved
                                       : 0.0;
  // The lights as the gather will find them: an emitting surface each, as many as the
  // per-pixel pass takes.
  std::size_t lights = 0;
  for (const Surface& s : scene.surfaces) lights += scene.materials[s.material].emits() ? 1 : 0;
  lights = std::min(lights, PixelLights::kMostLights);
  const long long pixels = static_cast<long long>(width) * height;
  double per_pixel = 0.0;
  if (lights > 0) {
    per_pixel =
        (renderer == FrameRenderer::embree
             ? predicted_ray_light_correction_seconds(pixels, static_cast<int>(lights))
             : predicted_light_correction_seconds(drawn_triangles)) +
        std::min(kLargestPixelShadowsShare * seconds,
                 predicted_pixel_shadow_seconds(static_cast<double>(triangle_count(scene)), pixels,
                                                static_cast<int>(lights), kShadowSamples));
  }
  return std::max(frame, 0.0) + std::max(edges, 0.0) + per_pixel;
}

}  // namespace radlab
