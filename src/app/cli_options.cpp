#include "app/cli_options.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <sstream>

#include <CLI/CLI.hpp>

#include "app/cli_option_groups.h"
#include "core/image_io.h"

namespace radlab {
namespace {

constexpr const char* kFooter =
    R"(Exit codes: 0 ok; 1 a runtime problem (error: FILE: what is wrong); 2 bad usage;
3 --compare found a difference over the threshold.
Images: OUT.png is sRGB 8-bit (tone-mapped); OUT.exr and OUT.pfm hold linear radiance.)";

ParsedCommandLine usage_error(const std::string& message) {
  ParsedCommandLine result;
  result.exit_code = 2;
  result.output = "error: " + message + "\nRun 'radlab --help' for usage.";
  return result;
}

}  // namespace

const char* form_factor_method_name(FormFactorMethod method) {
  switch (method) {
    case FormFactorMethod::hemicube:
      return "hemicube";
    case FormFactorMethod::raycast:
      return "raycast";
    case FormFactorMethod::analytic:
      return "analytic";
  }
  return "?";
}

const char* render_mode_name(RenderMode mode) {
  switch (mode) {
    case RenderMode::radiosity:
      return "radiosity";
    case RenderMode::raytrace:
      return "raytrace";
    case RenderMode::pathtrace:
      return "pathtrace";
    case RenderMode::albedo:
      return "albedo";
  }
  return "?";
}

ParsedCommandLine parse_command_line(int argc, const char* const* argv) {
  CLI::App app("radlab: watch radiosity converge, and measure how fast and how well it does.",
               "radlab");
  app.footer(kFooter);
  app.set_version_flag("--version", std::string("radlab ") + RADLAB_VERSION);
  app.require_subcommand(0, 1);

  // `radlab SCENE` is `radlab view SCENE`.
  ViewOptions view;
  CommonStrings view_strings;
  app.add_option("scene", view.scene, "Scene (.gltf, .glb or .obj) for the viewer");

  CLI::App* view_cmd = app.add_subcommand("view", "Interactive viewer (the default command)");
  ViewOptions view_sub;
  CommonStrings view_sub_strings;
  view_cmd->add_option("scene", view_sub.scene, "Scene (.gltf, .glb or .obj)");
  add_common(view_cmd, &view_sub_strings, &view_sub.camera, true);
  view_cmd->add_option("--frames", view_sub.frames, "Quit after this many frames (for tests)")
      ->check(CLI::NonNegativeNumber);
  view_cmd->add_option("--screenshot", view_sub.screenshot, "Write the last frame to this PNG");
  view_cmd->add_option("--window-screenshot", view_sub.window_screenshot,
                       "Write the whole last frame, panels included, to this PNG");
  view_cmd->add_flag("--hide-panels", view_sub.hide_panels, "Start with the panels hidden (Tab)");
  view_cmd->add_flag("--step-comparison", view_sub.step_comparison,
                     "Start computing the Gauss-Seidel vs Southwell strip (1, 2, 24, 100 steps)");
  view_cmd->add_option("--open", view_sub.open,
                       "Open this scene after the first frame, as if dropped on the window "
                       "(repeatable; for scripts and tests)");
  add_load_limits(view_cmd, &view_sub.max_triangles);
  view_cmd->add_flag("--raytrace", view_sub.raytraced,
                     "Start in the ray-traced view (R toggles it)");
  view_cmd->add_option("--edges", view_sub.edges, "Draw mesh edges: none|patches|elements")
      ->check(CLI::IsMember({"none", "patches", "elements"}));
  view_cmd->add_flag("--until-converged", view_sub.until_converged,
                     "With --frames: keep refining past N frames until the solve converges");
  RadiosityStrings view_radiosity;
  add_radiosity(view_cmd, &view_radiosity);
  SkyStrings view_sky;
  add_sky_options(view_cmd, &view_sky);

  CLI::App* render_cmd = app.add_subcommand("render", "Render a headless image (no display)");
  RenderOptions render;
  CommonStrings render_strings;
  std::string mode;
  render_cmd->add_option("scene", render.scene, "Scene (.gltf, .glb or .obj)");
  render_cmd->add_option("-o,--output", render.output, "Output image: .png, .exr or .pfm")
      ->required();
  add_common(render_cmd, &render_strings, &render.camera, true);
  render_cmd->add_option("--mode", mode,
                         "radiosity|raytrace|pathtrace|albedo (default radiosity; --time-limit "
                         "with no quality option picks radiosity or raytrace)");
  CLI::Option* supersample_option =
      render_cmd
          ->add_option("--supersample", render.supersample,
                       "radiosity, albedo: N x N samples a pixel, box-filtered (default 1)")
          ->check(CLI::Range(1, 16));
  CLI::Option* edge_samples_option =
      render_cmd
          ->add_option(
              "--emitter-edge-samples", render.emitter_edge_supersample,
              "radiosity, albedo: draw the pixels round the emitters again at N x N samples "
              "a pixel, 2-32 (default: chosen by --time-limit, else none)")
          ->check(CLI::Range(2, 32));
  std::string frame_renderer;
  render_cmd
      ->add_option("--frame-renderer", frame_renderer,
                   "radiosity: opengl (OSMesa) or embree (camera rays on the CPU, the same picture "
                   "without a GL context; not for textured scenes) draws the view (default "
                   "opengl; --time-limit: embree where it can)")
      ->check(CLI::IsMember({"opengl", "embree"}));
  render_cmd->add_option("--compare", render.compare,
                         "Screenshot test: compare with REF.png|REF.exr; exit 3 and write "
                         "OUT-diff.png when over the threshold");
  render_cmd->add_option("--compare-threshold", render.compare_settings.threshold,
                         "Largest share of differing pixels that still passes (default 0.01)");
  RadiosityStrings render_radiosity;
  add_radiosity(render_cmd, &render_radiosity);
  SkyStrings render_sky;
  add_sky_options(render_cmd, &render_sky);
  add_load_limits(render_cmd, &render.max_triangles);
  TraceStrings render_trace;
  add_trace(render_cmd, &render_trace);

  CLI::App* solve_cmd = app.add_subcommand("solve", "Headless radiosity solve with a JSON report");
  SolveOptions solve;
  RadiosityStrings solve_radiosity;
  solve_cmd->add_option("scene", solve.scene, "Scene (.gltf, .glb or .obj)");
  solve_cmd->add_option("--report", solve.report, "Write the JSON report here")->required();
  solve_cmd->add_option("--export", solve.export_path,
                        "Write the meshed scene with baked per-vertex radiance (COLOR_0) as .glb "
                        "or .gltf");
  add_radiosity(solve_cmd, &solve_radiosity);
  SkyStrings solve_sky;
  add_sky_options(solve_cmd, &solve_sky);
  add_load_limits(solve_cmd, &solve.max_triangles);

  CLI::App* bench_cmd = app.add_subcommand("bench", "Benchmarks: hemicube shots per second");
  BenchOptions bench;
  bench_cmd->add_option("scenes", bench.scenes,
                        "Scenes (default: the Cornell box, the parallel plates, the teapot, sphere "
                        "and occluded boxes and the furnished room)");
  bench_cmd
      ->add_option("--out", bench.out,
                   "Folder for results (results.csv, hemicube.csv, report.md, "
                   "error_vs_time.png)")
      ->required();
  bench_cmd
      ->add_option("--shots", bench.shots, "Hemicube shots timed per configuration (default 40)")
      ->check(CLI::Range(1, 100000));
  bench_cmd->add_flag("--quick", bench.quick, "A small grid (seconds): for tests and smoke runs");
  bench_cmd->add_option("--size", bench.size, "Error images are N x N (default 128)")
      ->check(CLI::Range(8, 2048));
  bench_cmd->add_option("--reference", bench.reference,
                        "Reference image (.exr/.pfm, N x N) for every scene given");
  bench_cmd
      ->add_option("--reference-spp", bench.reference_spp,
                   "Samples per pixel when the path tracer makes a reference (default 1024)")
      ->check(CLI::Range(2, 1 << 24));
  bench_cmd->add_flag("--regenerate-reference", bench.regenerate_reference,
                      "Path-trace the reference anew and cache it beside the scene");
  bench_cmd
      ->add_option("--time-cap", bench.time_cap, "Seconds per configuration at most (default 60)")
      ->check(CLI::PositiveNumber);
  add_load_limits(bench_cmd, &bench.max_triangles);

  CLI::App* generate_cmd = app.add_subcommand(
      "generate", "Write a generated test scene of many small triangles as .glb or .gltf");
  GenerateOptions generate;
  std::optional<int> generate_detail;
  std::optional<std::size_t> generate_triangles;
  generate_cmd
      ->add_option("kind", generate.kind,
                   "sphere-box, teapot-box, furnished-room, occluded-box or object-grid")
      ->required()
      ->check(CLI::IsMember(
          {"sphere-box", "teapot-box", "furnished-room", "occluded-box", "object-grid"}));
  generate_cmd->add_option("-o,--output", generate.output, "Output scene: .glb or .gltf")
      ->required();
  generate_cmd->add_option("--detail", generate_detail,
                           "sphere-box: segments (3-2048, default 64); teapot-box: quads along a "
                           "patch's side (2-256, default 10); furnished-room: 1-64 (default 5); "
                           "occluded-box: 1-64 (default 4)");
  generate_cmd->add_option("--triangles", generate_triangles,
                           "object-grid: about N triangles (1-20000000, default 1000000)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    ParsedCommandLine result;
    // Help for the subcommand the user asked about, else for the whole program.
    const CLI::App* which = &app;
    for (const CLI::App* sub : app.get_subcommands()) which = sub;
    result.output = which->help();
    return result;
  } catch (const CLI::CallForVersion&) {
    ParsedCommandLine result;
    result.output = std::string("radlab ") + RADLAB_VERSION;
    return result;
  } catch (const CLI::ParseError& e) {
    return usage_error(e.what());
  }

  ParsedCommandLine result;
  if (render_cmd->parsed()) {
    std::string problem = finish_common(render_strings, &render.camera, &render.display,
                                        &render.width, &render.height);
    if (!problem.empty()) return usage_error(problem);
    problem = finish_radiosity(render_radiosity, &render.radiosity);
    if (!problem.empty()) return usage_error(problem);
    problem = finish_sky_options(render_sky, &render.sky);
    if (!problem.empty()) return usage_error(problem);
    if (!mode.empty()) {
      if (mode == "albedo")
        render.mode = RenderMode::albedo;
      else if (mode == "radiosity")
        render.mode = RenderMode::radiosity;
      else if (mode == "raytrace")
        render.mode = RenderMode::raytrace;
      else if (mode == "pathtrace")
        render.mode = RenderMode::pathtrace;
      else
        return usage_error("--mode must be radiosity, raytrace, pathtrace or albedo");
    }
    problem = finish_trace(render_trace, render.mode, &render.trace);
    if (!problem.empty()) return usage_error(problem);
    const RadiosityStrings& r = render_radiosity;
    render.time_limit_s = r.time_limit.value_or(0.0);
    if (static_cast<long long>(render.width) * render.supersample > 16384 ||
        static_cast<long long>(render.height) * render.supersample > 16384) {
      return usage_error("--supersample: the image times N must stay within 16384 pixels");
    }
    render.quality_from_time_limit = r.time_limit && !r.patch_size && !r.elements_per_patch &&
                                     r.form_factors.empty() && r.method.empty() &&
                                     !r.hemicube_res && !r.tolerance && !r.steps && !r.adaptive &&
                                     !r.shadow_rays && !r.vertex_gather && !r.gather_passes &&
                                     !r.split_across_geometry && !render_trace.spp;
    render.diffuse_from_time_limit = render.quality_from_time_limit && render_trace.diffuse.empty();
    render.cache_from_time_limit = render.quality_from_time_limit &&
                                   !render_trace.irradiance_cache &&
                                   !render_trace.visibility_samples;
    render.gather_rays_from_time_limit =
        render.quality_from_time_limit && !render_trace.gather_rays;
    render.overshooting_from_time_limit = render.quality_from_time_limit && r.overshooting.empty();
    render.mode_from_time_limit =
        render.quality_from_time_limit && mode.empty() && supersample_option->count() == 0 &&
        edge_samples_option->count() == 0 && render_trace.diffuse.empty() &&
        !render_trace.light_samples && !render_trace.gather_rays && !render_trace.max_depth &&
        !render_trace.min_weight && render.compare.empty();
    if (!frame_renderer.empty()) {
      if (!mode.empty() && render.mode != RenderMode::radiosity)
        return usage_error("--frame-renderer is for the radiosity view (--mode radiosity)");
      render.frame_renderer =
          frame_renderer == "embree" ? FrameRenderer::embree : FrameRenderer::opengl;
    }
    if (!(render.compare_settings.threshold >= 0.0 && render.compare_settings.threshold <= 1.0)) {
      return usage_error("--compare-threshold must be a share between 0 and 1");
    }
    ImageFormat format;
    if (!image_format_from_path(render.output, &format)) {
      return usage_error("-o must name a .png, .exr or .pfm file");
    }
    if (render.scene.empty()) render.scene = RADLAB_DEFAULT_SCENE;
    result.command = render;
  } else if (generate_cmd->parsed()) {
    const std::string ext = std::filesystem::path(generate.output).extension().string();
    if (ext != ".glb" && ext != ".gltf") return usage_error("-o must name a .glb or .gltf file");
    const bool grid = generate.kind == "object-grid";
    if (generate_triangles) {
      if (!grid) return usage_error("--triangles is for object-grid; the others take --detail");
      if (*generate_triangles < 1 || *generate_triangles > 20'000'000) {
        return usage_error("--triangles must be between 1 and 20000000");
      }
      generate.triangles = *generate_triangles;
    }
    if (generate_detail) {
      if (grid) return usage_error("--detail is not for object-grid, which takes --triangles");
      const bool sphere = generate.kind == "sphere-box", teapot = generate.kind == "teapot-box";
      const int lo = sphere ? 3 : teapot ? 2 : 1, hi = sphere ? 2048 : teapot ? 256 : 64;
      if (*generate_detail < lo || *generate_detail > hi) {
        return usage_error("--detail for " + generate.kind + " must be between " +
                           std::to_string(lo) + " and " + std::to_string(hi));
      }
      generate.detail = *generate_detail;
    }
    result.command = generate;
  } else if (bench_cmd->parsed()) {
    if (bench.scenes.empty()) {
      // The Cornell box against its reference image, a scene with a closed-form answer, and
      // the model-like scenes of many small triangles, one of strong occlusion and a small
      // light among them (against path-traced references cached beside them).
      const std::filesystem::path assets =
          std::filesystem::path(RADLAB_DEFAULT_SCENE).parent_path();
      bench.scenes.push_back(RADLAB_DEFAULT_SCENE);
      bench.scenes.push_back((assets / "parallel_plates.gltf").string());
      for (const char* model :
           {"teapot_box.glb", "sphere_box.glb", "furnished_room.glb", "occluded_box.glb"}) {
        bench.scenes.push_back((assets / model).string());
      }
    }
    result.command = bench;
  } else if (solve_cmd->parsed()) {
    std::string problem = finish_radiosity(solve_radiosity, &solve.radiosity);
    if (!problem.empty()) return usage_error(problem);
    problem = finish_sky_options(solve_sky, &solve.sky);
    if (!problem.empty()) return usage_error(problem);
    if (!solve.export_path.empty()) {
      const std::string ext = std::filesystem::path(solve.export_path).extension().string();
      if (ext != ".glb" && ext != ".gltf")
        return usage_error("--export must name a .glb or .gltf file");
    }
    if (solve.scene.empty()) solve.scene = RADLAB_DEFAULT_SCENE;
    result.command = solve;
  } else {
    if (view_cmd->parsed()) {
      view = view_sub;
      view_strings = view_sub_strings;
    }
    std::string problem =
        finish_common(view_strings, &view.camera, &view.display, &view.width, &view.height);
    if (!problem.empty()) return usage_error(problem);
    if (view_cmd->parsed()) {
      problem = finish_radiosity(view_radiosity, &view.radiosity);
      if (!problem.empty()) return usage_error(problem);
      problem = finish_sky_options(view_sky, &view.sky);
      if (!problem.empty()) return usage_error(problem);
    }
    if (view.scene.empty()) view.scene = RADLAB_DEFAULT_SCENE;
    result.command = view;
  }
  return result;
}

}  // namespace radlab
