#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/load_limits.h"
#include "scene/scene.h"

namespace radlab {

// The .gltf/.glb file and each external buffer count against max_file_bytes.
using GltfLoadLimits = LoadLimits;

// Loads a .gltf (embedded or external buffers) or .glb file into world-space surfaces.
// Throws Error naming the file on anything malformed; appends one line per oddity that
// was tolerated (clamped reflectance, skipped points, dropped degenerate triangles) to warnings.
Scene load_gltf(const std::string& path, std::vector<std::string>* warnings,
                const GltfLoadLimits& limits = {});

// The same from bytes already in memory (the fuzzer's way in). `path` names them in messages,
// and external buffers are looked for beside it, inside its folder only, as for a file.
Scene load_gltf_from_memory(std::vector<unsigned char> bytes, const std::string& path,
                            std::vector<std::string>* warnings, const GltfLoadLimits& limits = {});

}  // namespace radlab
