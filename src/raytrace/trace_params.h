#pragma once

#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

namespace radlab {

// Where the Whitted tracer's diffuse term comes from.
enum class DiffuseMode {
  radiosity,  // direct light by shadow rays + the field's indirect radiance (two-pass)
  gouraud,    // the field's value alone: the radiosity solution as it is, mesh and all
  direct,     // direct light by shadow rays + ρ × ambient; no field
  // Direct light by shadow rays + a final gather: cosine-weighted rays that, where they land,
  // add that point's direct light (one more shadow ray) and the field's indirect radiance.
  // The mesh's errors (light leaks, blurred contact shadows) then reach the image only after
  // a bounce, averaged over the hemisphere, so the image approaches the path-traced answer
  // at far fewer rays (Reichert 1992; Cohen & Wallace §9.3).
  gather,
};

const char* diffuse_mode_name(DiffuseMode mode);
bool parse_diffuse_mode(const std::string& text, DiffuseMode* mode);

struct TraceParams {
  int spp = 1;  // samples per pixel (whole-image renders; the progressive trace adds 1 a pass)
  int max_depth = 8;         // Whitted: specular bounces; path tracer: path vertices
  float min_weight = 0.01f;  // Whitted: a ray whose weight falls below this is not traced
  DiffuseMode diffuse = DiffuseMode::radiosity;
  // Stratified shadow samples per emissive triangle and camera sample (Whitted): a k × k grid,
  // k = ceil(sqrt(n)), over the triangle, jittered and rotated per pixel sample.
  int light_samples = 4;
  // DiffuseMode::gather: final-gather rays per camera sample, stratified over a k × k grid of
  // the cosine-weighted hemisphere, k = ceil(sqrt(n)).
  int gather_rays = 1;
  std::uint32_t seed = 0;
  // DiffuseMode::direct: a radiance that every diffuse surface reflects times ρ, standing in
  // for the missing interreflection (TraceScene::default_ambient is a fair value).
  glm::vec3 ambient{0.0f};
};

}  // namespace radlab
