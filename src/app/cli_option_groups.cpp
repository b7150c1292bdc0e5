#include "app/cli_option_groups.h"

#include <cmath>
#include <optional>
#include <sstream>

#include <CLI/CLI.hpp>

namespace radlab {
namespace {

// An integer option within [lo, hi] into *out where it was given; else the one-line complaint.
template <typename T>
std::string take_in_range(const std::optional<int>& given, const char* option, long long lo,
                          long long hi, T* out) {
  if (!given) return "";
  if (*given < lo || *given > hi)
    return std::string(option) + " must be between " + std::to_string(lo) + " and " +
           std::to_string(hi);
  *out = static_cast<T>(*given);
  return "";
}

}  // namespace

bool parse_vec3(const std::string& text, glm::vec3* out) {
  std::istringstream in(text);
  char c1 = 0, c2 = 0;
  float x, y, z;
  if (!(in >> x >> c1 >> y >> c2 >> z) || c1 != ',' || c2 != ',') return false;
  in >> std::ws;
  if (!in.eof()) return false;
  if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return false;
  *out = glm::vec3(x, y, z);
  return true;
}

bool parse_size(const std::string& text, int* width, int* height) {
  std::istringstream in(text);
  char x = 0;
  int w = 0, h = 0;
  if (!(in >> w >> x >> h) || (x != 'x' && x != 'X')) return false;
  in >> std::ws;
  // 8192² pixels of RGB float still fit one GL read-back (under 2^31 bytes).
  if (!in.eof() || w < 1 || h < 1 || w > 8192 || h > 8192) return false;
  *width = w;
  *height = h;
  return true;
}

void add_common(CLI::App* app, CommonStrings* s, CameraOptions* camera, bool with_size) {
  if (with_size) app->add_option("--size", s->size, "Image size WxH");
  app->add_option("--camera", camera->name, "Render through the glTF camera of this name");
  app->add_option("--eye", s->eye, "Camera position X,Y,Z (with --target)");
  app->add_option("--target", s->target, "Point the camera looks at X,Y,Z (with --eye)");
  app->add_option("--fov", s->fov, "Vertical field of view in degrees");
  app->add_option("--exposure", s->exposure, "Exposure in EV: radiance is scaled by 2^EV");
  app->add_option("--tone-map", s->tone_map, "clamp (default) or reinhard");
}

std::string finish_common(const CommonStrings& s, CameraOptions* camera, DisplaySettings* display,
                          int* width, int* height) {
  if (!s.size.empty() && !parse_size(s.size, width, height)) {
    return "--size must be WxH with 1 <= W, H <= 8192, e.g. 512x512";
  }
  if (!s.eye.empty()) {
    glm::vec3 v;
    if (!parse_vec3(s.eye, &v)) return "--eye must be X,Y,Z";
    camera->eye = v;
  }
  if (!s.target.empty()) {
    glm::vec3 v;
    if (!parse_vec3(s.target, &v)) return "--target must be X,Y,Z";
    camera->target = v;
  }
  if (camera->eye.has_value() != camera->target.has_value()) {
    return "--eye and --target go together";
  }
  if (camera->eye && !camera->name.empty()) return "--camera and --eye/--target exclude each other";
  if (camera->eye && *camera->eye == *camera->target) return "--eye and --target must differ";
  if (s.fov) {
    if (!(*s.fov > 0.0f && *s.fov < 179.0f)) return "--fov must be between 0 and 179 degrees";
    camera->fov_degrees = *s.fov;
  }
  if (!std::isfinite(s.exposure) || std::fabs(s.exposure) > 64.0f) {
    return "--exposure must be a finite EV value between -64 and 64";
  }
  display->exposure_ev = s.exposure;
  if (!s.tone_map.empty() && !parse_tone_map(s.tone_map, &display->tone_map)) {
    return "--tone-map must be clamp or reinhard";
  }
  return "";
}

void add_radiosity(CLI::App* app, RadiosityStrings* s) {
  app->add_option("--method", s->method,
                  "southwell (default), gauss-seidel, jacobi, direct or hierarchical");
  app->add_option("--hierarchical-threshold", s->hierarchical_threshold,
                  "Hierarchical: refine a link while the power it could carry wrong is over "
                  "this share of the emitted power (default 2e-5; smaller is finer)");
  app->add_option("--link-rays", s->link_rays, "Hierarchical: visibility rays a link (default 16)");
  app->add_option("--form-factors", s->form_factors,
                  "hemicube (default; OpenGL), raycast (Embree shadow rays) or analytic (no "
                  "occlusion)");
  app->add_option("--hemicube-res", s->hemicube_res,
                  "Hemicube resolution: cells across the top face, 16-1024, even (default 256)");
  app->add_flag("--hemicube-jitter", s->hemicube_jitter,
                "Rotate each hemicube about the normal at random, against aliasing");
  app->add_option("--patch-size", s->patch_size,
                  "Longest patch edge in scene units (default: a fifth of the scene's radius)");
  app->add_option("--elements-per-patch", s->elements_per_patch,
                  "Each patch is split into k x k elements (default 2)");
  app->add_option("--shadow-rays", s->shadow_rays,
                  "Ray-cast visibility samples per element and patch (default 16)");
  app->add_option("--steps", s->steps, "Stop after N shots (Southwell) or sweeps");
  app->add_option("--tolerance", s->tolerance,
                  "Stop when unshot (or residual) power / emitted power <= X (default 1e-3)");
  app->add_option("--time-limit", s->time_limit, "Stop after S seconds of the whole solve");
  app->add_option("--ambient", s->ambient, "on (default) or off: Cohen et al.'s ambient term");
  app->add_option("--overshooting", s->overshooting, "on or off (default): Southwell overshooting");
  app->add_flag("--split-across-geometry", s->split_across_geometry,
                "Before solving, cut the elements that other geometry cuts (a box on the floor, "
                "a wall under the ceiling) along its faces (in four where none is found): "
                "contact lines get elements of their own");
  app->add_flag("--adaptive", s->adaptive,
                "Adaptive meshing: solve, split the elements where the radiosity varies most, "
                "solve again");
  app->add_option("--adaptive-threshold", s->adaptive_threshold,
                  "With --adaptive: split where an element's vertices differ from it by more "
                  "than this share of its brightness (default 0.15)");
  app->add_option("--vertex-gather", s->vertex_gather,
                  "Vertex values by final gathering, N rays a vertex, with exact direct light, "
                  "instead of averaging the elements (render, solve --export, view once converged; "
                  "default 0: off)");
  app->add_option("--gather-passes", s->gather_passes,
                  "Vertex gather passes, 1-8: each after the first gathers the indirect light "
                  "again over the last pass's vertex values, where the first reads the solve's "
                  "(default 2)");
  app->add_option("--gather-filter", s->gather_filter,
                  "on (default) or off: filter the vertex gather's indirect noise across "
                  "neighbouring vertices of a surface (against blotches on flat walls)");
  app->add_option("--pixel-direct", s->pixel_direct,
                  "on (default) or off: render with --vertex-gather works the area lights' "
                  "exact unoccluded light out per pixel, times their visible share interpolated "
                  "from the vertices (up to 16 lights of up to 8 corners; more: at the vertices)");
  app->add_option("--pixel-shadows", s->pixel_shadows,
                  "on (default) or off: with --pixel-direct, the area lights' visible share too "
                  "per pixel, by shadow rays from each pixel's centre, where the vertices' "
                  "interpolated share blurs a shadow's edge over an element");
  app->add_option("--pixel-shadow-samples", s->pixel_shadow_samples,
                  "Stratified shadow samples a light at each pixel for --pixel-shadows, 1-1024 "
                  "(default 64; under --time-limit up to 256 where they fit)");
  app->add_option("--max-elements", s->max_elements,
                  "Refuse to mesh into more than N elements (default 4000000)");
  app->add_option(
      "--max-matrix-gib", s->max_matrix_gib,
      "Memory budget of the jacobi, gauss-seidel and direct matrices in GiB (default 4)");
  app->add_option("--sky-rays", s->sky_rays,
                  "Rays an element for the sky's visibility, stratified (default 64)");
}

void add_load_limits(CLI::App* app, std::size_t* max_triangles) {
  app->add_option("--max-triangles", *max_triangles,
                  "Refuse scenes of more than N triangles (default 20000000)")
      ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 32));
}

bool parse_on_off(const std::string& text, bool* out) {
  if (text == "on")
    *out = true;
  else if (text == "off")
    *out = false;
  else
    return false;
  return true;
}

std::string finish_radiosity(const RadiosityStrings& s, RadiosityOptions* o) {
  if (!s.method.empty() && !parse_solver_method(s.method, &o->solver.method)) {
    return "--method must be southwell, gauss-seidel, jacobi, direct or hierarchical";
  }
  if (s.hierarchical_threshold) {
    if (!(*s.hierarchical_threshold > 0.0 && *s.hierarchical_threshold < 1.0))
      return "--hierarchical-threshold must be > 0 and < 1";
    o->solver.hierarchical_threshold = *s.hierarchical_threshold;
  }
  if (std::string e = take_in_range(s.link_rays, "--link-rays", 1, 1024, &o->solver.link_rays);
      !e.empty())
    return e;
  if (std::string e = take_in_range(s.sky_rays, "--sky-rays", 1, 4096, &o->solver.sky_rays);
      !e.empty())
    return e;
  if (s.form_factors == "hemicube") {
    o->form_factors = FormFactorMethod::hemicube;
  } else if (s.form_factors == "analytic") {
    o->form_factors = FormFactorMethod::analytic;
  } else if (s.form_factors == "raycast") {
    o->form_factors = FormFactorMethod::raycast;
  } else if (!s.form_factors.empty()) {
    return "--form-factors must be raycast, hemicube or analytic";
  } else if (o->solver.method == SolverMethod::hierarchical) {
    // Hierarchical links cast their own rays; the hemicube would only draw the point lights.
    o->form_factors = FormFactorMethod::raycast;
  }
  if (s.patch_size) {
    if (!(*s.patch_size > 0.0f && std::isfinite(*s.patch_size))) return "--patch-size must be > 0";
    o->meshing.patch_size = *s.patch_size;
  }
  if (std::string e = take_in_range(s.elements_per_patch, "--elements-per-patch", 1, 64,
                                    &o->meshing.elements_per_patch);
      !e.empty())
    return e;
  if (s.hemicube_res) {
    if (*s.hemicube_res < 16 || *s.hemicube_res > 1024 || *s.hemicube_res % 2 != 0) {
      return "--hemicube-res must be an even number from 16 to 1024";
    }
    o->hemicube_resolution = *s.hemicube_res;
  }
  o->hemicube_jitter = s.hemicube_jitter;
  if (std::string e = take_in_range(s.shadow_rays, "--shadow-rays", 1, 4096, &o->shadow_rays);
      !e.empty())
    return e;
  if (s.steps) {
    if (*s.steps < 1) return "--steps must be at least 1";
    o->stop.max_steps = *s.steps;
  }
  if (s.tolerance) {
    if (!(*s.tolerance >= 0.0 && *s.tolerance < 1e6)) return "--tolerance must be >= 0";
    o->stop.tolerance = *s.tolerance;
  }
  if (s.time_limit) {
    if (!(*s.time_limit > 0.0 && *s.time_limit < 1e9)) return "--time-limit must be > 0 seconds";
    o->stop.time_limit_s = *s.time_limit;
  }
  if (s.max_elements) {
    if (*s.max_elements < 1 || *s.max_elements > (1ll << 32)) {
      return "--max-elements must be between 1 and 4294967296";
    }
    o->max_elements = static_cast<std::size_t>(*s.max_elements);
  }
  if (s.max_matrix_gib) {
    if (!(*s.max_matrix_gib > 0.0 && *s.max_matrix_gib <= 1 << 20)) {
      return "--max-matrix-gib must be > 0";
    }
    o->matrix_memory_budget = static_cast<std::size_t>(*s.max_matrix_gib * (1u << 30));
  }
  if (!s.ambient.empty() && !parse_on_off(s.ambient, &o->ambient))
    return "--ambient must be on or off";
  if (!s.overshooting.empty() && !parse_on_off(s.overshooting, &o->solver.overshooting)) {
    return "--overshooting must be on or off";
  }
  o->adaptive = o->adaptive || s.adaptive;
  o->split_across_geometry = o->split_across_geometry || s.split_across_geometry;
  if (o->split_across_geometry && o->adaptive)
    return "--split-across-geometry and --adaptive both split the mesh: give one";
  if (s.adaptive_threshold) {
    if (!(*s.adaptive_threshold > 0.0f && *s.adaptive_threshold < 1e6f))
      return "--adaptive-threshold must be > 0";
    o->refinement.threshold = *s.adaptive_threshold;
  }
  if (std::string e =
          take_in_range(s.vertex_gather, "--vertex-gather", 0, 65536, &o->vertex_gather_rays);
      !e.empty())
    return e;
  if (std::string e =
          take_in_range(s.gather_passes, "--gather-passes", 1, 8, &o->vertex_gather_passes);
      !e.empty())
    return e;
  if (!s.gather_filter.empty() && !parse_on_off(s.gather_filter, &o->vertex_gather_filter)) {
    return "--gather-filter must be on or off";
  }
  if (!s.pixel_direct.empty() && !parse_on_off(s.pixel_direct, &o->vertex_gather_pixel_direct)) {
    return "--pixel-direct must be on or off";
  }
  if (!s.pixel_shadows.empty() && !parse_on_off(s.pixel_shadows, &o->vertex_gather_pixel_shadows)) {
    return "--pixel-shadows must be on or off";
  }
  if (std::string e = take_in_range(s.pixel_shadow_samples, "--pixel-shadow-samples", 1, 1024,
                                    &o->pixel_shadow_samples);
      !e.empty())
    return e;
  // Jacobi and Gauss–Seidel never finish by themselves: a zero tolerance needs another stop.
  const bool gathering =
      o->solver.method == SolverMethod::jacobi || o->solver.method == SolverMethod::gauss_seidel;
  if (gathering && o->stop.tolerance <= 0.0 && o->stop.max_steps == 0 &&
      o->stop.time_limit_s <= 0.0) {
    return "--tolerance 0 with jacobi or gauss-seidel needs --steps or --time-limit";
  }
  return "";
}

void add_trace(CLI::App* app, TraceStrings* s) {
  app->add_option("--spp", s->spp, "raytrace/pathtrace: samples per pixel (default 1)");
  app->add_option("--max-depth", s->max_depth,
                  "raytrace: recursion depth (default 8); pathtrace: path length (default none)");
  app->add_option("--min-weight", s->min_weight, "raytrace: weight below which a ray stops (0.01)");
  app->add_option("--diffuse", s->diffuse,
                  "raytrace: radiosity (default; direct by shadow rays + indirect radiosity), "
                  "gouraud (the radiosity solution), direct (no solve) or gather (direct by "
                  "shadow rays + a final gather of the radiosity solution)");
  app->add_option("--light-samples", s->light_samples,
                  "raytrace: stratified shadow samples per emitting triangle (default 4)");
  app->add_option("--gather-rays", s->gather_rays,
                  "raytrace --diffuse gather: final-gather rays per camera sample (default 1)");
  app->add_option("--irradiance-cache", s->irradiance_cache,
                  "raytrace --diffuse gather: an irradiance cache over the camera's first hits, "
                  "N gather rays a record (16-4096; default 0: none; --time-limit makes one of "
                  "256 where the passes would leave few gather rays a pixel)");
  app->add_option("--visibility-samples", s->visibility_samples,
                  "raytrace: camera rays a pixel and sample, shaded once for each thing they show "
                  "(1-64; default 1; --time-limit takes 4 with an irradiance cache)");
  app->add_option("--seed", s->seed, "raytrace/pathtrace: random seed (default 0)");
}

std::string finish_trace(const TraceStrings& s, RenderMode mode, TraceParams* t) {
  if (std::string e = take_in_range(s.spp, "--spp", 1, 1 << 20, &t->spp); !e.empty()) return e;
  if (s.max_depth) {
    if (*s.max_depth < 1 || *s.max_depth > 1 << 16)
      return "--max-depth must be between 1 and 65536";
    t->max_depth = *s.max_depth;
  } else if (mode == RenderMode::pathtrace) {
    t->max_depth = 1 << 16;  // unbiased: only Russian roulette ends a path
  }
  if (s.min_weight) {
    if (!(*s.min_weight >= 0.0f && *s.min_weight <= 1.0f)) return "--min-weight must be in [0, 1]";
    t->min_weight = *s.min_weight;
  }
  if (!s.diffuse.empty() && !parse_diffuse_mode(s.diffuse, &t->diffuse))
    return "--diffuse must be radiosity, gouraud, direct or gather";
  if (std::string e = take_in_range(s.light_samples, "--light-samples", 1, 4096, &t->light_samples);
      !e.empty())
    return e;
  if (std::string e = take_in_range(s.gather_rays, "--gather-rays", 1, 4096, &t->gather_rays);
      !e.empty())
    return e;
  if (s.irradiance_cache) {
    if (*s.irradiance_cache != 0 && (*s.irradiance_cache < 16 || *s.irradiance_cache > 4096))
      return "--irradiance-cache must be 0 or between 16 and 4096";
    t->irradiance_cache_rays = *s.irradiance_cache;
  }
  if (std::string e = take_in_range(s.visibility_samples, "--visibility-samples", 1, 64,
                                    &t->visibility_samples);
      !e.empty())
    return e;
  if (s.seed) t->seed = *s.seed;
  return "";
}

}  // namespace radlab
