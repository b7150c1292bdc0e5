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
  // Whitted: at a camera ray's own hit, those points are instead the pixel's next k² of a Sobol
  // (0, 2)-sequence that runs on through its passes (whitted_direct_light's across_passes):
  // a penumbra's pixel then converges as one grid of k² × passes points would. The furnished
  // room traced at fixed settings (5 passes of 4 camera rays, two seeds): the noise 3.56 ->
  // 3.44 %, at 20 passes 1.95 -> 1.84 %. false: jittered anew each pass, as before.
  bool light_samples_across_passes = true;
  // DiffuseMode::gather: final-gather rays per camera sample, n points of a Sobol (0, 2)
  // sequence over the cosine-weighted hemisphere that runs on through the pixel's passes, so
  // that a pixel's gather directions are stratified however many passes it takes (n is
  // rounded up to a square, k = ceil(sqrt(n))).
  int gather_rays = 1;
  // DiffuseMode::gather: the field holds all that each point reflects (gathered vertex totals
  // less emission, app/pipeline/radiosity_field.h), so a gather ray reads it where it lands and
  // casts no shadow ray there. The field's shadows are then blurred, but a bounce away, and
  // the shadow rays' noise is gone.
  bool gather_reads_field_total = false;
  // DiffuseMode::gather: gather rays a record of an irradiance cache over the camera's first
  // hits (raytrace/tracers/first_gather_cache.h), made before the passes; 0: none, each camera
  // sample gathers for itself.
  int irradiance_cache_rays = 0;
  // Whitted: camera rays a pixel and pass, shaded once for each thing among them the pixel
  // shows (render_pass): a pixel's edges converge that many times as fast for the price of
  // camera rays, where the shading is cheap (the irradiance cache's look-ups).
  int visibility_samples = 1;
  std::uint32_t seed = 0;
  // DiffuseMode::direct: a radiance that every diffuse surface reflects times ρ, standing in
  // for the missing interreflection (TraceScene::default_ambient is a fair value).
  glm::vec3 ambient{0.0f};
};

}  // namespace radlab
