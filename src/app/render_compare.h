#pragma once

#include "app/cli_options.h"
#include "core/image.h"

namespace radlab {

// `render --compare REF`: the render's display image against the reference's (a PNG as it is,
// a linear image through the render's own display transform). Prints the comparison; on a
// mismatch writes OUT-diff.png beside the output. Returns the command's exit status: 0 where
// they match, 3 where they differ (or differ in size). Throws Error where REF cannot be read.
int compare_with_reference(const RenderOptions& options, const Image8& image);

}  // namespace radlab
