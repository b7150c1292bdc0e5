#pragma once

#include "app/cli_options.h"

namespace radlab {

// `radlab solve`: load, mesh, solve, write the JSON report (and the baked glTF with
// --export). Returns the exit code; throws Error.
int run_solve(const SolveOptions& options);

}  // namespace radlab
