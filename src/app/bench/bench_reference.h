#pragma once

#include <string>

#include "app/bench/bench_runs.h"
#include "app/cli_options.h"
#include "scene/scene.h"

namespace radlab {

// The truth `radlab bench` measures a scene against. Surfaces with a closed-form answer in
// their glTF extras make the scene analytic. Otherwise a reference image: --reference FILE,
// else the one cached beside the scene (SCENE_DIR/STEM.ref-SIZE.exr, described by
// STEM.ref-SIZE.json), else one path-traced now at --reference-spp and written to the output
// folder (or, with --regenerate-reference, beside the scene, replacing the cached one).
BenchTruth find_bench_truth(const std::string& path, const Scene& scene,
                            const BenchOptions& options);

}  // namespace radlab
