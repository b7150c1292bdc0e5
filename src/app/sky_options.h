#pragma once

#include <optional>
#include <string>

#include "scene/scene.h"
#include "scene/sky.h"

namespace CLI {
class App;
}

namespace radlab {

// --sky, --sky-radiance and --sun (solve, render, view): the light from outside a scene
// (scene/sky.h), asked for on the command line and settled per scene by resolve_sky().
struct SkyOptions {
  std::optional<SkyModel> model;  // --sky; none given: uniform for a scene that has no light
  float zenith_radiance = 0.0f;   // --sky-radiance; 0: the model's default
  Sun sun;                        // --sun AZIMUTH,ELEVATION[,IRRADIANCE]
};

// Raw strings from CLI11, checked after parsing (cli_options.cpp registers and finishes them).
struct SkyStrings {
  std::string sky, sun;
  std::optional<float> radiance;
};
void add_sky_options(CLI::App* app, SkyStrings* strings);
// Returns a usage error, or empty when all is well.
std::string finish_sky_options(const SkyStrings& strings, SkyOptions* options);

// Whether the scene has light of its own: an emitting surface or a glTF light.
bool scene_has_light(const Scene& scene);

// The sky the options give this scene: the model asked for, else a uniform sky where the
// scene has no light of its own (else none). `note`, if given, is set to a one-line note when
// the sky was turned on that way, else cleared.
Sky resolve_sky(const Scene& scene, const SkyOptions& options, std::string* note = nullptr);

}  // namespace radlab
