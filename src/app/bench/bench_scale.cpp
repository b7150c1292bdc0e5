#include "app/bench/bench_scale.h"

#include <sys/resource.h>
#include <unistd.h>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "app/pipeline/radiosity_pipeline.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {
namespace {

std::size_t peak_resident_bytes() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<std::size_t>(usage.ru_maxrss) * 1024;  // Linux reports kilobytes
}

}  // namespace

std::vector<ScaleRow> run_scale_suite(const BenchOptions& options) {
  std::vector<ScaleRow> rows;
  const std::vector<std::size_t> sizes =
      options.quick ? std::vector<std::size_t>{1000}
                    : std::vector<std::size_t>{1000, 10000, 100000, 1000000};
  const bool progress = isatty(STDERR_FILENO);
  bool southwell_in_time = true;  // past the size where it missed the cap, it is not run
  for (std::size_t size : sizes) {
    if (size > options.max_triangles) break;
    Scene scene = make_object_grid(size);
    for (SolverMethod method : {SolverMethod::southwell, SolverMethod::hierarchical}) {
      if (method == SolverMethod::southwell && !southwell_in_time) continue;
      if (progress) {
        std::fprintf(stderr, "\rbench: scale, %zu triangles, %s      ", triangle_count(scene),
                     solver_method_name(method));
      }
      RadiosityOptions o;
      o.solver.method = method;
      o.form_factors = FormFactorMethod::raycast;
      o.stop.tolerance = 0.01;
      o.stop.time_limit_s = options.time_cap;
      const std::size_t peak_before = peak_resident_bytes();
      const RadiosityOutcome out = solve_radiosity(scene, o, std::chrono::steady_clock::now());
      ScaleRow row;
      row.method = solver_method_name(method);
      row.triangles = triangle_count(scene);
      row.elements = out.mesh.elements.size();
      row.patches = out.mesh.patches.size();
      row.links = out.state.links;
      row.mesh_seconds = out.mesh_seconds;
      row.solve_seconds = out.solve_seconds;
      row.unshot_fraction = out.run.unshot_fraction;
      row.converged = out.run.converged;
      row.solver_bytes = out.state.hierarchy_bytes;
      row.rss_growth_bytes = peak_resident_bytes() - peak_before;
      rows.push_back(row);
      if (method == SolverMethod::southwell && !row.converged) southwell_in_time = false;
    }
  }
  if (progress) std::fprintf(stderr, "\r%70s\r", "");
  return rows;
}

std::string scale_csv(const std::vector<ScaleRow>& rows) {
  std::string csv =
      "method,triangles,elements,patches,links,mesh_s,solve_s,unshot_fraction,converged,"
      "solver_bytes,rss_growth_bytes\n";
  char line[256];
  for (const ScaleRow& r : rows) {
    std::snprintf(line, sizeof line, "%s,%zu,%zu,%zu,%zu,%.4f,%.4f,%.6f,%d,%zu,%zu\n",
                  r.method.c_str(), r.triangles, r.elements, r.patches, r.links, r.mesh_seconds,
                  r.solve_seconds, r.unshot_fraction, r.converged ? 1 : 0, r.solver_bytes,
                  r.rss_growth_bytes);
    csv += line;
  }
  return csv;
}

std::string scale_report(const std::vector<ScaleRow>& rows) {
  std::string md =
      "# Time and memory against triangle count\n\n"
      "Grids of tessellated teapots and spheres on a lit floor in a box (`radlab generate "
      "object-grid --triangles N`), solved to 1 % unshot (Southwell) or residual "
      "(hierarchical), ray-cast visibility, within the time cap; Southwell is not run past the "
      "size where it missed the cap. Memory: what the row added to the process's peak resident "
      "set (so a row smaller than an earlier one shows 0), and the hierarchy with its links. "
      "The exponent is log(time ratio) / log(triangle ratio) against the row of the same "
      "method one size down (1 is linear; n log n shows as a little over 1).\n\n"
      "| method | triangles | elements | patches | links | mesh s | solve s | unshot | "
      "hierarchy MB | peak RSS growth MB | time exponent |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|\n";
  char line[512];
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ScaleRow& r = rows[i];
    std::string exponent = "";
    for (std::size_t j = i; j-- > 0;) {
      if (rows[j].method != r.method) continue;
      const double t = (r.mesh_seconds + r.solve_seconds) /
                       std::max(1e-9, rows[j].mesh_seconds + rows[j].solve_seconds);
      char text[32];
      std::snprintf(text, sizeof text, "%.2f",
                    std::log(t) / std::log(static_cast<double>(r.triangles) / rows[j].triangles));
      exponent = text;
      break;
    }
    std::snprintf(line, sizeof line,
                  "| %s | %zu | %zu | %zu | %zu | %.2f | %.2f | %.2f %%%s | %.1f | %.1f | %s |\n",
                  r.method.c_str(), r.triangles, r.elements, r.patches, r.links, r.mesh_seconds,
                  r.solve_seconds, 100.0 * r.unshot_fraction, r.converged ? "" : " (time cap)",
                  r.solver_bytes / 1048576.0, r.rss_growth_bytes / 1048576.0, exponent.c_str());
    md += line;
  }
  return md + "\n";
}

}  // namespace radlab
