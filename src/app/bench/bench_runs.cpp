#include "app/bench/bench_runs.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>

#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "app/pipeline/scene_setup.h"
#include "core/image_error.h"
#include "core/stopwatch.h"
#include "radiosity/indirect_radiosity.h"
#include "radiosity/radiosity_result.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/path_tracer.h"
#include "raytrace/tracers/progressive_trace.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {
namespace {

// The Gouraud view is rendered with BenchConfig::supersample samples a pixel (16 × 16 unless a
// configuration says otherwise), box-filtered, as the reference's pixels are. Fewer samples
// quantise the coverage of the light's edge pixels (radiance 18 against 0.2, so a few percent
// of coverage decides whether the clamped pixel reads 1 or 0.2): at 4 × 4 those pixels alone
// made 90 % of the Cornell box's squared error. The time counted is that of this supersampled
// render, the image whose error is measured (`render --supersample N` makes the same one).

std::size_t memory_bytes(const RadiosityMesh& mesh, SolverMethod method) {
  return mesh.positions.size() * sizeof(glm::vec3) + mesh.patches.size() * sizeof(Patch) +
         mesh.elements.size() * (sizeof(Element) + 4 * sizeof(glm::dvec3)) +
         solver_matrix_bytes(method, mesh);
}

double surface_error(const Scene& scene, const RadiosityMesh& mesh,
                     const std::vector<glm::dvec3>& shown) {
  const std::vector<SurfaceRadiosity> surfaces = surface_radiosity(scene, mesh, shown);
  double worst = BenchPoint::kNone;
  for (std::size_t s = 0; s < scene.surfaces.size(); ++s) {
    const std::optional<glm::vec3>& exact = scene.surfaces[s].analytic_radiance;
    if (!exact) continue;
    for (int c = 0; c < 3; ++c) {
      if ((*exact)[c] <= 0.0f) continue;
      const double radiance = surfaces[s].radiosity[c] / std::numbers::pi;
      const double e = std::fabs(radiance / (*exact)[c] - 1.0);
      worst = std::isnan(worst) ? e : std::max(worst, e);
    }
  }
  return worst;
}

void measure_image(const Image& image, const BenchTruth& truth, BenchPoint* p) {
  if (truth.reference.pixels.empty()) return;
  const ImageError e = image_error(image, truth.reference);
  p->display_error = e.display_relative_rmse;
  p->unclamped_error = e.relative_rmse;
}

BenchPoint point_for(const std::string& path, const BenchConfig& config) {
  BenchPoint p;
  p.scene = path;
  p.config = config.name;
  p.family = config.family;
  p.kind = config.kind;
  p.radiosity = config.radiosity;
  p.trace_diffuse = config.trace.diffuse;
  return p;
}

// Traced images refined pass by pass; a point at each of config.spp.
void trace_points(const TraceScene& trace_scene, const Camera& camera, const BenchConfig& config,
                  int size, double already, Clock::time_point cap_start, double time_cap,
                  const BenchTruth& truth, BenchPoint base, std::vector<BenchPoint>* out) {
  std::unique_ptr<Integrator> integrator;
  TraceParams params = config.trace;
  if (config.kind == BenchKind::pathtrace)
    integrator = std::make_unique<PathTracer>(trace_scene, params);
  else
    integrator = std::make_unique<WhittedTracer>(trace_scene, params);
  ProgressiveTrace trace(*integrator, params.seed);
  trace.restart(camera, size, size);
  const auto start = Clock::now();
  for (int spp : config.spp) {
    while (trace.samples() < spp) trace.refine(0.0);
    BenchPoint p = base;
    p.spp = spp;
    p.image_seconds = seconds_since(start);
    p.view_seconds =
        config.kind == BenchKind::pathtrace ? already + p.image_seconds : p.image_seconds;
    p.seconds = already + p.image_seconds;
    measure_image(trace.image(), truth, &p);
    out->push_back(p);
    if (seconds_since(cap_start) > time_cap) break;
  }
}

}  // namespace

const char* bench_kind_name(BenchKind kind) {
  switch (kind) {
    case BenchKind::radiosity:
      return "radiosity";
    case BenchKind::two_pass:
      return "two-pass";
    case BenchKind::pathtrace:
      return "pathtrace";
  }
  return "?";
}

std::vector<BenchPoint> run_bench_config(const std::string& path, const BenchConfig& config,
                                         const BenchTruth& truth, HeadlessRenderer& renderer,
                                         int size, double time_cap, std::size_t max_triangles) {
  std::vector<BenchPoint> points;
  // Step 1: from the file, as a user's run starts.
  const auto start = Clock::now();
  const Scene scene = load_scene_for_command(path, max_triangles);
  const Camera camera = default_camera(scene);
  BenchPoint base = point_for(path, config);

  if (config.kind == BenchKind::pathtrace) {
    const TraceScene trace_scene(scene);
    base.solve_seconds = seconds_since(start);
    trace_points(trace_scene, camera, config, size, base.solve_seconds, start, time_cap, truth,
                 base, &points);
    return points;
  }

  // Step 2: mesh, form factors and the solver, then steps until each checkpoint.
  PreparedRadiosity prepared = prepare_radiosity(scene, config.radiosity);
  auto mesh_holder = std::make_unique<RadiosityMesh>(std::move(prepared.mesh));
  std::unique_ptr<FormFactors> form_factors =
      make_form_factors(*mesh_holder, *prepared.rays, config.radiosity, prepared.scene_radius);
  std::unique_ptr<Solver> solver = make_configured_solver(
      *mesh_holder, *form_factors, *prepared.rays, config.radiosity, prepared.scene_radius);
  if (config.radiosity.adaptive) {
    // Adaptive meshing: a first solve shows where the radiosity varies; the checkpoints are
    // those of the second, on the refined mesh (the first one's time counts).
    while (unshot_fraction(*mesh_holder, solver->state()) > 0.01 && !solver->finished())
      solver->step();
    std::size_t split = 0;
    auto fine = std::make_unique<RadiosityMesh>(
        refined_mesh(scene, *mesh_holder,
                     shown_radiosity(*mesh_holder, solver->state(), config.radiosity.ambient),
                     *prepared.rays, config.radiosity, &split));
    solver.reset();
    form_factors.reset();
    mesh_holder = std::move(fine);
    form_factors =
        make_form_factors(*mesh_holder, *prepared.rays, config.radiosity, prepared.scene_radius);
    solver = make_configured_solver(*mesh_holder, *form_factors, *prepared.rays, config.radiosity,
                                    prepared.scene_radius);
  }
  const RadiosityMesh& mesh = *mesh_holder;
  base.elements = mesh.elements.size();
  base.memory_bytes = memory_bytes(mesh, config.radiosity.solver.method);
  double paused = 0.0;  // time spent measuring, which a user's run would not spend
  for (double tolerance : config.tolerances) {
    while (unshot_fraction(mesh, solver->state()) > tolerance && !solver->finished() &&
           seconds_since(start) - paused < time_cap) {
      solver->step();
    }
    BenchPoint p = base;
    p.tolerance = tolerance;
    p.steps = solver->state().iterations;
    p.solve_seconds = seconds_since(start) - paused;
    const auto image_start = Clock::now();
    const std::vector<glm::dvec3> shown =
        shown_radiosity(mesh, solver->state(), config.radiosity.ambient);
    // Step 3: with --vertex-gather, the vertex values by final gathering (view-independent:
    // the solve's share of the time).
    std::optional<GatheredVertices> gathered;
    if (config.radiosity.vertex_gather_rays > 0) {
      VertexGatherParams params;
      params.gather_rays = config.radiosity.vertex_gather_rays;
      params.filter = config.radiosity.vertex_gather_filter;
      gathered = gather_vertices(scene, mesh, shown,
                                 indirect_radiosity(mesh, solver->state(), shown, *form_factors),
                                 params, config.radiosity.vertex_gather_passes);
      p.solve_seconds += seconds_since(image_start);
    }
    const auto view_start = Clock::now();
    if (config.kind == BenchKind::radiosity) {
      // Step 4a: the Gouraud view, as `radlab render --supersample 16` draws it.
      DisplayMesh display = radiosity_display_mesh(mesh, shown);
      if (gathered) display.colors = gathered->total;
      const int n = truth.reference.pixels.empty() ? 1 : config.supersample;
      p.supersample = n;
      const RenderedFrame frame = renderer.render(display, camera, scene_bounds(scene), size, size,
                                                  ShadingSettings{}, DisplaySettings{}, n);
      p.image_seconds = seconds_since(view_start);
      p.seconds = p.solve_seconds + p.image_seconds;
      measure_image(frame.radiance, truth, &p);
      // The next view of a fly-through, a little closer: the mesh stays on the GPU.
      Camera next = camera;
      next.eye += 0.01f * (camera.target - camera.eye);
      const auto again = Clock::now();
      renderer.render_view(next, scene_bounds(scene), size, size, ShadingSettings{},
                           DisplaySettings{}, n);
      p.view_seconds = seconds_since(again);
      if (truth.has_analytic) p.surface_error = surface_error(scene, mesh, shown);
      points.push_back(p);
    } else {
      // Step 4b: the two-pass view: shadow rays for the direct light, the solution's
      // indirect part at the hits (gathered at the vertices, or read at the end of final-gather
      // rays).
      const std::vector<glm::dvec3> indirect =
          indirect_radiosity(mesh, solver->state(), shown, *form_factors);
      DiffuseField field = radiosity_field(mesh, indirect);
      if (gathered) field.vertex_radiance = gathered->indirect;
      const TraceScene trace_scene(scene, std::move(field));
      p.solve_seconds += seconds_since(view_start);
      trace_points(trace_scene, camera, config, size, p.solve_seconds, start, time_cap, truth, p,
                   &points);
    }
    paused += seconds_since(image_start);
    if (seconds_since(start) - paused >= time_cap || solver->finished()) break;
  }
  return points;
}

std::vector<BenchConfig> bench_grid(const Scene& scene, const BenchTruth& truth, bool quick) {
  std::vector<BenchConfig> grid;
  const float patch = default_patch_size(scene);
  const std::vector<double> tolerances =
      quick ? std::vector<double>{0.1, 0.01} : std::vector<double>{0.1, 0.03, 0.01, 0.003, 0.001};
  auto radiosity = [&](const std::string& family, SolverMethod method, FormFactorMethod ff,
                       int resolution, bool overshooting, float patch_scale) {
    BenchConfig c;
    c.kind = BenchKind::radiosity;
    c.radiosity.solver.method = method;
    c.radiosity.solver.overshooting = overshooting;
    c.radiosity.form_factors = ff;
    c.radiosity.hemicube_resolution = resolution;
    c.radiosity.meshing.patch_size = patch * patch_scale;
    c.tolerances = tolerances;
    c.family = family;
    char name[128];
    std::snprintf(name, sizeof name, "%s p%.4g", family.c_str(), patch * patch_scale);
    c.name = name;
    return c;
  };
  const std::vector<float> scales =
      quick ? std::vector<float>{1.0f} : std::vector<float>{2.0f, 1.0f, 0.5f};
  for (float s : scales) {
    grid.push_back(radiosity("southwell raycast", SolverMethod::southwell,
                             FormFactorMethod::raycast, 256, false, s));
    if (quick) continue;
    grid.push_back(radiosity("southwell hemicube-128", SolverMethod::southwell,
                             FormFactorMethod::hemicube, 128, false, s));
    grid.push_back(radiosity("southwell hemicube-256", SolverMethod::southwell,
                             FormFactorMethod::hemicube, 256, false, s));
    grid.push_back(radiosity("southwell+overshoot hemicube-256", SolverMethod::southwell,
                             FormFactorMethod::hemicube, 256, true, s));
    if (s >= 1.0f) {
      grid.push_back(radiosity("gauss-seidel hemicube-256", SolverMethod::gauss_seidel,
                               FormFactorMethod::hemicube, 256, false, s));
      grid.push_back(radiosity("jacobi hemicube-256", SolverMethod::jacobi,
                               FormFactorMethod::hemicube, 256, false, s));
    }
  }
  // Hierarchical radiosity at three thresholds: its links reach down from the root as far as
  // the light asks, so the patch size only sets the leaves.
  for (double threshold :
       quick ? std::vector<double>{2e-5} : std::vector<double>{1e-4, 2e-5, 5e-6}) {
    BenchConfig c = radiosity("hierarchical raycast", SolverMethod::hierarchical,
                              FormFactorMethod::raycast, 256, false, 1.0f);
    c.radiosity.solver.hierarchical_threshold = threshold;
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, " t%.0e", threshold);
    c.name += suffix;
    grid.push_back(c);
  }
  // Adaptive meshing against the uniform mesh it refines towards: the same patches, elements
  // split once (2 × 2 → up to 4 × 4 a patch) where the radiosity varies.
  if (!quick) {
    for (FormFactorMethod ff : {FormFactorMethod::raycast, FormFactorMethod::hemicube}) {
      const std::string back_end = ff == FormFactorMethod::raycast ? "raycast" : "hemicube-256";
      BenchConfig uniform =
          radiosity("southwell " + back_end + " k4", SolverMethod::southwell, ff, 256, false, 1.0f);
      uniform.radiosity.meshing.elements_per_patch = 4;
      uniform.name += " k4";
      grid.push_back(uniform);
      BenchConfig adaptive = radiosity("southwell " + back_end + " adaptive",
                                       SolverMethod::southwell, ff, 256, false, 1.0f);
      adaptive.radiosity.adaptive = true;
      adaptive.name += " adaptive";
      grid.push_back(adaptive);
    }
  } else {
    BenchConfig adaptive = radiosity("southwell raycast adaptive", SolverMethod::southwell,
                                     FormFactorMethod::raycast, 256, false, 1.0f);
    adaptive.radiosity.adaptive = true;
    adaptive.name += " adaptive";
    grid.push_back(adaptive);
  }
  // Final gathering at the vertices: the radiosity solution only needs to be good enough to
  // light what the gather rays land on, so few shadow rays and a loose tolerance, and
  // elements finer than patches (the gather's point values are what Gouraud interpolates).
  // Past a second, more shadow rays a form factor (one ray estimates a patch's visible area,
  // not its visible form factor: 2 % of the light lost at twice the default patch) and more
  // gather rays (the gather's noise) pay.
  auto gathered = [&](const std::string& family, float patch_scale, int k, int shadow_rays = 1,
                      int gather_rays = 256) {
    BenchConfig c = radiosity(family, SolverMethod::southwell, FormFactorMethod::raycast, 256,
                              false, patch_scale);
    c.radiosity.shadow_rays = shadow_rays;
    c.radiosity.meshing.elements_per_patch = k;
    c.radiosity.vertex_gather_rays = gather_rays;
    c.tolerances = quick ? std::vector<double>{0.1} : std::vector<double>{0.1, 0.05, 0.02, 0.01};
    c.name += " k" + std::to_string(k);
    if (shadow_rays != 1) c.name += " sr" + std::to_string(shadow_rays);
    if (gather_rays != 256) c.name += " g" + std::to_string(gather_rays);
    return c;
  };
  if (quick) {
    grid.push_back(gathered("southwell raycast vertex-gather", 1.0f, 2));
  } else {
    for (int k : {2, 4}) {
      BenchConfig h = gathered("hierarchical raycast vertex-gather", 1.0f, k);
      h.radiosity.solver.method = SolverMethod::hierarchical;
      grid.push_back(h);
    }
    grid.push_back(gathered("southwell raycast vertex-gather", 2.0f, 8));
    for (int k : {2, 3, 4, 8}) grid.push_back(gathered("southwell raycast vertex-gather", 1.0f, k));
    grid.push_back(gathered("southwell raycast vertex-gather", 2.0f, 8, 16));
    grid.push_back(gathered("southwell raycast vertex-gather", 1.0f, 4, 4, 512));
    for (int g : {256, 1024}) {
      grid.push_back(gathered("southwell raycast vertex-gather", 1.0f, 6, 4, g));
      grid.push_back(gathered("southwell raycast vertex-gather", 1.0f, 8, 4, g));
    }
    grid.push_back(gathered("southwell raycast vertex-gather", 1.0f, 8, 16, 1024));
    // Adaptive meshing where the gather's point values are what Gouraud interpolates: 2 × 2
    // elements a patch, split to 4 × 4 where the radiosity varies.
    BenchConfig adaptive = gathered("southwell raycast vertex-gather adaptive", 1.0f, 2);
    adaptive.radiosity.adaptive = true;
    adaptive.name += " adaptive";
    grid.push_back(adaptive);
    // Fewer samples a pixel make every view cheaper (a fly-through): 12 × 12 on shifted
    // grids still resolves the light's edge to 1/48 of a pixel; 8 × 8 (1/32) did not.
    // A view's cost grows with the triangles (16 shifted passes each draw them all), so the
    // coarsest mesh with more gather rays too.
    for (const auto& [k, g] : {std::pair{2, 512}, {3, 256}, {4, 256}}) {
      BenchConfig fast = gathered("southwell raycast vertex-gather ss12", 1.0f, k, 1, g);
      fast.supersample = 12;
      grid.push_back(fast);
    }
  }
  // Image-space modes only where there is an image to compare with.
  if (truth.reference.pixels.empty()) return grid;
  for (float s : quick ? std::vector<float>{1.0f} : std::vector<float>{2.0f, 1.0f, 0.5f}) {
    BenchConfig c = radiosity("two-pass raycast", SolverMethod::southwell,
                              FormFactorMethod::raycast, 256, false, s);
    c.kind = BenchKind::two_pass;
    c.tolerances = quick ? std::vector<double>{0.1} : std::vector<double>{0.1, 0.01};
    c.spp = quick ? std::vector<int>{1} : std::vector<int>{1, 4, 16, 64};
    if (s < 1.0f) c.tolerances = {0.01};
    c.trace.light_samples = 4;
    grid.push_back(c);
  }
  if (!quick) {
    // The two-pass view over the vertex-gathered indirect light, and the final gather per
    // pixel (--diffuse gather), which needs no smooth field but pays in noise.
    BenchConfig g = gathered("two-pass raycast vertex-gather", 1.0f, 4);
    g.kind = BenchKind::two_pass;
    g.tolerances = {0.05};
    g.spp = {16, 64, 256};
    g.trace.light_samples = 4;
    grid.push_back(g);
    BenchConfig f = radiosity("two-pass final-gather raycast", SolverMethod::southwell,
                              FormFactorMethod::raycast, 256, false, 1.0f);
    f.kind = BenchKind::two_pass;
    f.tolerances = {0.01};
    f.spp = {16, 64, 256};
    f.trace.light_samples = 4;
    f.trace.diffuse = DiffuseMode::gather;
    f.trace.gather_rays = 4;
    grid.push_back(f);
  }
  BenchConfig path;
  path.kind = BenchKind::pathtrace;
  path.family = path.name = "pathtrace";
  path.spp = quick ? std::vector<int>{4} : std::vector<int>{16, 64, 256, 1024, 4096, 8192};
  path.trace.max_depth = 1 << 20;  // unbounded, as Mitsuba's reference; Russian roulette ends paths
  grid.push_back(path);
  return grid;
}

}  // namespace radlab
