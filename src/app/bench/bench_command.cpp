#include "app/bench/bench_command.h"

#include <unistd.h>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "app/bench/bench_reference.h"
#include "app/bench/bench_report.h"
#include "app/bench/bench_runs.h"
#include "app/bench/bench_scale.h"
#include "app/bench/bench_skips.h"
#include "app/bench/bench_time_limit.h"
#include "app/bench/bench_trace_speed.h"
#include "app/pipeline/scene_setup.h"
#include "core/error.h"
#include "gl/gl_context.h"
#include "gl/headless_renderer.h"
#include "gl/hemicube_form_factors.h"
#include "radiosity/meshing/covered_elements.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "raytrace/embree_ray_queries.h"

namespace radlab {
namespace {

struct HemicubeRow {
  std::string scene;
  std::size_t elements = 0, patches = 0;
  int resolution = 0;
  HemicubeSpeed speed;
};

// A mesh of about `target` elements: element count goes as 1/L².
RadiosityMesh mesh_near(const Scene& scene, std::size_t target) {
  MeshingParams params;
  params.patch_size = default_patch_size(scene);
  params.patch_size *=
      static_cast<float>(std::sqrt(estimate_element_count(scene, params) / target));
  return build_radiosity_mesh(scene, params);
}

// The hemicube suite (issue 4): shots per second on the real path against the bare loop that
// only draws the five faces and reads the ids back.
std::vector<HemicubeRow> hemicube_suite(const BenchOptions& options) {
  const auto context = create_headless_context();
  std::vector<HemicubeRow> rows;
  const bool progress = isatty(STDERR_FILENO);
  for (const std::string& path : options.scenes) {
    const Scene scene = load_scene_for_command(path, options.max_triangles);
    const auto rays = build_embree_ray_queries(scene);
    const float radius = scene_bounds(scene).radius();
    for (std::size_t target : {std::size_t{5000}, std::size_t{20000}}) {
      RadiosityMesh mesh = mesh_near(scene, target);
      mark_covered_elements(&mesh, *rays, radius);
      for (int resolution : {128, 256, 512}) {
        if (progress) {
          std::fprintf(stderr, "\rbench: hemicube %zu elements, resolution %d   ",
                       mesh.elements.size(), resolution);
        }
        HemicubeRow row;
        row.scene = path;
        row.elements = mesh.elements.size();
        row.patches = mesh.patches.size();
        row.resolution = resolution;
        row.speed =
            measure_hemicube_speed(mesh, HemicubeParams{resolution, false, radius}, options.shots);
        rows.push_back(row);
      }
    }
  }
  if (progress) std::fprintf(stderr, "\r%60s\r", "");
  return rows;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw Error(path.string(), "cannot write");
}

// The error-against-time suite (issue 7): every configuration of the grid on every scene,
// with a progress bar on a terminal.
std::string error_suite(const BenchOptions& options, std::vector<BenchPoint>* points) {
  HeadlessRenderer renderer;  // its context serves the hemicubes too
  const bool progress = isatty(STDERR_FILENO);
  std::string md;
  for (const std::string& path : options.scenes) {
    const Scene scene = load_scene_for_command(path, options.max_triangles);
    const BenchTruth truth = find_bench_truth(path, scene, options);
    const std::vector<BenchConfig> grid = bench_grid(scene, truth, options.quick);
    std::vector<BenchPoint> scene_points;
    for (std::size_t i = 0; i < grid.size(); ++i) {
      if (progress) {
        const int done = static_cast<int>(20 * i / grid.size());
        std::fprintf(stderr, "\rbench: [%.*s%.*s] %zu/%zu %-48.48s", done, "####################",
                     20 - done, "....................", i + 1, grid.size(), grid[i].name.c_str());
      }
      const std::vector<BenchPoint> run = run_bench_config(
          path, grid[i], truth, renderer, options.size, options.time_cap, options.max_triangles);
      scene_points.insert(scene_points.end(), run.begin(), run.end());
    }
    if (progress) std::fprintf(stderr, "\r%100s\r", "");
    md += bench_scene_report(path, truth.reference_of, scene_points);
    points->insert(points->end(), scene_points.begin(), scene_points.end());
  }
  return md;
}

}  // namespace

int run_bench(const BenchOptions& options) {
  std::error_code ec;
  std::filesystem::create_directories(options.out, ec);
  if (ec) throw Error(options.out, "cannot create the output folder: " + ec.message());
  const std::filesystem::path out(options.out);

  std::vector<BenchPoint> points;
  const std::string error_md = error_suite(options, &points);
  write_text(out / "results.csv", bench_results_csv(points));
  std::string why;
  const bool plotted = plot_error_vs_time(options.out, points, &why);
  if (!plotted)
    std::fprintf(stderr, "warning: %s: no error_vs_time.png: %s\n", options.out.c_str(),
                 why.c_str());

  const std::vector<TimeLimitRow> limit_rows = run_time_limit_suite(options, points);
  write_text(out / "time_limit.csv", time_limit_csv(limit_rows));
  const std::vector<CostSample> cost = cost_samples(limit_rows, options.size);
  write_text(out / "cost_model.csv", cost_model_csv(cost));

  std::vector<TraceSpeed> trace_rows;
  for (const std::string& path : options.scenes) {
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\rbench: ray tracer speed   ");
    const std::vector<TraceSpeed> rows = measure_trace_speed(path, options);
    trace_rows.insert(trace_rows.end(), rows.begin(), rows.end());
  }

  if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\rbench: skips                ");
  const std::string skips_md = bench_skips_report(options.scenes.front(), options);

  const std::vector<ScaleRow> scale_rows = run_scale_suite(options);
  write_text(out / "scale.csv", scale_csv(scale_rows));

  const std::vector<HemicubeRow> rows = hemicube_suite(options);
  std::string csv = "scene,elements,patches,resolution,shots_per_s,bare_loop_per_s,ratio\n";
  std::string md =
      "# radlab bench\n\n# Error against time\n\n" +
      std::string(plotted ? "![error against time](error_vs_time.png)\n\n"
                          : "(no plot: " + why + ")\n\n") +
      error_md + time_limit_report(limit_rows) + cost_model_report(cost) + skips_md +
      trace_speed_report(trace_rows) + scale_report(scale_rows) +
      "# Hemicube shots per second\n\nThe real path (five faces, GPU "
      "reduction, one value per element read back) against the bare loop that draws the five "
      "faces and reads the whole id buffer back. Goal: ratio >= 0.9.\n\n"
      "| scene | elements | patches | resolution | shots/s | bare loop/s | ratio |\n"
      "|---|---|---|---|---|---|---|\n";
  char line[512];
  for (const HemicubeRow& r : rows) {
    const double ratio = r.speed.shots_per_second / r.speed.bare_loop_per_second;
    std::snprintf(line, sizeof line, "%s,%zu,%zu,%d,%.2f,%.2f,%.3f\n", r.scene.c_str(), r.elements,
                  r.patches, r.resolution, r.speed.shots_per_second, r.speed.bare_loop_per_second,
                  ratio);
    csv += line;
    std::snprintf(line, sizeof line, "| %s | %zu | %zu | %d | %.1f | %.1f | %.2f |\n",
                  std::filesystem::path(r.scene).filename().c_str(), r.elements, r.patches,
                  r.resolution, r.speed.shots_per_second, r.speed.bare_loop_per_second, ratio);
    md += line;
    std::fputs(line, stdout);
  }
  write_text(out / "hemicube.csv", csv);
  write_text(out / "report.md", md);
  std::printf("wrote %s/results.csv, time_limit.csv, hemicube.csv, scale.csv, report.md%s\n",
              options.out.c_str(), plotted ? " and error_vs_time.png" : "");
  return 0;
}

}  // namespace radlab
