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
  constexpr double kFewestRaysGouraud = 24.0;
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
  const int light_samples = gather.light_samples;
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
  // Gather rays a sample are a square (WhittedTracer::gathered_radiance).
  return (1.0 + std::max(0.0, left_seconds) / std::max(pass_seconds, 1e-6)) *
         static_cast<double>(gather_grid_rays(gather_rays));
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
