#pragma once

#include "app/cli_options.h"

namespace radlab {

// `radlab view`: the interactive window. Returns the exit code; throws Error when the scene
// cannot be loaded or no window can be opened.
int run_view(const ViewOptions& options);

}  // namespace radlab
