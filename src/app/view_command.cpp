#include "app/view_command.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "app/scene_setup.h"
#include "app/viewer_controls.h"
#include "core/error.h"
#include "core/image_io.h"
#include "gl/renderer.h"
#include "gl/window.h"
#include "scene/albedo_mesh.h"

namespace radlab {
namespace {

std::string window_title(const std::string& scene_path) {
  return "radlab - " + std::filesystem::path(scene_path).filename().string();
}

std::string timestamped_screenshot_name() {
  const std::time_t now = std::time(nullptr);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", std::localtime(&now));
  return std::string("radlab-") + stamp + ".png";
}

// The scene on screen: its model and the bounds that set the depth range.
struct LoadedScene {
  Scene scene;
  Bounds bounds;
};

LoadedScene load(const std::string& path) {
  LoadedScene loaded{load_scene_for_command(path), {}};
  loaded.bounds = scene_bounds(loaded.scene);
  return loaded;
}

}  // namespace

int run_view(const ViewOptions& options) {
  // Set-up, in the order the cleanup below reverses: scene, window (and its context), renderer.
  LoadedScene current = load(options.scene);
  Window window(options.width, options.height, window_title(options.scene));
  {
    Renderer renderer;
    renderer.set_mesh(albedo_mesh(current.scene));
    ViewerControls controls;
    controls.orbit = make_orbit_camera(choose_camera(current.scene, options.camera));
    const ShadingSettings shading{true};

    // The frame loop: input, then render, then present.
    int frame = 0;
    while (!window.should_close() && !controls.quit) {
      const int width = std::max(window.framebuffer_width(), 1);
      const int height = std::max(window.framebuffer_height(), 1);
      for (const InputEvent& e : window.poll_events()) handle_input(&controls, e, height);

      for (const std::string& path : controls.open_paths) {
        // A bad file is reported and the current scene stays.
        try {
          LoadedScene next = load(path);
          current = std::move(next);
          renderer.set_mesh(albedo_mesh(current.scene));
          controls.orbit = make_orbit_camera(default_camera(current.scene));
          window.set_title(window_title(path));
        } catch (const Error& e) {
          std::fprintf(stderr, "error: %s: %s\n", e.subject().c_str(), e.what());
        }
      }
      controls.open_paths.clear();

      renderer.render(orbit_view(controls.orbit), current.bounds, width, height, shading,
                      options.display);
      renderer.present(width, height);
      if (controls.screenshot) {
        const std::string path = timestamped_screenshot_name();
        write_png(path, renderer.read_display());
        std::printf("screenshot: %s\n", std::filesystem::absolute(path).c_str());
        controls.screenshot = false;
      }
      window.swap_buffers();
      if (options.frames > 0 && ++frame >= options.frames) break;
    }
    if (!options.screenshot.empty()) {
      write_png(options.screenshot, renderer.read_display());
      std::printf("screenshot: %s\n", options.screenshot.c_str());
    }
  }  // the renderer's GL objects go before the window's context
  return 0;
}

}  // namespace radlab
