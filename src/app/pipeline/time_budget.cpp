#include "app/pipeline/time_budget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/pipeline/pixel_light_choice.h"
#include "gl/pixel_lights.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "raytrace/vertex_gather.h"

namespace radlab {
namespace {

constexpr double kGatherRaysPerSecond = 4.5e6;
// The first row's patches, this many times the scene's default patch size (kRows below).
constexpr float kCoarsestPatchScale = 2.0f;

double coarsest_element_estimate(const Scene& scene) {
  return estimate_element_count(scene,
                                MeshingParams{kCoarsestPatchScale * default_patch_size(scene), 1});
}

std::size_t emitting_surfaces(const Scene& scene) {
  std::size_t n = 0;
  for (const Surface& s : scene.surfaces)
    n += scene.materials[s.material].emission != glm::vec3(0.0f) ? 1 : 0;
  return n;
}

}  // namespace

bool is_model(const Scene& scene) { return triangle_count(scene) > kFewPolygonsTriangles; }

RenderMode view_for_time_limit(bool emitter_in_view, double seconds, bool model) {
  // `render --time-limit S` at 128², one run each, display relRMSE, Gouraud / ray-traced
  // (--mode raytrace):
  //   S = 4: the Cornell box 1.85 / 2.17 %, the sphere box 1.36 / 1.57 %, the teapot box
  //          1.57 / 1.23 %, the occluded box 5.89 / 4.14 %;
  //   S = 6: the Cornell box 1.70 / 1.98 %, the sphere box 1.29 / 1.37 %;
  //   S = 8: 1.59 / 1.45, 1.58 / 1.18, 1.53 / 1.02, 4.19 / 3.35 %;
  //   S = 16: 1.45 / 0.98, 1.52 / 0.98, 1.48 / 0.88, 3.74 / 2.85 %.
  // The Gouraud view's error stops where its mesh does (the Cornell box's solve converges
  // in 4–6 s, whatever S is); the tracer's keeps falling with its samples.
  if (seconds >= kTracedViewFromSeconds) return RenderMode::raytrace;
  // A model traces better from 1.2 s, with a final gather of kModelGatherRays a sample over the
  // gathered vertices (session 16, two runs each, Gouraud / traced: at S = 1.2 the teapot box
  // 2.05-2.06 / 1.69-1.88 %, the sphere box 1.94 / 1.63-1.68 %, the occluded box 7.9 /
  // 8.1-8.2 %; at S = 1 the teapot box 2.10-2.16 / 2.06-2.07 %, the sphere box 2.04 / 1.86 %,
  // the occluded box 7.9 / 8.4-8.7 %; at S = 0.75 the Gouraud view wins on all three: 2.75 /
  // 2.78, 1.91 / 2.85, 9.6 / 16.3 %). Its mesh's elements, each over many small triangles,
  // blur what its light does, and from there its Gouraud rows (6x6 elements) are cut short.
  // With one gather ray a sample the Gouraud view had won to 1.2 s.
  if (model && seconds >= kModelTracedViewFromSeconds) return RenderMode::raytrace;
  // Below that the Gouraud view wins where a light is in the picture: its edge, white on
  // display, is resolved at 16 × 16 samples and, where its rectangles allow
  // (emitter_pixel_rects), 32 × 32 (Renderer::refine), where the tracer has a few samples a
  // pixel (the Cornell box at S = 0.5: 3.8 / 7.4 %). Where none is, the tracer's
  // exact direct light, shadows of small things included, is what a mesh cannot give: the
  // furnished room (its lights over the camera) at S = 0.5, 1, 2, 4: 20.5 / 13.2, 12.7 / 7.8,
  // 9.2 / 6.0, 6.5 / 3.4 %; at 0.25, 39.8 / 29.2 %. A scene lit only by point lights, a sun or
  // the sky has no emitter to show either: traced, its shadows are exact a pixel (not measured
  // against a reference here).
  return emitter_in_view ? RenderMode::radiosity : RenderMode::raytrace;
}

double predicted_coarsest_mesh_seconds(const Scene& scene) {
  // Measured (render --mode radiosity --time-limit 1, the `mesh` stage, with the elements'
  // estimate): an object grid of 1 000 000 triangles, 530 000 elements estimated at the coarse
  // patches, 1.13 s to mesh.
  constexpr double kSecondsAnElement = 2.2e-6;
  return kSecondsAnElement * coarsest_element_estimate(scene);
}

bool radiosity_fits_time_limit(const Scene& scene, double seconds) {
  return predicted_coarsest_mesh_seconds(scene) <= seconds / 3.0;
}

std::string choose_for_time_limit(const Scene& scene, RenderMode mode, double seconds,
                                  RadiosityOptions* radiosity, TraceParams* trace,
                                  bool choose_diffuse, bool choose_gather_rays,
                                  bool choose_overshooting) {
  const bool traced = mode == RenderMode::raytrace || mode == RenderMode::pathtrace;
  // The passes of a traced mode take the time the solve leaves, so as many as fit.
  if (traced) trace->spp = 1 << 20;
  if (mode == RenderMode::pathtrace) return "path tracing until the time is up";
  if (mode == RenderMode::raytrace && choose_diffuse &&
      !radiosity_fits_time_limit(scene, seconds)) {
    // No diffuse field fits: the exact direct light a pixel, the rest as an ambient term.
    trace->diffuse = DiffuseMode::direct;
    radiosity->vertex_gather_rays = 0;
    char why[160];
    std::snprintf(why, sizeof why,
                  "direct light and an ambient term (the radiosity mesh alone would take about "
                  "%.2g s), then tracing until the time is up",
                  predicted_coarsest_mesh_seconds(scene));
    return why;
  }
  const double solve = mode == RenderMode::raytrace ? seconds / 3.0 : seconds;
  const float patch = default_patch_size(scene);
  radiosity->form_factors = FormFactorMethod::raycast;
  // Elements that other geometry cuts split in four before the solve (contact lines): at
  // fixed settings (6x6, 4 shadow rays, vertex gather 256, 16x16 samples) the occluded box
  // 9.26 -> 5.20 %, the furnished room 6.03 -> 5.72 %, the others unchanged, for 2-5 % more
  // time.
  radiosity->split_across_geometry = true;
  radiosity->solver.method = SolverMethod::southwell;
  // From the bench's Pareto front (the Cornell box at 128², against Mitsuba): final gathering
  // at the vertices beats every finer mesh, and it needs only a rough solution underneath to
  // light what its rays land on; past a second, more gather rays and shadow rays a form factor
  // pay (the gather's noise and the one-ray visibility's bias are then what is left).
  struct Row {
    double below;  // solve budget, seconds
    float patch_scale;
    int elements_per_patch, shadow_rays;
    double tolerance;
    int gather_rays, gather_passes;
    const char* what;
  };
  // A second gather pass (its rays read the first's vertex values) pays once the mesh is 6x6:
  // at S = 4 it took every bench scene's error down (the Cornell box 1.99 -> 1.87 %, the
  // sphere box 1.65 -> 1.32 %, the furnished room 7.7 -> 7.0 %). With 4x4 elements at S = 1 it
  // pays too once the gather's pilot gives back the rays an early-converged solve leaves, and
  // the solve stops at 5 % (render --time-limit S, one run each, 1 pass to 2 % -> 2 passes to
  // 5 %): the Cornell box at S = 0.7 and 1, 3.15 -> 2.52 % and 2.99 -> 2.19 %; the teapot box
  // 5.27 -> 5.26 %, 4.65 -> 4.71 %; the sphere box 2.57 -> 3.04 %, 2.25 -> 2.21 %; the occluded
  // box 11.0 -> 10.8 %, 8.2 -> 9.4 %. (Two passes to 2 % were worse on all four.) Before the
  // pilot could raise the rays, half the rays a pass had cost the Cornell box 3.0 -> 4.5 %.
  // The first two rows' rays were 64 and 128 while the render's context and shaders were made
  // after the gather; made beside the solve now, they leave room for twice as many where the
  // scene has few vertices (the Cornell box, render --time-limit S, 3 runs each, median:
  // S = 0.2 7.06 -> 6.93 %, S = 0.25 6.59 -> 6.44 %, S = 0.4 4.69 -> 3.89 %); a model's gather
  // is held to fewer rays by its vertices anyway.
  // The first two rows' second pass came with the per-pixel direct light (the rows below 1.2
  // had kept one pass): render --time-limit S, two runs each, one pass -> two: the Cornell box
  // at S = 0.25 6.8 -> 5.3 %, at 0.5 3.75 -> 3.13 %; the occluded box 31.7 -> 26.6 %, 15.9 ->
  // 14.3 %; the teapot box and the furnished room within their runs' spread; the sphere box
  // keeps one pass (too few rays for two, below).
  // From S = 1.2, 6x6 elements and two passes beat the 4x4 row the Cornell box's front
  // had put there on every model scene (S = 2, two runs each: the teapot box 4.9 -> 1.9 %,
  // the furnished room 11.3 -> 8.5 %, the occluded box 19.8 -> 12.0 %; the Cornell box 2.56 ->
  // 2.44 %).
  static constexpr Row kRows[] = {
      {0.3, kCoarsestPatchScale, 4, 1, 0.05, 128, 2,
       "coarse patches, 4x4 elements, to 5 %, vertex gather 128 rays, 2 passes"},
      {0.6, 1.0f, 3, 1, 0.05, 256, 2, "3x3 elements, to 5 %, vertex gather 256 rays, 2 passes"},
      {1.2, 1.0f, 4, 1, 0.05, 256, 2, "4x4 elements, to 5 %, vertex gather 256 rays, 2 passes"},
      {2.5, 1.0f, 6, 4, 0.01, 512, 2,
       "6x6 elements, 4 shadow rays, to 1 %, vertex gather 512 rays, 2 passes"},
      {4.0, 1.0f, 6, 4, 0.01, 256, 2,
       "6x6 elements, 4 shadow rays, to 1 %, vertex gather 256 rays, 2 passes"},
      {7.0, 1.0f, 6, 4, 0.01, 1024, 2,
       "6x6 elements, 4 shadow rays, to 1 %, vertex gather 1024 rays, 2 passes"},
      {1e300, 1.0f, 8, 4, 0.01, 1024, 2,
       "8x8 elements, 4 shadow rays, to 1 %, vertex gather 1024 rays, 2 passes"},
  };
  const Row* row = &kRows[0];
  while (solve >= row->below) ++row;
  // A scene of a few large polygons (the Cornell box's 32 triangles) converges at 4x4 elements
  // within S = 1.2 … 2.5, where 6x6 is cut short, and its error is then the gather's noise;
  // with curved or furnished models the mesh's resolution of their shadows is worth more.
  // `render --time-limit S` at S = 1.6, one run each (4x4 → the 6x6 row): the Cornell box
  // 2.26 → 2.75 %, the occluded box (2 038 triangles) 7.7 → 8.8 %; but the teapot box
  // (6 332) 5.0 → 1.98 %, the sphere box 2.37 → 1.99 %, the furnished room 11.2 → 9.2 %.
  static constexpr Row kFewPolygons = {
      2.5,  1.0f, 4, 4,
      0.01, 256,  2, "4x4 elements, 4 shadow rays, to 1 %, vertex gather 256 rays, 2 passes"};
  // The rows were measured on the Cornell box. A scene of many small triangles (each its own
  // patch) would make millions of elements on the finer rows: step down while the mesh is
  // large, and give the gather (which runs after the solve, at about 7 M rays a second on 2
  // cores) a third of S: the solve stops at 60 % of it, the render takes the rest.
  constexpr double kMaxElements = 150000;
  auto elements = [&](const Row* r, int k) {
    return estimate_element_count(scene, MeshingParams{r->patch_scale * patch, k});
  };
  while (row > kRows && elements(row, row->elements_per_patch) > kMaxElements) --row;
  if (row == &kRows[3] && triangle_count(scene) <= kFewPolygonsTriangles) row = &kFewPolygons;
  // The traced view reads the solve only where its gathers land, and there a coarse patch's
  // shot spreads its mean over the whole patch, dark parts (the floor under a table) alike: its
  // light goes to what surrounds the dark part (the table's underside, a sofa's base) and not
  // to the ceiling and walls (the furnished room's ceiling 5 % dark, the sofa's base 17 % too
  // bright). Patches of the default size, one element each, cost the same solve and keep it:
  // `render --time-limit 0.5` traced at 256 spp, 3.54 -> 2.06 % (mean ratio 0.974 -> 0.995);
  // one run each under the time limit, S = 0.25 11.9 -> 9.7 %, S = 0.5 5.9 -> 4.75 %; in place
  // of the next row's 3x3 too (with the irradiance cache, three runs each: S = 0.9 3.0-3.5 ->
  // 2.6-2.9 %, S = 1 2.9-3.3 -> 2.6-2.7 %), where no vertex gather fits (below). The
  // Gouraud view shows its elements, and there this row lost (the teapot box at S = 0.5 2.5 ->
  // 4.1 %, the sphere box at S = 0.25 3.7 -> 6.5 %).
  static constexpr Row kTracedCoarsest = {
      0.3,  1.0f, 1, 1,
      0.05, 128,  2, "one element a patch, to 5 %, vertex gather 128 rays, 2 passes"};
  const Row* untraced_row = row;
  if (traced && row <= &kRows[1] && elements(&kTracedCoarsest, 1) <= kMaxElements)
    row = &kTracedCoarsest;

  auto elements_a_patch = [&](const Row* r) {
    int k = r->elements_per_patch;
    while (k > 1 && elements(r, k) > kMaxElements) --k;
    return k;
  };
  // The gather's rays a vertex (4.5 M a second counts a gather ray with what it costs where it
  // lands, on the furnished room; the Cornell box does 7 M), less its own direct light:
  // light_samples shadow rays an area light. On a model with several lights and tens of thousands
  // of vertices that alone took twice the budget (the furnished room: S = 0.5 took 1.16 s): then
  // fewer samples a light, down to one, and where not even 4 gather rays a vertex fit, no gather at
  // all (the elements' Gouraud view).
  const double lights = std::max<double>(1.0, static_cast<double>(emitting_surfaces(scene)) +
                                                  static_cast<double>(scene.lights.size()));
  // A second pass only where each keeps 16 rays a vertex: with fewer, one pass of twice as
  // many does better (render --time-limit S, one run each, one pass -> two at S = 0.2, 0.25,
  // 0.3: the sphere box's 14 rays -> 7, 5.75 -> 15.5 %, the teapot box's 9 a pass, 6.5 -> 8.6 %
  // at 0.25; but the occluded box's 18, 31.7 -> 26.6 %, the Cornell box's 72, 6.28 -> 4.81 %).
  // The traced view keeps the row's passes where each has the 4 rays that make a gather at all
  // (else one: the furnished room at S = 1, whose 5 rays a vertex in one pass would have been
  // none in two, 6.7-7.2 -> 9.0-9.8 %).
  constexpr double kFewestRaysAPass = 16.0, kFewestRaysTraced = 4.0;
  struct GatherPlan {
    int light_samples = 1, passes = 1;
    double per_pass = 0.0;  // rays a vertex and pass
  };
  auto plan_gather = [&](const Row* r, int k) {
    GatherPlan g;
    const double per_vertex = 0.3 * solve * kGatherRaysPerSecond / std::max(1.0, elements(r, k));
    g.light_samples = static_cast<int>(std::clamp(per_vertex / (2.0 * lights), 1.0, 64.0));
    // Each gather ray casts a shadow ray where it lands: two rays a gather ray, in every pass.
    const double affordable = 0.5 * (per_vertex - lights * g.light_samples);
    g.passes = r->gather_passes;
    if (g.passes > 1 && affordable / g.passes < (traced ? kFewestRaysTraced : kFewestRaysAPass))
      g.passes = 1;
    g.per_pass = affordable / g.passes;
    return g;
  };
  // Under kModelTracedViewFromSeconds the traced view has few passes, and they take their
  // gathers from an irradiance cache (app/render_traced.cpp), whose records gather 256 rays
  // each over the solve's field with a shadow ray where each lands: a vertex gather of a few
  // rays a vertex only puts its own noise and bias under them. The furnished room, `render
  // --time-limit S`, two runs each, its 5 rays a vertex in one pass / no vertex gather: S = 0.75
  // 3.47-3.53 / 2.65-3.02 %, S = 1 2.85-2.86 / 2.84-2.89 % (8 rays and more: as before). Later,
  // with the passes' own gathers, the 4-7 rays a vertex still paid (S = 2: 1.8-2.0 % / 2.2-2.3).
  const double fewest_vertex_rays = traced && seconds < kModelTracedViewFromSeconds ? 8.0 : 4.0;
  int k = elements_a_patch(row);
  GatherPlan gather = plan_gather(row, k);
  // The traced coarsest row is for a solve that the passes read directly: where a vertex gather
  // fits on it, its one element a patch is all the gathered field has, and the doorway light of
  // the occluded box (`--mode raytrace --time-limit 0.75`) smeared over it made 24 % where the
  // coarse patches' 4x4 elements make 16 %.
  if (row == &kTracedCoarsest && gather.per_pass >= fewest_vertex_rays) {
    row = untraced_row;
    k = elements_a_patch(row);
    gather = plan_gather(row, k);
  }
  // The Gouraud view's row one coarser where this one's gather is left too few rays a vertex
  // and pass on this scene's mesh: the rows were measured on the Cornell box, whose few
  // vertices always have rays to spare (render --time-limit S, three runs each, the row's 4x4
  // -> the 3x3 row at S = 0.75: the sphere box's 16-20 rays -> 28, 2.83-2.90 -> 1.93-2.19 %;
  // the teapot box 4.11 -> 3.46-4.11 %; at S = 0.5 the teapot box's 3x3 -> the coarse 4x4 row,
  // 4.05-4.13 -> 4.16-4.55 %, the sphere box within its runs' spread).
  // Before the default patches' first row steps to the coarse patches, it gives up its second
  // pass where one pass keeps that many: two passes of 16-24 rays had sent the occluded box at
  // S = 0.4 to the coarse row (14.8 %) past S = 0.35's one pass of 31 (9.4 %); one pass of 39
  // made 9.65 %, and the teapot box at S = 0.5 2.43-2.47 -> 2.48 %. Not on the finer rows,
  // whose step coarser loses only elements (the sphere box at S = 0.75 stays on the 3x3 row,
  // 1.57 %, where the 4x4 row's one pass made 2.10 %).
  constexpr double kFewestRaysGouraud = 24.0;
  if (!traced && row == &kRows[1] && gather.passes > 1 && gather.per_pass < kFewestRaysGouraud &&
      gather.per_pass * gather.passes >= kFewestRaysGouraud) {
    gather.per_pass *= gather.passes;
    gather.passes = 1;
  }
  if (!traced && row > kRows && gather.per_pass < kFewestRaysGouraud) {
    const Row* coarser = row - 1;
    const int kc = elements_a_patch(coarser);
    const GatherPlan g = plan_gather(coarser, kc);
    if (g.per_pass > gather.per_pass) row = coarser, k = kc, gather = g;
  }
  radiosity->meshing.patch_size = row->patch_scale * patch;
  radiosity->meshing.elements_per_patch = k;
  radiosity->shadow_rays = row->shadow_rays;
  radiosity->stop.tolerance = row->tolerance;
  // The Gouraud view draws the area lights' direct light per pixel wherever that pays (app/
  // pipeline/pixel_light_choice.h), which under the time limit is every area-lit bench scene:
  // there the vertices' own direct light is replaced, and its samples past 16 a light only
  // take the gather's time, which the gather's pilot gives to its rays instead. render
  // --time-limit S, the mean over three gather seeds (two at S = 0.2), interleaved, the
  // planned samples (up to 64) -> 16: the teapot box at S = 0.3 3.28 -> 3.19 %, 0.4 2.47 ->
  // 2.26 %; the Cornell box at 0.2 3.00 -> 2.67 %, 0.3 3.26 -> 3.03 %, 0.35 2.51 -> 2.42 %,
  // 0.5 2.06 -> 1.98 %; the sphere box at 0.25 2.99 -> 2.76 %, 0.35 2.20 -> 2.12 %; the
  // occluded box at 0.25 7.95 -> 7.63 %, 0.5 5.50 -> 5.20 %, but at 0.2 8.55 -> 8.68 %, and at
  // 0.3, whose runs flip between two modes (6.9-12.0 % in both), 9.47 -> 11.15 %; the other
  // cells from 0.2 to 1 within 0.05 %. The traced view's gathered vertices are its field, their
  // direct light included: they keep theirs.
  constexpr int kGouraudVertexLightSamples = 16;
  const int light_samples =
      traced ? gather.light_samples : std::min(gather.light_samples, kGouraudVertexLightSamples);
  radiosity->vertex_gather_light_samples = light_samples;
  const int passes = gather.passes;
  radiosity->vertex_gather_passes = passes;
  // The coarse patches' passes come back where the gather's pilot finds rays for them
  // (app/pipeline/radiosity_field.h): a second pass reads the first's vertex values instead
  // of the field their shots spread evenly over dark parts and lit alike. At fixed settings
  // (coarse patches of 4x4 and 6x6 elements, 1 024 rays a vertex) one pass / two: the teapot
  // box 3.23 / 2.49 % and - / 2.17 %, the sphere box - / 1.65 %, which the default patches'
  // 3x3 elements reach too (2.21 and 1.65 %) at a solve four times dearer. Under
  // render --time-limit S, three runs each, without / with: the sphere box at S = 0.4
  // 2.69 % thrice / 2.38-2.78 %, the teapot box at S = 0.35 3.10-3.11 / 2.88-3.11 %, the
  // occluded box at S = 0.3 18-30 / 13-19 %, the Cornell box unchanged. On the default
  // patches of the next row one pass of more rays did better (the sphere box at S = 0.5 2.05
  // / 2.59 %).
  if (!traced && row == &kRows[0] && passes < row->gather_passes)
    radiosity->vertex_gather_most_passes = row->gather_passes;
  // A coarse patch that other geometry cuts (the occluded box's floor and ceiling under its
  // partition, 23 % of its patches' area; the Cornell box's floor under its blocks, 12 %)
  // shoots its mean over both sides, and light goes through the partition: such patches shoot
  // from each of their elements instead (radiosity/meshing/elements_across_geometry.h). The
  // sphere and teapot boxes (2 % and 1 %) are within their runs' spread either way.
  // `render --time-limit S`, two runs each, without / with: the occluded box at S = 0.2
  // 26.6 / 21.7-22.7 %, S = 0.25 21.9 / 15.4 %, S = 0.4 (the coarser-row rule) 21.3 / 14.8-14.9 %;
  // the Cornell box at S = 0.2 and 0.25 3.08 / 2.87 %.
  if (row == &kRows[0]) radiosity->crossed_patches_by_element = true;
  // Southwell with overshooting (Feda & Purgathofer 1992) shoots each patch's unshot light
  // and an estimate of what it will receive back: on the default patches' rows to 5 % it
  // took 30 % fewer shots (the sphere box's 3x3 elements 363 -> 250, the teapot box's 379 ->
  // 254, the furnished room's 1 204 -> 798), and the Gouraud view's solve there is often cut
  // by its time (the sphere box at S = 0.45: 2.3-3.7 % from one run to the next). Under
  // render --time-limit S, three runs each, off / on: at S = 0.45 the sphere box 2.05-2.07 /
  // 1.96 %, the teapot box 2.75-2.79 / 2.47-2.56 %, the occluded box 9.67-10.13 / 9.13-9.65 %;
  // at S = 0.6 2.49-2.64 / 2.27-2.33 %, 2.62-2.70 / 2.31-2.57 %, 8.54-9.33 / 8.41-8.46 %; the
  // Cornell box within its spread (S = 0.5 2.05-2.35 / 2.04-2.16 %). Not on the coarse row
  // (S = 0.25: the Cornell box 3.08 -> 3.28 %) nor the rows to 1 % (S = 1.5 1.78 -> 1.96 %),
  // and the traced views saw no change.
  if (choose_overshooting && !traced && (row == &kRows[1] || row == &kRows[2]))
    radiosity->solver.overshooting = true;
  const double per_pass = gather.per_pass;
  radiosity->vertex_gather_rays =
      per_pass < fewest_vertex_rays
          ? 0
          : static_cast<int>(std::min(per_pass, static_cast<double>(row->gather_rays)));
  // The estimate above is made before the solve, which may converge early (the Cornell box at
  // S = 1: done in 0.26 s of its 0.55, the gather's 143 rays then left 0.29 s of S unused): the
  // gather's pilot, timed, raises the rays back towards the row's where they fit.
  radiosity->vertex_gather_most_rays = radiosity->vertex_gather_rays > 0 ? row->gather_rays : 0;
  std::string choice = row->what;
  if (radiosity->vertex_gather_rays == 0) {
    choice += " (for this scene: " + std::to_string(k) + "x" + std::to_string(k) +
              " elements, no vertex gather: it does not fit)";
  } else if (k != row->elements_per_patch || radiosity->vertex_gather_rays != row->gather_rays ||
             light_samples < 64 || passes != row->gather_passes) {
    choice += " (for this scene: " + std::to_string(k) + "x" + std::to_string(k) + " elements, " +
              std::to_string(radiosity->vertex_gather_rays) + " gather rays, " +
              std::to_string(light_samples) + " light samples, " + std::to_string(passes) +
              (passes == 1 ? " pass)" : " passes)");
  }
  if (radiosity->solver.overshooting && choose_overshooting) choice += ", overshooting";
  if (traced) {
    // The solve's own stop: a third of S counted from the start, so the passes get the rest.
    radiosity->stop.time_limit_s = solve;
    // Each pass's samples gathering one ray over the gathered vertices (--diffuse gather)
    // instead of reading the radiosity field where the camera's rays land: its noise averages
    // out over the passes, the field's interpolation error does not. `--mode raytrace
    // --time-limit S` (128², one run each, --diffuse radiosity -> gather): at S = 4 the
    // Cornell box 3.17 -> 2.40 %, the furnished room 4.68 -> 2.82 %, the teapot box 2.00 ->
    // 1.23 %, the occluded box 9.97 -> 7.33 %; at S = 16 the Cornell box 1.02 -> 0.89 %. At
    // S = 2 the Cornell box's 3.17 % became 3.87 %: too few passes.
    // On a model the gather wins at every S (session 14, --mode raytrace, one run each,
    // --diffuse radiosity -> gather): the furnished room at S = 0.25, 0.5, 1, 2 28.9 -> 16.5,
    // 10.7 -> 8.6, 7.4 -> 6.4, 5.45 -> 3.39 %; its field's elements, over many small triangles
    // and their contacts, miss light the gather's rays find. The Cornell box lost at every S
    // below 8 (S = 1: 2.25 -> 5.36 %; S = 4: 1.54 -> 2.36 %).
    if (choose_diffuse && mode == RenderMode::raytrace && (seconds >= 3.0 || is_model(scene))) {
      trace->diffuse = DiffuseMode::gather;
      if (choose_gather_rays) trace->gather_rays = is_model(scene) ? kModelGatherRays : 1;
      choice += trace->gather_rays > 1 ? ", then tracing with a final gather of " +
                                             std::to_string(trace->gather_rays) + " rays a sample"
                                       : ", then tracing with a final gather a sample";
      choice += " until the time is up";
    } else {
      choice += ", then tracing until the time is up";
    }
  } else {
    // Room for the gather and the render after the solve (a headless context, one frame, the
    // file). The Cornell box converges well before this stop.
    const double overhead = predicted_setup_seconds(scene);
    radiosity->stop.time_limit_s = std::max(0.3 * seconds, 0.6 * seconds - overhead);
  }
  return choice;
}

}  // namespace radlab
