#include "app/render_gouraud.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>

#include "app/pipeline/pixel_light_choice.h"
#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "app/pipeline/time_budget.h"
#include "app/render_compare.h"
#include "core/display_transform.h"
#include "core/image_io.h"
#include "core/stopwatch.h"
#include "gl/headless_renderer.h"
#include "radiosity/display_textures.h"
#include "radiosity/radiosity_result.h"
#include "raytrace/pixel_light_shares.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/gouraud_frame.h"
#include "raytrace/tracers/tile_renderer.h"
#include "scene/albedo_mesh.h"
#include "scene/emitter_footprint.h"

namespace radlab {

glm::mat4 frame_view_projection(const Scene& scene, const Camera& camera,
                                const RenderOptions& options) {
  const float aspect = static_cast<float>(options.width) / static_cast<float>(options.height);
  return projection_matrix(camera, aspect, scene_bounds(scene)) * view_matrix(camera);
}

bool frame_by_rays(const RenderOptions& options, RenderMode mode, const Scene* scene) {
  if (mode != RenderMode::radiosity) return false;
  const bool asked = options.frame_renderer
                         ? *options.frame_renderer == FrameRenderer::embree
                         : options.quality_from_time_limit && options.time_limit_s > 0.0;
  return asked && (!scene || scene->textures.empty());
}

int render_gouraud(const Scene& scene, const Camera& camera, const RenderOptions& options,
                   std::chrono::steady_clock::time_point started, double drawn_estimate,
                   HeadlessRendererPreload* gl_preload) {
  ImageFormat format;
  image_format_from_path(options.output, &format);  // checked when parsing
  DisplayMesh mesh;
  ShadingSettings shading;
  // What the time limit's plan prices the frame at (the mesh decides at the end: a textured
  // one is GL's whatever was asked).
  const FrameRenderer frame_renderer =
      frame_by_rays(options, options.mode, &scene) ? FrameRenderer::embree : FrameRenderer::opengl;
  int supersample = options.supersample;
  // Where the time went, for `--time-limit` (the bench fits time_budget's cost model to it).
  const double loaded_at = seconds_since(started);
  double mesh_seconds = 0.0, solve_seconds = 0.0, gather_seconds = 0.0;
  Refinement refinement;
  long long refine_pixels = 0;
  double refine_reserve = 0.0;  // seconds the refinement is predicted to take
  double light_reserve = 0.0;   // and the per-pixel direct light's correction
  PixelShares shares;           // the area lights' visible share per pixel, where traced
  const double time_limit = options.quality_from_time_limit ? options.time_limit_s : 0.0;
  // The triangles the render will draw, which its cost follows: estimated from the meshing
  // until the solve has made them (the estimate walks every surface: the furnished room's
  // 35 700 take 6 ms, so only where the edges' reserve needs it, and once).
  double drawn = options.mode == RenderMode::albedo ? static_cast<double>(triangle_count(scene))
                                                    : drawn_estimate;
  // The emitters' edges drawn again at many more samples than the frame (Renderer::refine):
  // there one pixel's coverage decides whether it shows white, and with it most of the
  // display-referred error (the Cornell box at fixed settings: 6.3 % at 4 × 4 samples a
  // pixel, 4.1 % at 8 × 8, 2.1 % at 12 × 12). Their cost is kept back from the gather.
  if ((time_limit > 0.0 && options.supersample_from_time_limit) ||
      options.emitter_edge_supersample > 0) {
    refinement.rects = emitter_pixel_rects(scene, frame_view_projection(scene, camera, options),
                                           options.width, options.height);
    for (const PixelRect& r : refinement.rects) refine_pixels += r.area();
    // No emitter in view (or none the rectangles may hold): nothing to draw again, nor to keep
    // time back for.
    refinement.supersample = refine_pixels > 0 ? options.emitter_edge_supersample : 0;
    if (refine_pixels > 0 && drawn < 0.0)
      drawn = drawn_triangles_estimate(scene, options.radiosity.meshing);
    if (refinement.supersample == 0 && refine_pixels > 0)
      refinement.supersample = light_edge_supersample_within(
          drawn, kEdgeShareOfWhatIsLeft * (time_limit - seconds_since(started)), refine_pixels,
          supersample, frame_renderer);
    if (refinement.supersample > 0)
      refine_reserve =
          predicted_refine_seconds(drawn, refinement.supersample, refine_pixels, frame_renderer);
  }
  if (options.mode == RenderMode::albedo) {
    mesh = albedo_mesh(scene);
    shading.headlight = true;
  } else {
    const RadiosityOutcome solved = solve_radiosity(scene, options.radiosity, started);
    mesh_seconds = solved.mesh_seconds;
    solve_seconds = solved.solve_seconds;
    mesh = radiosity_display_mesh(solved.mesh, solved.shown);
    add_display_textures(scene, solved.mesh, &mesh);
    drawn = static_cast<double>(mesh.triangles.size());
    // Under --time-limit the gather takes what the solve left, less the render's share; what
    // the gather leaves in turn goes to the antialiasing (time_budget.h), so that neither
    // overruns S whatever the scene.
    const double limit = options.quality_from_time_limit ? options.time_limit_s : 0.0;
    // The frame's samples a pixel, and its emitters' edges' where the time limit chooses them,
    // in what the limit leaves now less `reserve`.
    auto frame_plan = [&](double reserve) {
      const double left =
          limit - seconds_since(started) - exit_margin_seconds(limit, frame_renderer) - reserve;
      const bool edges_chosen = refine_pixels > 0 && options.emitter_edge_supersample == 0;
      return plan_frame_within(drawn, left, supersample, edges_chosen ? refine_pixels : 0,
                               refine_reserve, options.width, options.height, frame_renderer);
    };
    if (options.radiosity.vertex_gather_rays > 0) {
      const double budget = limit > 0.0
                                ? gather_budget_for_time_limit(
                                      drawn, limit, seconds_since(started) + refine_reserve,
                                      supersample, options.width, options.height, frame_renderer)
                                : 0.0;
      if (limit > 0.0 && budget <= gather_overhead_seconds(scene, solved.mesh.positions.size()))
        std::printf("vertex gather: none (the time limit leaves no time for it)\n");
      else {
        const double gather_start = seconds_since(started);
        const bool edges_chosen = refine_pixels > 0 && options.emitter_edge_supersample == 0;
        const double after_most =
            limit > 0.0 && options.supersample_from_time_limit
                ? after_gather_most_seconds(scene, drawn, supersample,
                                            edges_chosen ? refine_pixels : 0, refine_reserve, limit,
                                            options.width, options.height, frame_renderer)
                : std::numeric_limits<double>::infinity();
        const GatheredVertices gathered =
            gathered_vertices(scene, options.radiosity, solved, budget, after_most);
        // The area lights' direct light per pixel where the renderer can, and, under a time
        // limit, where what it corrects is worth its pass; their shadows per pixel too where
        // those gain more than they cost besides (app/pipeline/pixel_light_choice.h).
        PixelLightInputs in;
        in.falloff = gathered.light_correction;
        in.with_shadows = gathered.light_correction_shadows;
        in.direct = options.radiosity.vertex_gather_pixel_direct;
        in.shadows = options.radiosity.vertex_gather_pixel_shadows;
        in.asked_samples = options.radiosity.pixel_shadow_samples;
        in.time_limit = options.quality_from_time_limit ? limit : 0.0;
        in.correction_seconds = frame_renderer == FrameRenderer::embree
                                    ? predicted_ray_light_correction_seconds(
                                          static_cast<long long>(options.width) * options.height,
                                          static_cast<int>(gathered.lights.size()))
                                    : predicted_light_correction_seconds(drawn);
        // Under the time limit, the shadows' cost on this scene and view by a pilot of theirs
        // at a quarter of the pixels (on the BVH they would take).
        const long long pixels = static_cast<long long>(options.width) * options.height;
        const int lights = static_cast<int>(gathered.lights.size());
        std::optional<TraceScene> rays;
        constexpr int kPilotSamples = 16;
        const PinholeCamera pilot_camera(camera, std::max(1, options.width / 2),
                                         std::max(1, options.height / 2));
        double pilot_seconds = 0.0;
        if (in.direct && in.shadows && in.time_limit > 0.0 && lights > 0) {
          rays.emplace(scene);
          const double pilot_start = seconds_since(started);
          PixelShareParams pilot;
          pilot.light_samples = kPilotSamples;
          pixel_light_shares(*rays, pilot_camera, pilot);
          pilot_seconds = seconds_since(started) - pilot_start;
        }
        in.shadow_seconds = [&](int samples) {
          if (rays)
            return pixel_shadow_seconds_from_pilot(
                pilot_seconds, static_cast<long long>(pilot_camera.width()) * pilot_camera.height(),
                kPilotSamples, pixels, lights, samples);
          return predicted_pixel_shadow_seconds(static_cast<double>(triangle_count(scene)), pixels,
                                                lights, samples);
        };
        if (options.supersample_from_time_limit) {
          in.frame_samples = [&](double reserve) {
            const FramePlan plan = frame_plan(reserve);
            return std::pair<int, int>(plan.supersample, plan.edge_supersample);
          };
        }
        const PixelLightChoice chosen = choose_pixel_light(in);
        if (show_gathered_vertices(gathered, chosen.direct, &mesh)) {
          light_reserve = in.time_limit > 0.0 ? chosen.correction_seconds : 0.0;
          std::printf(
              "render: the area lights' direct light per pixel (it corrects %.1f %%, %.1f %% "
              "with their shadows per pixel)\n",
              100.0 * gathered.light_correction, 100.0 * gathered.light_correction_shadows);
          if (chosen.shadows) {
            // The visible share at each pixel's centre, traced.
            const double shares_start = seconds_since(started);
            if (!rays) rays.emplace(scene);
            PixelShareParams params;
            params.light_samples = chosen.shadow_samples;
            shares = pixel_light_shares(*rays, PinholeCamera(camera, options.width, options.height),
                                        params);
            std::printf(
                "render: the area lights' shadows per pixel (%d samples a light, %.1f ms, "
                "%.1f predicted)\n",
                chosen.shadow_samples, 1e3 * (seconds_since(started) - shares_start),
                1e3 * chosen.shadow_seconds);
          }
        } else if (in.direct && !chosen.direct) {
          std::printf(
              "render: the area lights' direct light at the vertices (a correction of %.1f %% "
              "per pixel would not pay for its %.0f ms, nor %.1f %% with their shadows)\n",
              100.0 * gathered.light_correction, 1e3 * chosen.correction_seconds,
              100.0 * gathered.light_correction_shadows);
        }
        gather_seconds = seconds_since(started) - gather_start;
      }
    }
    if (limit > 0.0 && options.supersample_from_time_limit) {
      const bool edges_chosen = refine_pixels > 0 && options.emitter_edge_supersample == 0;
      const FramePlan plan = frame_plan(light_reserve);
      supersample = plan.supersample;
      if (edges_chosen) refinement.supersample = plan.edge_supersample;
      if (supersample != options.supersample)
        std::printf("render: %dx%d samples a pixel (what the time limit left)\n", supersample,
                    supersample);
      if (refinement.supersample > 0) {
        refine_reserve =
            predicted_refine_seconds(drawn, refinement.supersample, refine_pixels, frame_renderer);
        std::printf(
            "render: the emitters' edges at %dx%d samples a pixel (%lld pixels in %zu "
            "rectangles)\n",
            refinement.supersample, refinement.supersample, refine_pixels, refinement.rects.size());
      } else {
        refine_reserve = 0.0;
      }
    }
  }

  const double render_start = seconds_since(started);  // any wait for the preload included
  if (refinement.supersample == 0) refinement.rects.clear();
  const bool rays = frame_renderer == FrameRenderer::embree && gouraud_frame_draws(mesh);
  RenderedFrame frame;
  if (rays) {
    GouraudFrameParams params;
    params.supersample = supersample;
    params.refine_rects = refinement.rects;
    params.refine_supersample = refinement.supersample;
    params.shares = &shares;
    frame.radiance =
        render_gouraud_frame(mesh, PinholeCamera(camera, options.width, options.height), params);
    frame.samples = supersample * supersample;
    if (format == ImageFormat::png || !options.compare.empty())
      frame.display = to_display(frame.radiance, options.display);
  } else {
    const std::unique_ptr<HeadlessRenderer> renderer =
        gl_preload ? gl_preload->take() : std::make_unique<HeadlessRenderer>();
    // n × n samples a pixel, box-filtered on the GPU: the pixel filter of path-traced
    // references. Under --time-limit the passes stop where 1.05 S less the file's and the
    // exit's margin begins: the render's cost varies with the scene's depth complexity (the
    // occluded box draws its samples twice as slowly as the Cornell box), which
    // predicted_render_seconds does not see. Not at S itself: a cut costs far more than its
    // time (the Cornell box's light edge, white on display, wants all 16 passes' rows: 4.4 % at
    // 8 × 8 samples, 10 % when 8 of the 16 passes are drawn, 38 % with 4), and S may be
    // overrun by 10 %.
    std::optional<std::chrono::steady_clock::time_point> deadline;
    if (options.quality_from_time_limit && options.time_limit_s > 0.0) {
      const double s = options.time_limit_s;
      deadline = started + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                               std::chrono::duration<double>(1.05 * s - exit_margin_seconds(s) -
                                                             refine_reserve - light_reserve));
    }
    frame = renderer->render(mesh, camera, scene_bounds(scene), options.width, options.height,
                             shading, options.display, supersample, deadline, refinement, &shares);
  }
  const double render_seconds = seconds_since(started) - render_start;
  if (frame.samples < supersample * supersample)
    std::printf("render: %d samples a pixel of %d (the time limit cut the passes)\n", frame.samples,
                supersample * supersample);
  if (format == ImageFormat::png)
    write_png(options.output, frame.display);
  else
    write_linear_image(options.output, frame.radiance);
  std::printf("wrote %s (%dx%d, %s, camera '%s')\n", options.output.c_str(), options.width,
              options.height, render_mode_name(options.mode), camera.name.c_str());
  if (options.quality_from_time_limit) {
    // One line in a fixed form: `radlab bench` reads it (bench/bench_cost_model.cpp).
    // The render's time and prediction include the emitters' edges drawn again (0x0 on 0
    // pixels where none were); the prediction counts the triangles drawn (the last field) and
    // is the model's of the fields alone (bench_cost_model re-derives it): the per-pixel direct
    // light's pass, where drawn, is in the time but not in the prediction.
    const int edge_ss = refinement.rects.empty() ? 0 : refinement.supersample;
    const long long edge_pixels = edge_ss > 0 ? refine_pixels : 0;
    std::printf(
        "stages: load %.4f s, mesh %.4f s, solve %.4f s, gather %.4f s, render %.4f s "
        "(predicted %.4f s, %dx%d samples, %d drawn, %d triangles), total %.4f s, "
        "edges %dx%d on %lld pixels, %zu triangles drawn, frame %s\n",
        loaded_at, mesh_seconds, solve_seconds, gather_seconds, render_seconds,
        predicted_render_seconds(drawn, supersample, options.width, options.height,
                                 frame_renderer) +
            (edge_ss > 0 ? predicted_refine_seconds(drawn, edge_ss, edge_pixels, frame_renderer)
                         : 0.0),
        supersample, supersample, frame.samples, static_cast<int>(triangle_count(scene)),
        seconds_since(started), edge_ss, edge_ss, edge_pixels, mesh.triangles.size(),
        rays ? "embree" : "opengl");
  }

  if (!options.compare.empty()) return compare_with_reference(options, frame.display);
  return 0;
}

}  // namespace radlab
