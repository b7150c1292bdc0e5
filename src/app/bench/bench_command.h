#pragma once

#include "app/cli_options.h"

namespace radlab {

// `radlab bench`: speed (and, as suites are added, error) measurements written to --out.
// Returns the exit code; throws Error.
int run_bench(const BenchOptions& options);

}  // namespace radlab
