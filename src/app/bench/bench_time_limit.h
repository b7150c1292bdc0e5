#pragma once

#include <string>
#include <vector>

#include "app/bench/bench_cost_model.h"

#include "app/bench/bench_runs.h"
#include "app/cli_options.h"

namespace radlab {

// What `radlab render SCENE --time-limit S` gives, as a user runs it (a separate process, its
// wall time from start to the written image: load, meshing and the gather included), against
// the best the scene's own front reaches within S (issue 14: within 1.25x of that error and
// 1.1 x S of wall time).
struct TimeLimitRow {
  std::string scene;
  double limit = 0.0;  // S
  double wall_seconds = 0.0;
  double error = 0.0;        // display-referred relative RMSE against the scene's reference
  double front_error = 0.0;  // the front's best error within S (NaN: nothing finishes so soon)
  bool ok = false;           // the render ran and wrote its image
  RenderStages stages;       // where its time went, as it printed it
};

// One row per scene with an image reference and per limit (0.25 ... 16 s; --quick: 0.25).
// `points` are the bench's measurements, for the fronts.
std::vector<TimeLimitRow> run_time_limit_suite(const BenchOptions& options,
                                               const std::vector<BenchPoint>& points);

// The markdown section: a table per scene and the worst error and time ratios across scenes.
std::string time_limit_report(const std::vector<TimeLimitRow>& rows);
std::string time_limit_csv(const std::vector<TimeLimitRow>& rows);

// The rows as the cost model's samples (at the bench's image size).
std::vector<CostSample> cost_samples(const std::vector<TimeLimitRow>& rows, int size);

}  // namespace radlab
