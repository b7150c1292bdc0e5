#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <glm/vec3.hpp>

#include "app/sky_options.h"
#include "core/display_transform.h"
#include "core/image_compare.h"
#include "radiosity/meshing/adaptive_mesh.h"
#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/solvers/solve_run.h"
#include "radiosity/solvers/solver.h"
#include "raytrace/trace_params.h"
#include "raytrace/tracers/gouraud_frame.h"
#include "scene/gltf/gltf_loader.h"

namespace radlab {

// One options struct per command, all filled by parse_command_line() and nowhere else.
// The command line is a contract that scripts rely on: extend it, never rename.

// Which camera to render through: a named glTF camera, an explicit eye/target, or the default
// (the scene's first camera, else one that frames the scene).
struct CameraOptions {
  std::string name;
  std::optional<glm::vec3> eye;
  std::optional<glm::vec3> target;
  std::optional<float> fov_degrees;  // vertical
};

enum class RenderMode { radiosity, raytrace, pathtrace, albedo };

enum class FormFactorMethod { hemicube, raycast, analytic };

// How `solve` and `render --mode radiosity` solve: meshing, form factors, solver, stopping.
struct RadiosityOptions {
  MeshingParams meshing;
  FormFactorMethod form_factors = FormFactorMethod::hemicube;
  int shadow_rays = 16;
  int hemicube_resolution = 256;
  bool hemicube_jitter = false;
  SolverParams solver;
  StopCriteria stop;
  bool ambient = true;
  std::size_t matrix_memory_budget = std::size_t{4} << 30;  // Jacobi, Gauss–Seidel, direct
  std::size_t max_elements = 4'000'000;                     // about 1 GB of mesh
  bool adaptive = false;  // solve, refine where the radiosity varies, solve again
  RefinementParams refinement;
  // Final gathering at the vertices for display (app/pipeline/radiosity_field.h): rays a vertex; 0
  // off.
  int vertex_gather_rays = 0;
  // ... and the stratified shadow samples an area light of its direct light at each vertex.
  int vertex_gather_light_samples = 64;
  // Not an option: under render --time-limit, as many more rays a vertex as the time left
  // allows, up to this many (VertexGatherParams::most_gather_rays; 0: none more).
  int vertex_gather_most_rays = 0;
  // Not an option either: under render --time-limit, where the planned rays were too few for
  // the row's passes, the passes that the gather's pilot may still find rays for (0: none
  // more; app/pipeline/radiosity_field.h).
  int vertex_gather_most_passes = 0;
  bool vertex_gather_filter = true;  // --gather-filter (radiosity/gather_filter.h)
  // --pixel-direct: render's Gouraud view of a vertex gather works the area lights' direct
  // light out per pixel, their visible share interpolated (DisplayMesh::light_weight).
  bool vertex_gather_pixel_direct = true;
  // --pixel-shadows: with it, their visible share too, ray-traced at each pixel's centre
  // (raytrace/pixel_light_shares.h) from --pixel-shadow-samples stratified samples a light.
  bool vertex_gather_pixel_shadows = true;
  int pixel_shadow_samples = 64;
  // --gather-passes: the vertex gather's passes; each after the first gathers the indirect
  // light again over the last one's vertex values (app/pipeline/radiosity_field.h).
  int vertex_gather_passes = 2;
  // --split-across-geometry: cut the elements that other geometry cuts (a box on the floor, a
  // partition under the ceiling) along its faces before solving, in four where none is found
  // (radiosity/meshing/elements_across_geometry.h).
  bool split_across_geometry = false;
  // Not an option: with it, the patches those elements belong to shoot from each of their
  // elements, the uncut ones' too (under render --time-limit, the coarse patches' row;
  // time_budget.cpp).
  bool crossed_patches_by_element = false;
};

const char* form_factor_method_name(FormFactorMethod method);

struct ViewOptions {
  std::string scene;
  CameraOptions camera;
  int width = 1024;
  int height = 768;
  DisplaySettings display;
  RadiosityOptions radiosity;
  // --sky, --sky-radiance, --sun: for the scene and every scene opened later.
  SkyOptions sky;
  int frames = 0;                 // quit after this many frames (0: run until closed); for tests
  bool until_converged = false;   // with frames: keep going until the solve has converged
  std::string screenshot;         // write the last frame here on exit
  std::string window_screenshot;  // ... and the whole window, panels included
  bool hide_panels = false;
  bool step_comparison = false;   // start computing the comparison strip, its panel open
  bool raytraced = false;         // start in the ray-traced view (the R key)
  std::vector<std::string> open;  // scenes to open after the first frame, as if dropped
  std::size_t max_triangles = GltfLoadLimits{}.max_triangles;  // --max-triangles
  std::string edges = "none";                                  // none|patches|elements
};

struct RenderOptions {
  std::string scene;
  std::string output;
  CameraOptions camera;
  int width = 512;
  int height = 512;
  RenderMode mode = RenderMode::radiosity;
  RadiosityOptions radiosity;
  SkyOptions sky;  // --sky, --sky-radiance, --sun
  // --mode raytrace|pathtrace: --spp, --max-depth (pathtrace: unbounded unless given; Russian
  // roulette ends paths), --min-weight, --diffuse, --light-samples, --seed.
  TraceParams trace;
  DisplaySettings display;
  std::string compare;  // reference image, .png or .exr/.pfm
  CompareSettings compare_settings;
  std::size_t max_triangles = GltfLoadLimits{}.max_triangles;  // --max-triangles
  // --time-limit given and no quality option (mesh, form factors, method, tolerance, steps,
  // spp): render picks what to spend the time on (app/pipeline/time_budget.h).
  bool quality_from_time_limit = false;
  double time_limit_s = 0.0;  // --time-limit: the whole render, load to image (0: none)
  int supersample = 1;        // radiosity, albedo: n × n samples a pixel, box-filtered
  // --emitter-edge-samples: the pixels round the emitters drawn again at n × n samples
  // (radiosity, albedo; 0: not, unless --time-limit chooses them).
  int emitter_edge_supersample = 0;
  // --frame-renderer: what draws the radiosity view, OpenGL or camera rays (Embree); empty: GL,
  // or under --time-limit the rays wherever they draw the scene (no textures).
  std::optional<FrameRenderer> frame_renderer;
  // Not an option: render's time-limit chooser picked `supersample` (no --supersample given), so
  // it may pick again from what the gather leaves.
  bool supersample_from_time_limit = false;
  // Not an option: no --diffuse given, so under --time-limit raytrace's chooser picks it.
  bool diffuse_from_time_limit = false;
  // Not an option: no --gather-rays given, so under --time-limit the chooser picks them too.
  bool gather_rays_from_time_limit = false;
  // Not an option: no --overshooting given, so under --time-limit the chooser may turn it on.
  bool overshooting_from_time_limit = false;
  // Not an option: neither --irradiance-cache nor --visibility-samples given, so under
  // --time-limit the traced view makes a cache (and takes more camera rays a pass) where its
  // first pass says the passes would leave few gather rays a pixel (app/render_traced.cpp).
  bool cache_from_time_limit = false;
  // Not an option: quality_from_time_limit, and neither --mode nor an option only one view
  // reads (--supersample, --emitter-edge-samples, --diffuse, --light-samples, --gather-rays,
  // --max-depth, --min-weight) was given, and no --compare (a screenshot test keeps the view its
  // reference was made with): the time-limit chooser picks the view too (view_for_time_limit in
  // app/pipeline/time_budget.h).
  bool mode_from_time_limit = false;
};

struct SolveOptions {
  std::string scene;
  std::string report;       // OUT.json
  std::string export_path;  // OUT.glb or OUT.gltf: the meshed scene with baked COLOR_0
  RadiosityOptions radiosity;
  SkyOptions sky;  // --sky, --sky-radiance, --sun

  std::size_t max_triangles = GltfLoadLimits{}.max_triangles;  // --max-triangles
};

struct BenchOptions {
  std::vector<std::string> scenes;  // default: the Cornell box
  std::string out;                  // DIR for results
  int shots = 40;                   // hemicube shots timed per configuration
  // The error-against-time suite.
  bool quick = false;        // a small grid, for tests and smoke runs
  int size = 128;            // images size × size, as the reference
  std::string reference;     // a reference image for every scene given
  int reference_spp = 1024;  // when the path tracer has to make one
  bool regenerate_reference = false;
  double time_cap = 60.0;                                      // seconds per configuration at most
  std::size_t max_triangles = GltfLoadLimits{}.max_triangles;  // --max-triangles
};

// `radlab generate KIND -o OUT`: a generated test scene (scene/procedural/procedural_scenes.h) as
// glTF.
struct GenerateOptions {
  std::string kind;    // sphere-box, teapot-box, furnished-room or object-grid
  std::string output;  // OUT.glb or OUT.gltf
  // --detail: sphere-box segments, teapot-box tessellation, furnished-room detail; 0: default.
  int detail = 0;
  std::size_t triangles = 1'000'000;  // --triangles: object-grid's target
};

struct ParsedCommandLine {
  std::variant<std::monostate, ViewOptions, RenderOptions, SolveOptions, BenchOptions,
               GenerateOptions>
      command;
  int exit_code = 0;   // meaningful when command is monostate: help/version (0), usage (2)
  std::string output;  // what to print for help, version or a usage error
};

ParsedCommandLine parse_command_line(int argc, const char* const* argv);

const char* render_mode_name(RenderMode mode);

}  // namespace radlab
