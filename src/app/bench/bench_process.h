#pragma once

#include <string>
#include <vector>

namespace radlab {

// Runs this very program with `args` (e.g. {"render", "scene.glb", "-o", "x.png"}), as a user's
// shell would, its stdout to `stdout_path` (empty: /dev/null) and its stderr to /dev/null (the
// child's chatter would break the bench's progress line). Its wall time in seconds, or a
// negative number when it could not start or failed.
double run_radlab_process(const std::vector<std::string>& args,
                          const std::string& stdout_path = "");

}  // namespace radlab
