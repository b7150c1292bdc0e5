#pragma once

// The option groups several commands share (image and camera, radiosity, ray tracing, load
// limits): each a struct of the raw strings CLI11 fills, an add_ that declares the options and a
// finish_ that checks and converts them after parsing, so that every message has the same form.
// parse_command_line (cli_options.cpp) puts them together per command.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "app/cli_options.h"

namespace CLI {
class App;
}

namespace radlab {

// "X,Y,Z" of finite numbers.
bool parse_vec3(const std::string& text, glm::vec3* out);
// "WxH", 1 <= W, H <= 8192.
bool parse_size(const std::string& text, int* width, int* height);
// "on" or "off".
bool parse_on_off(const std::string& text, bool* out);

// Raw strings from CLI11, checked and converted after parsing so that every message has the
// same form.
struct CommonStrings {
  std::string size, eye, target, tone_map;
  std::optional<float> fov;
  float exposure = 0.0f;
};

void add_common(CLI::App* app, CommonStrings* s, CameraOptions* camera, bool with_size);
// Returns an error message, or empty when all is well (as every finish_ does).
std::string finish_common(const CommonStrings& s, CameraOptions* camera, DisplaySettings* display,
                          int* width, int* height);

// Raw strings for the radiosity options, checked after parsing.
struct RadiosityStrings {
  std::string method, form_factors, ambient, overshooting;
  std::optional<float> patch_size;
  std::optional<int> elements_per_patch, shadow_rays, steps, hemicube_res;
  bool hemicube_jitter = false;
  std::optional<double> tolerance, time_limit;
  bool adaptive = false, split_across_geometry = false;
  std::optional<float> adaptive_threshold;
  std::optional<int> vertex_gather, gather_passes;
  std::string gather_filter, pixel_direct, pixel_shadows;
  std::optional<int> pixel_shadow_samples;
  std::optional<long long> max_elements;
  std::optional<double> max_matrix_gib;
  std::optional<double> hierarchical_threshold;
  std::optional<int> link_rays;
  std::optional<int> sky_rays;
};

void add_radiosity(CLI::App* app, RadiosityStrings* s);
std::string finish_radiosity(const RadiosityStrings& s, RadiosityOptions* o);

// --max-triangles, for every command that loads a scene but the viewer (whose loading belongs
// to view_command.cpp): the loader refuses a scene of more triangles, before meshing it.
void add_load_limits(CLI::App* app, std::size_t* max_triangles);

// Raw strings for the ray-tracing options (render --mode raytrace|pathtrace).
struct TraceStrings {
  std::string diffuse;
  std::optional<int> spp, max_depth, light_samples, gather_rays, irradiance_cache,
      visibility_samples;
  std::optional<float> min_weight;
  std::optional<std::uint32_t> seed;
};

void add_trace(CLI::App* app, TraceStrings* s);
std::string finish_trace(const TraceStrings& s, RenderMode mode, TraceParams* t);

}  // namespace radlab
