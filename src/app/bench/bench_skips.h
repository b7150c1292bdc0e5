#pragma once

#include <string>

#include "app/cli_options.h"

namespace radlab {

// "Skip what a scene doesn't need", measured (issue 7), on one scene (the Cornell box):
//  - a closed, unlit box hidden inside the tall block: the solve time with it against without;
//  - the ray tracer's rays by kind, on the scene and on its mirror-and-glass sibling, and the
//    shadow rays that lights behind the surface did not cost;
//  - a camera move (one redraw) against a re-solve;
//  - a material edit continued against a solve started over;
//  - Jacobi's cached form factors against recomputing them every sweep.
// Returns the report's Markdown section; `path` must load (the bench has loaded it before).
std::string bench_skips_report(const std::string& path, const BenchOptions& options);

}  // namespace radlab
