#pragma once

#include <limits>
#include <string>
#include <vector>

#include "app/bench/bench_runs.h"

namespace radlab {

// What a table shows where nothing was measured.
inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();
// `v` in printf's `format`, or "-" where it was not measured (NaN).
std::string formatted_or_dash(const char* format, double v);

// What `radlab bench` writes of its error-against-time suite.

// DIR/results.csv: one row per measurement.
std::string bench_results_csv(const std::vector<BenchPoint>& points);

// The report's section for one scene: the truth it was measured against, the Pareto front
// (the best error reachable within each time budget, and how), the goals, and a table of
// every configuration's best point.
std::string bench_scene_report(const std::string& scene, const std::string& truth,
                               const std::vector<BenchPoint>& points);

// DIR/error_vs_time.png, a log–log plot per scene and family, drawn by gnuplot (Debian's
// gnuplot-nox). Returns false, with the reason in `why`, when gnuplot is missing or fails;
// its data and script stay in DIR either way.
bool plot_error_vs_time(const std::string& dir, const std::vector<BenchPoint>& points,
                        std::string* why);

// The error a point is judged by: display-referred image error where there is a reference,
// else the analytic surface error.
double headline_error(const BenchPoint& p);

}  // namespace radlab
