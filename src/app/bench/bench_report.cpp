#include "app/bench/bench_report.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace radlab {
namespace {

std::string number(double x, const char* format = "%.4g") {
  if (std::isnan(x)) return "";
  char text[32];
  std::snprintf(text, sizeof text, format, x);
  return text;
}

std::string percent(double x) { return std::isnan(x) ? "-" : number(100.0 * x, "%.2f %%"); }

// Time budgets of the Pareto table, in seconds.
const double kBudgets[] = {0.01, 0.03, 0.1, 0.25, 0.5, 1, 2, 4, 8, 16, 32, 64, 128};

// The goals of issue 7 against Mitsuba 3 on these two cores (../shared/reference notes):
// 1024 spp reach 4.8 % in 4.2 s, so 5 % at least 10 × sooner means within 0.42 s.
constexpr double kMitsubaSecondsTo5 = 4.2;

std::string describe(const BenchPoint& p) {
  std::string s = p.config;
  if (p.kind != BenchKind::pathtrace) s += ", to " + number(p.tolerance);
  if (p.spp > 0) s += ", " + std::to_string(p.spp) + " spp";
  return s;
}

// Adaptive meshing against uniform meshes: for each adaptive point, the elements a uniform
// mesh of the same kind (form factors, gather, tolerance, samples) needs for the same error,
// interpolated log–log between the uniform points that bracket it.
std::string adaptive_report(const std::vector<BenchPoint>& points) {
  std::string md;
  for (const BenchPoint& a : points) {
    if (a.kind != BenchKind::radiosity || !a.radiosity.adaptive) continue;
    const double error = headline_error(a);
    if (!(error > 0.0)) continue;
    std::vector<std::pair<double, double>> uniform;  // (error, elements)
    for (const BenchPoint& u : points) {
      if (u.kind != BenchKind::radiosity || u.radiosity.adaptive || u.tolerance != a.tolerance ||
          u.radiosity.form_factors != a.radiosity.form_factors ||
          u.radiosity.vertex_gather_rays != a.radiosity.vertex_gather_rays ||
          u.radiosity.hemicube_resolution != a.radiosity.hemicube_resolution ||
          u.radiosity.shadow_rays != a.radiosity.shadow_rays ||
          u.radiosity.solver.method != a.radiosity.solver.method ||
          u.radiosity.solver.overshooting != a.radiosity.solver.overshooting ||
          u.supersample != a.supersample || !(headline_error(u) > 0.0))
        continue;
      uniform.emplace_back(headline_error(u), static_cast<double>(u.elements));
    }
    std::sort(uniform.begin(), uniform.end());
    std::string same = "beyond the uniform meshes measured", ratio = "-";
    for (std::size_t k = 0; k + 1 < uniform.size(); ++k) {
      const auto [e0, n0] = uniform[k];
      const auto [e1, n1] = uniform[k + 1];
      if (!(e0 <= error && error <= e1) || e0 == e1) continue;
      const double t = std::log(error / e0) / std::log(e1 / e0);
      const double n = std::exp(std::log(n0) + t * (std::log(n1) - std::log(n0)));
      same = number(n, "%.0f");
      ratio = number(static_cast<double>(a.elements) / n, "%.2f");
      break;
    }
    md += "| " + a.config + ", to " + number(a.tolerance) + " | " + std::to_string(a.elements) +
          " | " + percent(error) + " | " + same + " | " + ratio + " |\n";
  }
  if (md.empty()) return md;
  return "\n### Adaptive meshing against uniform meshes (goal: the same error with half the "
         "elements or fewer)\n\n| configuration | elements | error | uniform elements for the "
         "same error | ratio |\n|---|---|---|---|---|\n" +
         md;
}

}  // namespace

std::string formatted_or_dash(const char* format, double v) {
  if (std::isnan(v)) return "-";
  char s[64];
  std::snprintf(s, sizeof s, format, v);
  return s;
}

double headline_error(const BenchPoint& p) {
  return std::isnan(p.display_error) ? p.surface_error : p.display_error;
}

std::string bench_results_csv(const std::vector<BenchPoint>& points) {
  std::string csv =
      "scene,config,family,kind,method,form_factors,hemicube_resolution,overshooting,patch_size,"
      "elements_per_patch,elements,steps,tolerance,spp,seconds,solve_seconds,image_seconds,"
      "memory_bytes,display_error,unclamped_error,surface_error,vertex_gather_rays,shadow_rays,"
      "diffuse,supersample,view_seconds\n";
  for (const BenchPoint& p : points) {
    const RadiosityOptions& o = p.radiosity;
    char row[1024];
    std::snprintf(
        row, sizeof row,
        "%s,%s,%s,%s,%s,%s,%d,%d,%.6g,%d,%zu,%d,%.6g,%d,%.4f,%.4f,%.4f,%zu,%s,%s,%s,%d,%d,%s,%d,"
        "%.4f\n",
        p.scene.c_str(), p.config.c_str(), p.family.c_str(), bench_kind_name(p.kind),
        p.kind == BenchKind::pathtrace ? "" : solver_method_name(o.solver.method),
        p.kind == BenchKind::pathtrace ? "" : form_factor_method_name(o.form_factors),
        o.hemicube_resolution, o.solver.overshooting ? 1 : 0, o.meshing.patch_size,
        o.meshing.elements_per_patch, p.elements, p.steps, p.tolerance, p.spp, p.seconds,
        p.solve_seconds, p.image_seconds, p.memory_bytes, number(p.display_error, "%.6f").c_str(),
        number(p.unclamped_error, "%.6f").c_str(), number(p.surface_error, "%.6g").c_str(),
        o.vertex_gather_rays, o.shadow_rays,
        p.kind == BenchKind::two_pass ? diffuse_mode_name(p.trace_diffuse) : "",
        p.kind == BenchKind::radiosity ? p.supersample : 0, p.view_seconds);
    csv += row;
  }
  return csv;
}

std::string bench_scene_report(const std::string& scene, const std::string& truth,
                               const std::vector<BenchPoint>& points) {
  std::string md = "## " + std::filesystem::path(scene).filename().string() + "\n\n";
  md += "Truth: " + truth + ". Error: " +
        (points.empty() || std::isnan(points.front().display_error)
             ? std::string("largest relative error of an analytic surface's mean radiance")
             : std::string("display-referred relative RMSE (both images clamped to [0, 1])")) +
        ". Time: the whole run, from loading the file to the image.\n\n";

  // The Pareto front: the best error reachable within each budget.
  md +=
      "### Best error within a time budget (the Pareto front)\n\n"
      "| budget | best error | unclamped | seconds | configuration |\n|---|---|---|---|---|\n";
  for (double budget : kBudgets) {
    const BenchPoint* best = nullptr;
    for (const BenchPoint& p : points) {
      if (p.seconds > budget || std::isnan(headline_error(p))) continue;
      if (!best || headline_error(p) < headline_error(*best)) best = &p;
    }
    if (!best) {
      md += "| " + number(budget) + " s | - | - | - | nothing finishes this soon |\n";
      continue;
    }
    md += "| " + number(budget) + " s | " + percent(headline_error(*best)) + " | " +
          percent(best->unclamped_error) + " | " + number(best->seconds, "%.3f") + " | " +
          describe(*best) + " |\n";
  }

  // The goals, where the truth is an image.
  if (!points.empty() && !std::isnan(points.front().display_error)) {
    auto fastest_below = [&](double target, bool per_view) {
      const BenchPoint* best = nullptr;
      double best_time = 0.0;
      for (const BenchPoint& p : points) {
        if (!(p.display_error <= target)) continue;
        // A 100-view fly-through: the first view as measured, then 99 more views (for the
        // Gouraud view a redraw of the mesh already on the GPU; a traced view traces again;
        // a path-traced view is a whole run).
        const double t = per_view ? p.seconds + 99.0 * p.view_seconds : p.seconds;
        if (!best || t < best_time) {
          best = &p;
          best_time = t;
        }
      }
      return std::make_pair(best, best_time);
    };
    md += "\n### Goals (against Mitsuba 3 on the same 2 cores: 5 % takes it 4.2 s a view)\n\n";
    const auto [to5, t5] = fastest_below(0.05, false);
    md += to5 ? "- 5 %: " + number(t5, "%.3f") + " s with " + describe(*to5) + ": " +
                    number(kMitsubaSecondsTo5 / t5, "%.1f") + "x sooner (goal: 10x)\n"
              : std::string("- 5 %: not reached\n");
    const auto [to2, t2] = fastest_below(0.02, false);
    md += to2 ? "- 2 %: reached in " + number(t2, "%.3f") + " s with " + describe(*to2) + "\n"
              : std::string("- 2 %: not reached\n");
    const auto [fly, tf] = fastest_below(0.05, true);
    md += fly ? "- 100-view fly-through at 5 %: " + number(tf, "%.2f") + " s with " +
                    describe(*fly) + ": " + number(100.0 * kMitsubaSecondsTo5 / tf, "%.0f") +
                    "x sooner than 100 Mitsuba renders (goal: 100x)\n"
              : std::string("- 100-view fly-through at 5 %: not reached\n");
  }

  md += adaptive_report(points);

  // Every configuration's last point.
  md +=
      "\n### Configurations (their last checkpoint)\n\n"
      "| configuration | elements | steps | seconds | memory | error | unclamped |\n"
      "|---|---|---|---|---|---|---|\n";
  std::map<std::string, const BenchPoint*> last;
  for (const BenchPoint& p : points) last[p.config] = &p;
  for (const auto& [name, p] : last) {
    md += "| " + describe(*p) + " | " + std::to_string(p->elements) + " | " +
          std::to_string(p->steps) + " | " + number(p->seconds, "%.3f") + " | " +
          number(static_cast<double>(p->memory_bytes) / (1 << 20), "%.1f MiB") + " | " +
          percent(headline_error(*p)) + " | " + percent(p->unclamped_error) + " |\n";
  }
  return md + "\n";
}

bool plot_error_vs_time(const std::string& dir, const std::vector<BenchPoint>& points,
                        std::string* why) {
  namespace fs = std::filesystem;
  // One data block per (scene, family), in time order: gnuplot's `index`.
  std::map<std::pair<std::string, std::string>, std::vector<const BenchPoint*>> series;
  for (const BenchPoint& p : points) {
    if (!std::isnan(headline_error(p)) && headline_error(p) > 0.0)
      series[{fs::path(p.scene).stem().string(), p.family}].push_back(&p);
  }
  std::ofstream data(fs::path(dir) / "error_vs_time.dat");
  std::set<std::string> scenes;
  std::vector<std::pair<std::string, std::string>> keys;
  for (auto& [key, list] : series) {
    std::sort(list.begin(), list.end(),
              [](const BenchPoint* a, const BenchPoint* b) { return a->seconds < b->seconds; });
    data << "# " << key.first << ": " << key.second << "\n";
    for (const BenchPoint* p : list)
      data << p->seconds << " " << 100.0 * headline_error(*p) << "\n";
    data << "\n\n";
    keys.push_back(key);
    scenes.insert(key.first);
  }
  data.close();
  std::ofstream gp(fs::path(dir) / "error_vs_time.gp");
  gp << "set terminal png size 1000," << 420 * std::max<std::size_t>(scenes.size(), 1) << "\n"
     << "set output 'error_vs_time.png'\n"
     << "set logscale xy\nset grid\nset key outside right top\n"
     << "set xlabel 'seconds (load to image)'\nset ylabel 'error, %'\n"
     << "set multiplot layout " << std::max<std::size_t>(scenes.size(), 1) << ",1\n";
  for (const std::string& scene : scenes) {
    gp << "set title '" << scene << "'\nplot ";
    bool first = true;
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (keys[i].first != scene) continue;
      gp << (first ? "" : ", ") << "'error_vs_time.dat' index " << i << " with linespoints title '"
         << keys[i].second << "'";
      first = false;
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  gp.close();
  // gnuplot runs in DIR on the relative names above, started without a shell, so no folder
  // name can be read as a command.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  char program[] = "gnuplot", script[] = "error_vs_time.gp";
  char* argv[] = {program, script, nullptr};
  pid_t child = -1;
  const int spawned = posix_spawnp(&child, "gnuplot", &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned == ENOENT) {
    *why = "gnuplot is not installed (apt-get install gnuplot-nox)";
    return false;
  }
  int status = 0;
  if (spawned != 0 || waitpid(child, &status, 0) < 0 || !WIFEXITED(status)) {
    *why = "gnuplot could not be run";
    return false;
  }
  if (WEXITSTATUS(status) == 127) {
    *why = "gnuplot is not installed (apt-get install gnuplot-nox)";
    return false;
  }
  if (WEXITSTATUS(status) != 0) {
    *why = "gnuplot failed on error_vs_time.gp";
    return false;
  }
  return true;
}

}  // namespace radlab
