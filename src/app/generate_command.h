#pragma once

#include "app/cli_options.h"
#include "scene/scene.h"

namespace radlab {

// The scene `radlab generate` writes for these options (scene/procedural/procedural_scenes.h).
Scene generate_scene(const GenerateOptions& options);

// `radlab generate KIND -o OUT`: builds the scene, writes it as .glb or .gltf and prints one
// line saying what it wrote. Returns the exit code; throws Error when the file cannot be written.
int run_generate(const GenerateOptions& options);

}  // namespace radlab
