#pragma once

#include <string>
#include <vector>

#include "app/cli_options.h"

namespace radlab {

// Time and memory against triangle count (the scale issue): generated grids of tessellated
// objects (scene/procedural/procedural_scenes.h) at 1k, 10k, 100k and 1M triangles (1k alone with
// --quick), solved to 1 % unshot (or residual) by Southwell (ray-cast) and by the hierarchical
// solver, each within the bench's --time-cap.
struct ScaleRow {
  std::string method;
  std::size_t triangles = 0, elements = 0, patches = 0, links = 0;
  double mesh_seconds = 0.0, solve_seconds = 0.0;
  double unshot_fraction = 0.0;
  bool converged = false;
  std::size_t solver_bytes = 0;      // the hierarchy and its links (hierarchical)
  std::size_t rss_growth_bytes = 0;  // resident memory this row added to the process's peak
};

std::vector<ScaleRow> run_scale_suite(const BenchOptions& options);

// The report's section: the table, and the growth exponent between successive sizes.
std::string scale_report(const std::vector<ScaleRow>& rows);
std::string scale_csv(const std::vector<ScaleRow>& rows);

}  // namespace radlab
