#include "app/viewer/view_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>

#include "app/pipeline/scene_setup.h"
#include "app/viewer/frame_clock.h"
#include "app/viewer/progressive_session.h"
#include "app/viewer/raytraced_view.h"
#include "app/viewer/step_comparison.h"
#include "app/viewer/viewer_controls.h"
#include "app/viewer/viewer_panels.h"
#include "core/error.h"
#include "core/image_io.h"
#include "gl/gui_overlay.h"
#include "gl/renderer.h"
#include "gl/window.h"
#include "scene/camera.h"

namespace radlab {
namespace {

// The step comparison's share, while it computes (the live solve pauses meanwhile).
constexpr double kComparisonBudgetSeconds = 0.015;
constexpr int kThumbnailWidth = 240;
// The ray-traced view's share of a frame: a pass at least, so it refines on slow machines too.
constexpr double kTraceBudgetSeconds = 0.015;

std::string timestamped_screenshot_name() {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string("radlab-") + stamp + ".png";
}

// The scene on screen and its progressive solve. The session references the scene, so the
// two live and die together.
struct LoadedScene {
  std::string path;
  Scene scene;
  Bounds bounds;
  std::unique_ptr<ProgressiveSession> session;
  std::string note;  // the sky turned on for an unlit scene: what the panel says about it
};

std::unique_ptr<LoadedScene> load(const std::string& path, const RadiosityOptions& options,
                                  const SkyOptions& sky, std::size_t max_triangles) {
  auto loaded = std::make_unique<LoadedScene>();
  loaded->path = path;
  loaded->scene = load_scene_for_command(path, max_triangles);
  const std::string note = apply_sky_options(&loaded->scene, sky);
  if (!note.empty()) loaded->note = "note: " + note;
  loaded->bounds = scene_bounds(loaded->scene);
  loaded->session = std::make_unique<ProgressiveSession>(loaded->scene, options);
  return loaded;
}

std::string window_title(const LoadedScene& s) {
  char status[96];
  std::snprintf(status, sizeof status, "%d steps, unshot %.2f %%%s", s.session->steps(),
                100.0 * s.session->unshot_fraction(),
                s.session->converged() ? ", converged" : (s.session->running() ? "" : ", paused"));
  return "radlab - " + std::filesystem::path(s.path).filename().string() + " - " + status;
}

// What the display target was last drawn with, so that an unchanged view is not drawn again.
struct DrawnView {
  Camera camera;
  int width = 0, height = 0;
  DisplaySettings display;
  EdgeOverlay edges = EdgeOverlay::none;
  bool reduced = false;  // drawn at half the resolution (a large model while solving)
};

// Above this many triangles the picture is drawn at half the resolution while the solve runs
// (a quarter of llvmpipe's fill; present() scales it up), and at full resolution once it
// stops: 100 000 triangles at 1024 × 768 took llvmpipe 35 ms a draw, the window 16 fps.
constexpr std::size_t kReducedDrawTriangles = 20000;

}  // namespace

int run_view(const ViewOptions& options) {
  // Set-up, in the order the cleanup at the end reverses: window (and its GL context), the
  // GUI on it, the scene with its solve (the hemicube draws in that context), the renderer.
  // The panels are docked in a strip left of the picture, so that they never cover it: the
  // window is that much wider than --size (and the picture keeps --size) unless they start
  // hidden. Hidden with Tab, the picture takes the whole window.
  const int strip = options.hide_panels ? 0 : kPanelStripWidth;
  Window window(options.width + strip, options.height, "radlab");
  auto gui = std::make_unique<GuiOverlay>(window);
  std::unique_ptr<LoadedScene> current =
      load(options.scene, options.radiosity, options.sky, options.max_triangles);
  auto renderer = std::make_unique<Renderer>();
  renderer->set_mesh(current->session->display_mesh());
  ViewerControls controls;
  controls.orbit = make_orbit_camera(choose_camera(current->scene, options.camera));
  ViewerUiState ui;
  ui.radiosity = options.radiosity;
  ui.display = options.display;
  ui.open_path = current->path;
  ui.sky = current->scene.sky;
  ui.message = current->note;
  ui.comparison_requested = options.step_comparison;
  ui.edges = options.edges == "patches"    ? EdgeOverlay::patches
             : options.edges == "elements" ? EdgeOverlay::elements
                                           : EdgeOverlay::none;
  std::unique_ptr<StepComparison> comparison;
  std::unique_ptr<RaytracedView> raytraced;
  ui.raytraced = options.raytraced;
  std::vector<std::uintptr_t> thumbnails;
  auto drop_comparison = [&] {
    for (std::uintptr_t t : thumbnails) gui->delete_texture(t);
    thumbnails.clear();
    comparison.reset();
    ui.selected_snapshot = -1;
  };

  // The frame loop: input, changes from the panels, refinement within its budget, render,
  // panels, present.
  FrameClock clock;
  std::string title;
  bool colors_dirty = true;   // the renderer's colours are behind the solution
  bool picture_stale = true;  // the display target does not hold the current view
  DrawnView drawn;
  auto colors_uploaded = std::chrono::steady_clock::now();
  bool show_panels = !options.hide_panels;
  while (!window.should_close() && !controls.quit) {
    bool drew_picture = false;  // the scene was drawn again this frame (FrameClock::tick)
    const int window_width = std::max(window.framebuffer_width(), 1);
    const int height = std::max(window.framebuffer_height(), 1);
    const int picture_x = show_panels ? std::min(strip, window_width - 1) : 0;
    const int width = window_width - picture_x;  // the picture's
    for (const InputEvent& e : window.poll_events()) {
      if (!gui_takes_event(e, gui->wants_mouse(), gui->wants_keyboard()))
        handle_input(&controls, e, height);
    }

    // Step 1: a new scene, dropped or typed. A bad file is reported and the current one stays.
    for (const std::string& path : controls.open_paths) {
      try {
        std::unique_ptr<LoadedScene> next =
            load(path, ui.radiosity, options.sky, options.max_triangles);
        drop_comparison();
        raytraced.reset();  // it refers to the old scene
        current = std::move(next);
        renderer->set_mesh(current->session->display_mesh());
        controls.orbit = make_orbit_camera(default_camera(current->scene));
        ui.open_path = path;
        ui.sky = current->scene.sky;
        ui.message = current->note;
        colors_dirty = true;
      } catch (const Error& e) {
        ui.message = "error: " + e.subject() + ": " + e.what();
        std::fprintf(stderr, "%s\n", ui.message.c_str());
      }
    }
    controls.open_paths.clear();
    ProgressiveSession& session = *current->session;

    // Step 2: what the panels changed. Options re-solve only as far as they invalidate the
    // solution; material edits continue from it.
    if (invalidation_between(session.options(), ui.radiosity) != Invalidation::none ||
        session.options().ambient != ui.radiosity.ambient) {
      try {
        const Invalidation done = session.apply_options(ui.radiosity);
        if (done >= Invalidation::restart) drop_comparison();
        if (done == Invalidation::remesh) renderer->set_mesh(session.display_mesh());
        ui.message.clear();
      } catch (const Error& e) {
        ui.message = "error: " + e.subject() + ": " + e.what();
        ui.radiosity = session.options();  // back to what is in effect
      }
      colors_dirty = true;
    }
    // The sky and the sun shoot before the first step: a change of them is a new solve (and
    // a new ray-traced view, which traces them).
    if (!(ui.sky == current->scene.sky)) {
      current->scene.sky = ui.sky;
      session.reset();
      drop_comparison();
      raytraced.reset();
      colors_dirty = true;
    }
    for (const auto& [surface, edit] : ui.edits) {
      session.edit_surface(surface, edit);
      drop_comparison();
      colors_dirty = true;
    }
    ui.edits.clear();

    // Step 3: keys and buttons.
    if (controls.toggle_running) {
      session.set_running(!session.running());
      colors_dirty = true;  // paused, the final gather may be due (and running, the live view)
    }
    if (controls.reset) {
      session.reset();
      colors_dirty = true;
    }
    if (controls.step) controls.steps_requested += 1;
    if (controls.steps_requested > 0) colors_dirty = true;
    for (; controls.steps_requested > 0; --controls.steps_requested) session.step_once();
    if (controls.raytrace) ui.raytraced = !ui.raytraced;
    if (!ui.raytraced) raytraced.reset();
    controls.toggle_running = controls.reset = controls.step = controls.raytrace = false;

    // Step 4: refinement within the frame's budget; the comparison strip, when asked for,
    // takes the budget until it is complete.
    if (ui.close_comparison) {
      drop_comparison();
      ui.close_comparison = false;
      colors_dirty = true;
    }
    if (ui.comparison_requested) {
      drop_comparison();
      comparison = std::make_unique<StepComparison>(
          session.mesh(), session.form_factors(), session.options().ambient,
          std::vector<int>{1, 2, 24, 100}, session.lighting());
      ui.comparison_requested = false;
    }
    const auto solve_start = std::chrono::steady_clock::now();
    if (comparison && !comparison->done()) {
      comparison->advance(kComparisonBudgetSeconds);
    } else if (session.advance(clock.solve_budget()) > 0) {
      colors_dirty = true;
    }
    clock.solved(std::chrono::steady_clock::now() - solve_start);

    // Step 5: thumbnails for new snapshots, rendered through the same camera.
    const Camera camera = orbit_view(controls.orbit);
    const ShadingSettings plain{false, EdgeOverlay::none};
    const int thumbnail_height = std::max(1, kThumbnailWidth * height / width);
    if (comparison && thumbnails.size() < comparison->snapshots().size()) {
      for (std::size_t i = thumbnails.size(); i < comparison->snapshots().size(); ++i) {
        renderer->set_colors(comparison->snapshots()[i].vertex_radiance);
        renderer->render(camera, current->bounds, kThumbnailWidth, thumbnail_height, plain,
                         ui.display);
        thumbnails.push_back(gui->upload_texture(renderer->read_display()));
      }
      colors_dirty = true;
      picture_stale = true;  // the targets hold the last thumbnail now
    }

    // Step 6: the picture: ray-traced, or the live solution, its unshot power, or a selected
    // snapshot, Gouraud-shaded.
    DisplaySettings display = ui.display;
    if (ui.raytraced) {
      if (!raytraced) {
        raytraced = std::make_unique<RaytracedView>(current->scene, TraceParams{});
        raytraced->take_solution(session);
      } else if (raytraced->solution_stale(session)) {
        raytraced->take_solution(session);
      }
      const int scale = std::max(ui.raytrace_scale, 1);
      raytraced->refine(camera, std::max(width / scale, 1), std::max(height / scale, 1),
                        kTraceBudgetSeconds);
      renderer->show_image(raytraced->image(), display);
      char status[128];
      std::snprintf(status, sizeof status, "ray-traced (two-pass): %d spp at %dx%d, %.1f M rays/s",
                    raytraced->samples(), raytraced->image().width, raytraced->image().height,
                    raytraced->rays_per_second() * 1e-6);
      ui.raytrace_status = status;
      picture_stale = true;  // the Gouraud view is drawn again when R returns to it
    } else {
      // The scene is drawn again only when the view changed, or when new colours are due: at
      // most every kPictureRefreshSeconds while the solve runs (the window, its input and the
      // panels keep the full frame rate; a 10k-element mesh costs llvmpipe most of a frame).
      if (ui.false_color && ui.selected_snapshot < 0) display = DisplaySettings{};  // as drawn
      const auto now = std::chrono::steady_clock::now();
      const bool reduced = session.running() && !session.converged() &&
                           triangle_count(current->scene) > kReducedDrawTriangles;
      const bool view_changed =
          picture_stale || (drawn.reduced && !reduced) || !same_view(camera, drawn.camera) ||
          width != drawn.width || height != drawn.height ||
          display.exposure_ev != drawn.display.exposure_ev ||
          display.tone_map != drawn.display.tone_map || ui.edges != drawn.edges;
      const bool colors_due =
          colors_dirty && (view_changed || !session.running() || session.converged() ||
                           std::chrono::duration<double>(now - colors_uploaded).count() >=
                               clock.picture_interval());
      if (colors_due) {
        // Only the gathered picture has the per-pixel direct light (as `render` draws it).
        bool pixel_direct = false;
        if (comparison && ui.selected_snapshot >= 0 &&
            ui.selected_snapshot < static_cast<int>(comparison->snapshots().size())) {
          renderer->set_colors(comparison->snapshots()[ui.selected_snapshot].vertex_radiance);
        } else if (ui.false_color) {
          renderer->set_colors(session.unshot_false_color());
        } else if (ui.radiosity.vertex_gather_rays > 0 &&
                   (session.converged() || !session.running())) {
          const GatheredVertices& g = session.gathered(ui.radiosity.vertex_gather_rays);
          renderer->set_colors(g.total);
          if (ui.radiosity.vertex_gather_pixel_direct) {
            renderer->set_light_correction(g.area_weight, g.area_direct, g.lights);
            pixel_direct = true;
          }
        } else {
          renderer->set_colors(session.vertex_radiance());
        }
        if (!pixel_direct) renderer->set_light_correction({}, {}, {});
        colors_dirty = false;
        colors_uploaded = now;
      }
      drew_picture = colors_due || view_changed;
      if (drew_picture) {
        const int draw_width = reduced ? std::max(1, width / 2) : width;
        const int draw_height = reduced ? std::max(1, height / 2) : height;
        renderer->render(camera, current->bounds, draw_width, draw_height,
                         ShadingSettings{false, ui.edges}, display);
        drawn = {camera, width, height, display, ui.edges, reduced};
        picture_stale = false;
      }
      ui.raytrace_status.clear();
    }
    renderer->present(picture_x, width, height);
    if (controls.screenshot) {
      const std::string path = timestamped_screenshot_name();
      write_png(path, renderer->read_display());
      ui.message = "screenshot: " + std::filesystem::absolute(path).string();
      std::printf("%s\n", ui.message.c_str());
      controls.screenshot = false;
    }

    // Step 7: the panels over the picture, then the frame is shown.
    if (controls.toggle_panels) show_panels = !show_panels;
    controls.toggle_panels = false;
    gui->begin_frame();
    const bool false_color_before = ui.false_color;
    const int gather_before = ui.radiosity.vertex_gather_rays;
    const int selected_before = ui.selected_snapshot;
    if (show_panels) {
      draw_viewer_panels(&ui, &controls, session, clock.stats(), comparison.get(), thumbnails,
                         kThumbnailWidth, thumbnail_height);
    }
    gui->render();
    colors_dirty |= ui.false_color != false_color_before ||
                    ui.selected_snapshot != selected_before ||
                    ui.radiosity.vertex_gather_rays != gather_before;
    const bool waiting = options.until_converged && !session.converged() && !session.diverged();
    const bool last_frame = options.frames > 0 && clock.frames() + 1 >= options.frames && !waiting;
    if (last_frame && !options.window_screenshot.empty()) {
      write_png(options.window_screenshot, read_window_pixels(window_width, height));
      std::printf("window screenshot: %s\n", options.window_screenshot.c_str());
    }
    window.swap_buffers();
    clock.tick(drew_picture);
    // Scripted opens (--open) arrive after the first frame, as a drop would.
    if (clock.frames() == 1) {
      controls.open_paths.insert(controls.open_paths.end(), options.open.begin(),
                                 options.open.end());
    }

    if (const std::string t = window_title(*current); t != title) {
      window.set_title(t);
      title = t;
    }
    if (last_frame) break;
  }
  if (!options.screenshot.empty()) {
    write_png(options.screenshot, renderer->read_display());
    std::printf("screenshot: %s\n", options.screenshot.c_str());
  }
  std::printf(
      "viewer: %d frames, mean frame time %.1f ms (%.0f fps; solve %.1f ms, the rest %.1f ms), "
      "%zu elements, %d pictures drawn\n",
      clock.frames(), clock.overall_mean_ms(),
      clock.overall_mean_ms() > 0.0 ? 1000.0 / clock.overall_mean_ms() : 0.0,
      clock.overall_solve_ms(), clock.overall_mean_ms() - clock.overall_solve_ms(),
      current->session->element_count(), clock.pictures());

  // Cleanup, in reverse: the ray-traced view, the strip, the renderer's and the solve's GL objects,
  // the GUI, and last the window's context.
  raytraced.reset();
  drop_comparison();
  renderer.reset();
  current.reset();
  gui.reset();
  return 0;
}

}  // namespace radlab
