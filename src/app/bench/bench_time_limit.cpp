#include "app/bench/bench_time_limit.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>

#include "app/bench/bench_process.h"
#include "app/bench/bench_reference.h"
#include "app/bench/bench_report.h"
#include "app/pipeline/scene_setup.h"
#include "core/image_error.h"
#include "core/image_io.h"

namespace radlab {
namespace {

// `radlab render SCENE -o OUTPUT --size NxN --time-limit S` as its own process: its wall time,
// its stdout in `log`.
double run_render(const std::string& scene, const std::string& output, int size, double limit,
                  const std::string& log) {
  char limit_arg[32];
  std::snprintf(limit_arg, sizeof limit_arg, "%g", limit);
  return run_radlab_process(
      {"render", scene, "-o", output, "--size", std::to_string(size) + "x" + std::to_string(size),
       "--time-limit", limit_arg},
      log);
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double front_at(const std::vector<BenchPoint>& points, const std::string& scene, double limit) {
  double best = kNotMeasured;
  for (const BenchPoint& p : points) {
    if (p.scene != scene || p.seconds > limit || std::isnan(p.display_error)) continue;
    if (std::isnan(best) || p.display_error < best) best = p.display_error;
  }
  return best;
}

}  // namespace

std::vector<TimeLimitRow> run_time_limit_suite(const BenchOptions& options,
                                               const std::vector<BenchPoint>& points) {
  const std::vector<double> limits =
      options.quick ? std::vector<double>{0.25} : std::vector<double>{0.25, 0.5, 1, 2, 4, 8, 16};
  std::vector<TimeLimitRow> rows;
  const bool progress = isatty(STDERR_FILENO);
  for (const std::string& path : options.scenes) {
    const Scene scene = load_scene_for_command(path, options.max_triangles);
    const BenchTruth truth = find_bench_truth(path, scene, options);
    if (truth.reference.pixels.empty()) continue;  // analytic scenes have no image to match
    for (double limit : limits) {
      if (progress)
        std::fprintf(stderr, "\rbench: render --time-limit %g %-40.40s", limit, path.c_str());
      TimeLimitRow row;
      row.scene = path;
      row.limit = limit;
      const std::string image =
          (std::filesystem::path(options.out) / "time_limit_render.exr").string();
      const std::string log =
          (std::filesystem::path(options.out) / "time_limit_render.log").string();
      row.wall_seconds = run_render(path, image, options.size, limit, log);
      row.ok = row.wall_seconds >= 0.0;
      if (row.ok) row.stages = parse_render_stages(read_text(log));
      row.error = kNotMeasured;
      if (row.ok) {
        const Image rendered = read_linear_image(image);
        if (rendered.width == truth.reference.width && rendered.height == truth.reference.height)
          row.error = image_error(rendered, truth.reference).display_relative_rmse;
      }
      row.front_error = front_at(points, path, limit);
      rows.push_back(row);
    }
  }
  if (progress) std::fprintf(stderr, "\r%80s\r", "");
  return rows;
}

std::string time_limit_report(const std::vector<TimeLimitRow>& rows) {
  std::string md =
      "# render --time-limit against each scene's front\n\n"
      "`radlab render SCENE --time-limit S` run as its own process (wall time from start to "
      "the written image), its error against the best the scene's front reaches within S. "
      "Goals: error ratio <= 1.25 and wall time <= 1.1 S on every scene.\n\n"
      "| scene | S | wall | wall / S | error | front at S | ratio "
      "|\n|---|---|---|---|---|---|---|\n";
  double worst_ratio = 0.0, worst_time = 0.0;
  std::string worst_ratio_at, worst_time_at;
  for (const TimeLimitRow& r : rows) {
    const std::string name = std::filesystem::path(r.scene).filename().string();
    const double over = r.ok ? r.wall_seconds / r.limit : kNotMeasured;
    const double ratio = r.error / r.front_error;
    md += "| " + name + " | " + formatted_or_dash("%g", r.limit) + " | " +
          formatted_or_dash("%.2f", r.ok ? r.wall_seconds : kNotMeasured) + " | " +
          formatted_or_dash("%.2f", over) + " | " + formatted_or_dash("%.2f %%", 100.0 * r.error) +
          " | " + formatted_or_dash("%.2f %%", 100.0 * r.front_error) + " | " +
          formatted_or_dash("%.2f", ratio) + " |\n";
    if (!std::isnan(ratio) && ratio > worst_ratio) {
      worst_ratio = ratio;
      worst_ratio_at = name + " at " + formatted_or_dash("%g", r.limit) + " s";
    }
    if (!std::isnan(over) && over > worst_time) {
      worst_time = over;
      worst_time_at = name + " at " + formatted_or_dash("%g", r.limit) + " s";
    }
  }
  if (!rows.empty()) {
    md += "\nWorst across scenes: error ratio " + formatted_or_dash("%.2f", worst_ratio) + " (" +
          worst_ratio_at + "), wall time " + formatted_or_dash("%.2f", worst_time) + " x S (" +
          worst_time_at + ").\n\n";
  }
  return md;
}

std::vector<CostSample> cost_samples(const std::vector<TimeLimitRow>& rows, int size) {
  std::vector<CostSample> samples;
  for (const TimeLimitRow& r : rows)
    if (r.ok && r.stages.parsed) samples.push_back({r.scene, r.limit, size, size, r.stages});
  return samples;
}

std::string time_limit_csv(const std::vector<TimeLimitRow>& rows) {
  std::string csv = "scene,limit_s,wall_s,display_error,front_error,ok\n";
  for (const TimeLimitRow& r : rows) {
    char line[1024];
    std::snprintf(line, sizeof line, "%s,%g,%.4f,%.6f,%.6f,%d\n", r.scene.c_str(), r.limit,
                  r.wall_seconds, r.error, r.front_error, r.ok ? 1 : 0);
    csv += line;
  }
  return csv;
}

}  // namespace radlab
