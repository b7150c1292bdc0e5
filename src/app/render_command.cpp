#include "app/render_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "app/pipeline/radiosity_pipeline.h"
#include "app/pipeline/scene_setup.h"
#include "app/pipeline/time_budget.h"
#include "app/render_compare.h"
#include "app/render_gouraud.h"
#include "app/render_traced.h"
#include "core/display_transform.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/stopwatch.h"
#include "core/thread_pool.h"
#include "gl/gl_context.h"
#include "gl/headless_renderer.h"
#include "scene/camera.h"

namespace radlab {
namespace {

// The traced views, written (and compared where --compare asks).
int render_traced_view(const Scene& scene, const Camera& camera, const RenderOptions& options,
                       std::chrono::steady_clock::time_point started) {
  ImageFormat format;
  image_format_from_path(options.output, &format);  // checked when parsing
  const Image radiance = render_traced(scene, camera, options, started);
  // The display transform only where a display value is wanted (a PNG, a comparison).
  const bool wants_display = format == ImageFormat::png || !options.compare.empty();
  const Image8 display = wants_display ? to_display(radiance, options.display) : Image8{};
  if (format == ImageFormat::png)
    write_png(options.output, display);
  else
    write_linear_image(options.output, radiance);
  std::printf("wrote %s (%dx%d, %s, camera '%s')\n", options.output.c_str(), options.width,
              options.height, render_mode_name(options.mode), camera.name.c_str());
  if (!options.compare.empty()) return compare_with_reference(options, display);
  return 0;
}

}  // namespace

int run_render(const RenderOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  // The GL views' renderer is made on another thread (HeadlessRendererPreload): the context,
  // which opens Mesa's and LLVM's libraries, and its shaders compiled for every pass, beside
  // the load and the solve rather than after them; where the time limit picks the view, once it
  // has. The whole process at --time-limit 0.25, 6 runs each, median wall: the Cornell box
  // 0.181 -> 0.158 s, the teapot box 0.235 -> 0.200 s (the library alone opened there before).
  auto draws_with_gl = [](RenderMode mode) {
    return mode == RenderMode::radiosity || mode == RenderMode::albedo;
  };
  // The thread pool first: its start opens libraries too, which would wait for the preload's.
  start_thread_pool();
  std::optional<HeadlessRendererPreload> gl_preload;
  if (!options.mode_from_time_limit && draws_with_gl(options.mode) &&
      !frame_by_rays(options, options.mode, nullptr))
    gl_preload.emplace();
  Scene scene = load_scene_for_command(options.scene, options.max_triangles);
  // A textured scene the rays were asked for: GL draws it after all.
  if (!options.mode_from_time_limit && draws_with_gl(options.mode) && !gl_preload &&
      !frame_by_rays(options, options.mode, &scene))
    gl_preload.emplace();
  // The albedo view shows no light at all: no note for it.
  apply_sky_options(&scene, options.sky, options.mode == RenderMode::albedo);
  const Camera camera = choose_camera(scene, options.camera);
  RenderOptions chosen = options;
  double drawn_estimate = -1.0;  // the meshing's estimate of the triangles drawn, once known
  const double limit = options.radiosity.stop.time_limit_s;
  std::string view;  // the view the time limit chose, for the log
  if (options.mode_from_time_limit) {
    const bool light_in_view =
        emitter_in_view(scene, frame_view_projection(scene, camera, options));
    const bool model = is_model(scene);
    chosen.mode = view_for_time_limit(light_in_view, limit, model);
    const bool radiosity_fits = radiosity_fits_time_limit(scene, limit);
    if (!radiosity_fits) chosen.mode = RenderMode::pathtrace;
    if (draws_with_gl(chosen.mode) && !frame_by_rays(chosen, chosen.mode, &scene))
      gl_preload.emplace();
    if (!radiosity_fits) {
      char why[128];
      std::snprintf(why, sizeof why,
                    "the path tracer's view (the radiosity mesh alone would take about %.2g s), ",
                    predicted_coarsest_mesh_seconds(scene));
      view = why;
    } else if (chosen.mode == RenderMode::raytrace) {
      char why[64];
      if (limit >= kTracedViewFromSeconds)
        std::snprintf(why, sizeof why, "from %g s", kTracedViewFromSeconds);
      else if (model && light_in_view)
        std::snprintf(why, sizeof why, "from %g s on a model", kModelTracedViewFromSeconds);
      else
        std::snprintf(why, sizeof why, "no emitter in view");
      view = std::string("the ray-traced view (") + why + "), ";
    }
  }
  if (!options.mode_from_time_limit && options.quality_from_time_limit &&
      chosen.mode == RenderMode::radiosity && !radiosity_fits_time_limit(scene, limit)) {
    std::fprintf(stderr,
                 "warning: %s: the radiosity mesh alone would take about %.2g s of --time-limit "
                 "%g (--mode pathtrace keeps to it)\n",
                 scene.source.c_str(), predicted_coarsest_mesh_seconds(scene), limit);
  }
  if (chosen.quality_from_time_limit && chosen.mode != RenderMode::albedo) {
    const std::string choice =
        choose_for_time_limit(scene, chosen.mode, limit, &chosen.radiosity, &chosen.trace,
                              options.diffuse_from_time_limit, options.gather_rays_from_time_limit,
                              options.overshooting_from_time_limit);
    // The Gouraud view antialiased as the references are (16 × 16 box-filtered samples, as
    // large as GL allows), which costs a little of the budget and is worth most of the error.
    if (chosen.mode == RenderMode::radiosity && options.supersample == 1) {
      drawn_estimate = drawn_triangles_estimate(scene, chosen.radiosity.meshing);
      chosen.supersample = supersample_for_time_limit(
          drawn_estimate, limit, options.width, options.height,
          frame_by_rays(chosen, chosen.mode, &scene) ? FrameRenderer::embree
                                                     : FrameRenderer::opengl);
      chosen.supersample_from_time_limit = true;
    }
    std::printf("time limit %.3g s: %s%s", limit, view.c_str(), choice.c_str());
    if (chosen.supersample > 1)
      std::printf(", %dx%d samples a pixel", chosen.supersample, chosen.supersample);
    std::printf("\n");
  }
  if (chosen.mode == RenderMode::raytrace || chosen.mode == RenderMode::pathtrace)
    return render_traced_view(scene, camera, chosen, started);
  return render_gouraud(scene, camera, chosen, started, drawn_estimate,
                        gl_preload ? &*gl_preload : nullptr);
}

}  // namespace radlab
