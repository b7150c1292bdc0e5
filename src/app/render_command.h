#pragma once

#include "app/cli_options.h"

namespace radlab {

// `radlab render`: load, render headless, write OUT, optionally compare with a reference.
// Returns the process exit code (0, or 3 when --compare finds a difference); throws Error.
int run_render(const RenderOptions& options);

}  // namespace radlab
