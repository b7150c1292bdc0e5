#include "app/view_command.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <memory>

#include "app/progressive_session.h"
#include "app/scene_setup.h"
#include "app/viewer_controls.h"
#include "core/error.h"
#include "core/image_io.h"
#include "gl/renderer.h"
#include "gl/window.h"

namespace radlab {
namespace {

// Of each frame, the share the solver may use; the rest draws and keeps input responsive.
constexpr double kSolveBudgetSeconds = 0.012;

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
};

std::unique_ptr<LoadedScene> load(const std::string& path, const RadiosityOptions& options) {
  auto loaded = std::make_unique<LoadedScene>();
  loaded->path = path;
  loaded->scene = load_scene_for_command(path);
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

}  // namespace

int run_view(const ViewOptions& options) {
  // Set-up, in the order the cleanup at the end reverses: window (and its GL context), the
  // scene with its solve (the hemicube draws in that context), the renderer.
  Window window(options.width, options.height, "radlab");
  std::unique_ptr<LoadedScene> current = load(options.scene, options.radiosity);
  auto renderer = std::make_unique<Renderer>();
  renderer->set_mesh(current->session->display_mesh());
  ViewerControls controls;
  controls.orbit = make_orbit_camera(choose_camera(current->scene, options.camera));
  const ShadingSettings shading{false};

  // The frame loop: input, refinement within its budget, render, present.
  int frame = 0;
  std::string title;
  while (!window.should_close() && !controls.quit) {
    const int width = std::max(window.framebuffer_width(), 1);
    const int height = std::max(window.framebuffer_height(), 1);
    for (const InputEvent& e : window.poll_events()) handle_input(&controls, e, height);

    for (const std::string& path : controls.open_paths) {
      // A bad file is reported and the current scene stays.
      try {
        std::unique_ptr<LoadedScene> next = load(path, options.radiosity);
        current = std::move(next);
        renderer->set_mesh(current->session->display_mesh());
        controls.orbit = make_orbit_camera(default_camera(current->scene));
      } catch (const Error& e) {
        std::fprintf(stderr, "error: %s: %s\n", e.subject().c_str(), e.what());
      }
    }
    controls.open_paths.clear();

    ProgressiveSession& session = *current->session;
    bool changed = false;
    if (controls.toggle_running) session.set_running(!session.running());
    if (controls.reset) {
      session.reset();
      changed = true;
    }
    if (controls.step) {
      session.step_once();
      changed = true;
    }
    if (controls.raytrace) {
      std::printf("the ray-traced view is not available yet; it lands with the Embree tracer\n");
    }
    controls.toggle_running = controls.reset = controls.step = controls.raytrace = false;
    if (session.advance(kSolveBudgetSeconds) > 0) changed = true;
    if (changed) renderer->set_colors(session.vertex_radiance());

    renderer->render(orbit_view(controls.orbit), current->bounds, width, height, shading,
                     options.display);
    renderer->present(width, height);
    if (controls.screenshot) {
      const std::string path = timestamped_screenshot_name();
      write_png(path, renderer->read_display());
      std::printf("screenshot: %s\n", std::filesystem::absolute(path).c_str());
      controls.screenshot = false;
    }
    window.swap_buffers();
    if (const std::string t = window_title(*current); t != title) {
      window.set_title(t);
      title = t;
    }
    ++frame;
    const bool waiting = options.until_converged && !session.converged();
    if (options.frames > 0 && frame >= options.frames && !waiting) break;
  }
  if (!options.screenshot.empty()) {
    write_png(options.screenshot, renderer->read_display());
    std::printf("screenshot: %s\n", options.screenshot.c_str());
  }

  // Cleanup, in reverse: the renderer's and the solve's GL objects before the window's context.
  renderer.reset();
  current.reset();
  return 0;
}

}  // namespace radlab
