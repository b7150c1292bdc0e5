#include "app/bench/bench_skips.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "app/pipeline/radiosity_pipeline.h"
#include "app/pipeline/scene_setup.h"
#include "core/stopwatch.h"
#include "gl/headless_renderer.h"
#include "radiosity/radiosity_result.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/tile_renderer.h"
#include "raytrace/tracers/whitted_tracer.h"

namespace radlab {
namespace {

std::string format(const char* fmt, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char s[256];
  std::snprintf(s, sizeof s, fmt, a, b, c, d);
  return s;
}

int surface_named(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i)
    if (scene.surfaces[i].name == name) return static_cast<int>(i);
  return -1;
}

// The scene with a closed box (outward faces, grey) inside `host`'s bounds, small enough to
// stay inside a rotated block: no light can reach it.
Scene with_hidden_box(const Scene& scene, int host) {
  Scene out = scene;
  glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
  for (const glm::vec3& p : scene.surfaces[host].positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 c = 0.5f * (lo + hi), extent = hi - lo;
  const float h = 0.2f * std::min({extent.x, extent.y, extent.z});
  const glm::vec3 a = c - h, b = c + h;
  const glm::vec3 v[8] = {{a.x, a.y, a.z}, {b.x, a.y, a.z}, {b.x, b.y, a.z}, {a.x, b.y, a.z},
                          {a.x, a.y, b.z}, {b.x, a.y, b.z}, {b.x, b.y, b.z}, {a.x, b.y, b.z}};
  Surface box;
  box.name = "hidden_box";
  box.material = scene.surfaces[host].material;
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4},
                           {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  for (const auto& f : faces) {
    const auto base = static_cast<unsigned>(box.positions.size());
    const glm::vec3 n = glm::normalize(glm::cross(v[f[1]] - v[f[0]], v[f[2]] - v[f[0]]));
    for (int k = 0; k < 4; ++k) {
      box.positions.push_back(v[f[k]]);
      box.normals.push_back(n);
    }
    box.triangles.emplace_back(base, base + 1, base + 2);
    box.triangles.emplace_back(base, base + 2, base + 3);
  }
  out.surfaces.push_back(box);
  return out;
}

// Solve seconds (form factors and shots; the best of two runs) and the outcome.
RadiosityOutcome timed_solve(const Scene& scene, const RadiosityOptions& options, int runs,
                             double* best) {
  *best = std::numeric_limits<double>::infinity();
  RadiosityOutcome out;
  for (int run = 0; run < runs; ++run) {
    out = solve_radiosity(scene, options, Clock::now());
    *best = std::min(*best, out.solve_seconds);
  }
  return out;
}

std::string hidden_box_section(const Scene& scene, bool quick) {
  const int host = surface_named(scene, "tall_block");
  if (host < 0) return "- Hidden box: not measured (the scene has no surface named tall_block).\n";
  const Scene hidden = with_hidden_box(scene, host);
  std::string md =
      "**A closed, unlit box hidden inside the tall block** (goal: at most 10 % more solve "
      "time). Southwell to 1 % unshot, default mesh; the best of two runs.\n\n"
      "| form factors | elements | with the box | steps | solve s | with the box | ratio | "
      "box's brightest B |\n|---|---|---|---|---|---|---|---|\n";
  const std::vector<FormFactorMethod> back_ends =
      quick ? std::vector<FormFactorMethod>{FormFactorMethod::raycast}
            : std::vector<FormFactorMethod>{FormFactorMethod::raycast, FormFactorMethod::hemicube};
  for (FormFactorMethod ff : back_ends) {
    RadiosityOptions options;
    options.form_factors = ff;
    options.stop.tolerance = 0.01;
    double plain_s = 0.0, boxed_s = 0.0;
    const RadiosityOutcome plain = timed_solve(scene, options, quick ? 1 : 2, &plain_s);
    const RadiosityOutcome boxed = timed_solve(hidden, options, quick ? 1 : 2, &boxed_s);
    const int box = static_cast<int>(hidden.surfaces.size()) - 1;
    double box_radiosity = 0.0;
    for (std::size_t i = 0; i < boxed.mesh.elements.size(); ++i) {
      if (boxed.mesh.elements[i].surface == box)
        box_radiosity = std::max(box_radiosity, boxed.state.radiosity[i].x);
    }
    md += "| " + std::string(form_factor_method_name(ff)) + " | " +
          std::to_string(plain.mesh.elements.size()) + " | " +
          std::to_string(boxed.mesh.elements.size()) + " | " +
          std::to_string(plain.run.iterations) + " / " + std::to_string(boxed.run.iterations) +
          " | " + format("%.3f", plain_s) + " | " + format("%.3f", boxed_s) + " | " +
          format("%.3f", boxed_s / plain_s) + " | " + format("%.3g", box_radiosity) + " |\n";
  }
  md +=
      "\nSouthwell shoots the patch with the most unshot power, so the box, which receives "
      "next to nothing, is hardly ever shot; what it costs is its elements' share of every "
      "shot's form factors. (It is not quite dark: its bottom face sees the floor under the "
      "block, and floor patches that straddle the block's footprint shoot their lit elements' "
      "light as if it came from the whole patch.)\n";
  return md;
}

struct TraceRun {
  RayCounts counts;
  double seconds = 0.0;
  std::size_t area_lights = 0;
};

TraceRun trace_direct(const Scene& scene, int size, int light_samples) {
  TraceRun run;
  const auto start = Clock::now();
  const TraceScene trace(scene);
  TraceParams params;
  params.diffuse = DiffuseMode::direct;
  params.light_samples = light_samples;
  const WhittedTracer tracer(trace, params);
  render_image(tracer, default_camera(scene), size, size, 1, 0, &run.counts);
  run.seconds = seconds_since(start);
  run.area_lights = trace.area_lights().size() + scene.lights.size();
  return run;
}

std::string ray_section(const std::string& path, const Scene& scene, std::size_t max_triangles) {
  std::string md =
      "\n**Ray types a scene does not need** (a Whitted frame, 256², `--diffuse direct`, 4 "
      "light samples): no reflection or refraction rays without mirrors or glass, no shadow "
      "rays to lights behind the surface.\n\n"
      "| scene | camera rays | shadow rays | of which a light behind would have cost | "
      "reflected and refracted | seconds |\n|---|---|---|---|---|---|\n";
  std::vector<std::pair<std::string, Scene>> scenes = {
      {std::filesystem::path(path).filename().string(), scene}};
  const std::filesystem::path sibling =
      std::filesystem::path(path).parent_path() / "cornell_mirror_glass.gltf";
  if (std::filesystem::exists(sibling))
    scenes.emplace_back(sibling.filename().string(),
                        load_scene_for_command(sibling.string(), max_triangles));
  for (const auto& [name, s] : scenes) {
    const TraceRun run = trace_direct(s, 256, 4);
    // Without the test every camera hit would trace 4 rays to each area light (one to a
    // punctual light): an upper bound, as rays that miss everything shade nothing.
    const double without = static_cast<double>(run.counts.camera) * 4.0 * run.area_lights;
    md +=
        "| " + name + " | " + std::to_string(run.counts.camera) + " | " +
        std::to_string(run.counts.shadow) + " | " +
        (without > 0.0
             ? format("%.0f (%.0f %% saved)", without, 100.0 * (1.0 - run.counts.shadow / without))
             : std::string("-")) +
        " | " + std::to_string(run.counts.secondary) + " | " + format("%.3f", run.seconds) + " |\n";
  }
  return md;
}

std::string view_and_edit_section(const Scene& scene) {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  const auto solve_start = Clock::now();
  PreparedRadiosity prepared = prepare_radiosity(scene, options);
  RadiosityMesh& mesh = prepared.mesh;
  auto form_factors = make_form_factors(mesh, *prepared.rays, options, prepared.scene_radius);
  auto solver =
      make_configured_solver(mesh, *form_factors, *prepared.rays, options, prepared.scene_radius);
  const SolveRun first = run_solver(*solver, mesh, options.stop, solve_start);
  const double solve_s = seconds_since(solve_start);

  // A camera move redraws the converged solution and nothing else.
  HeadlessRenderer renderer;
  const DisplayMesh display =
      radiosity_display_mesh(mesh, shown_radiosity(mesh, solver->state(), options.ambient));
  Camera moved = default_camera(scene);
  moved.eye += 0.1f * (moved.target - moved.eye);
  renderer.render(display, moved, scene_bounds(scene), 128, 128, {}, {});  // warm
  const auto redraw_start = Clock::now();
  renderer.render(display, moved, scene_bounds(scene), 128, 128, {}, {});
  const double redraw_s = seconds_since(redraw_start);

  // A material edit: the red wall 10 % darker, continued, against a solve of the edited scene.
  const int red = surface_named(scene, "red_wall");
  std::string md =
      "\n**A camera move** is a redraw of the solution (the viewer never re-solves for a camera "
      "or display change): " +
      format("%.1f ms at 128², against %.2f s for the solve (%.0f shots).\n", 1e3 * redraw_s,
             solve_s, first.iterations);
  if (red < 0) return md + "\n(no red_wall: the material edit is not measured)\n";
  mesh.surface_reflectance[red] *= 0.9f;
  solver->surface_changed(red);
  const auto continue_start = Clock::now();
  const SolveRun continued = run_solver(*solver, mesh, options.stop, continue_start);
  const double continue_s = seconds_since(continue_start);
  const int continued_shots = continued.iterations - first.iterations;  // the count runs on
  auto fresh_solver =
      make_configured_solver(mesh, *form_factors, *prepared.rays, options, prepared.scene_radius);
  const auto fresh_start = Clock::now();
  const SolveRun fresh = run_solver(*fresh_solver, mesh, options.stop, fresh_start);
  const double fresh_s = seconds_since(fresh_start);
  md +=
      "\n**A material edit** (the red wall's ρ 10 % lower) continues from the solution: " +
      format("%.0f shots in %.3f s, against %.0f shots in %.3f s started over", continued_shots,
             continue_s, fresh.iterations, fresh_s) +
      format(" (%.0f %% of the shots).\n", 100.0 * continued_shots / std::max(1, fresh.iterations));
  return md;
}

std::string matrix_section(const Scene& scene) {
  RadiosityOptions options;
  options.form_factors = FormFactorMethod::raycast;
  options.solver.method = SolverMethod::jacobi;
  PreparedRadiosity prepared = prepare_radiosity(scene, options);
  auto form_factors =
      make_form_factors(prepared.mesh, *prepared.rays, options, prepared.scene_radius);
  const auto matrix_start = Clock::now();
  auto solver = make_configured_solver(prepared.mesh, *form_factors, *prepared.rays, options,
                                       prepared.scene_radius);
  const double matrix_s = seconds_since(matrix_start);
  const auto sweeps_start = Clock::now();
  const SolveRun run = run_solver(*solver, prepared.mesh, options.stop, sweeps_start);
  const double sweeps_s = seconds_since(sweeps_start);
  const double n = std::max(1, run.iterations);
  return "\n**Form factors cached by the gathering solvers**: Jacobi on the default mesh (" +
         std::to_string(prepared.mesh.elements.size()) + " elements) builds its matrix once " +
         format("in %.3f s and then sweeps %.0f times in %.3f s (%.2f ms a sweep); ", matrix_s, n,
                sweeps_s, 1e3 * sweeps_s / n) +
         format("recomputing the form factors every sweep would cost %.2f s, %.0fx as long.\n",
                n * matrix_s + sweeps_s, (n * matrix_s + sweeps_s) / (matrix_s + sweeps_s));
}

}  // namespace

std::string bench_skips_report(const std::string& path, const BenchOptions& options) {
  const Scene scene = load_scene_for_command(path, options.max_triangles);
  return "# Skipping what a scene does not need\n\nOn " +
         std::filesystem::path(path).filename().string() + ".\n\n" +
         hidden_box_section(scene, options.quick) +
         ray_section(path, scene, options.max_triangles) + view_and_edit_section(scene) +
         matrix_section(scene) + "\n";
}

}  // namespace radlab
