#include "app/pipeline/scene_setup.h"

#include <cstdio>

#include <glm/trigonometric.hpp>

#include "core/error.h"
#include "scene/camera.h"
#include "scene/scene_loader.h"

namespace radlab {

Scene load_scene_for_command(const std::string& path, std::size_t max_triangles) {
  std::vector<std::string> warnings;
  LoadLimits limits;
  limits.max_triangles = max_triangles;
  Scene scene = load_scene(path, &warnings, limits);
  for (const std::string& w : warnings)
    std::fprintf(stderr, "warning: %s: %s\n", printable(path).c_str(), printable(w).c_str());
  return scene;
}

std::string apply_sky_options(Scene* scene, const SkyOptions& options, bool quiet) {
  std::string note;
  scene->sky = resolve_sky(*scene, options, &note);
  if (!note.empty() && !quiet)
    std::printf("note: %s: %s\n", printable(scene->source).c_str(), note.c_str());
  return note;
}

Camera choose_camera(const Scene& scene, const CameraOptions& options) {
  Camera camera;
  if (!options.name.empty()) {
    const Camera* named = find_camera(scene, options.name);
    if (!named) {
      std::string known;
      for (const Camera& c : scene.cameras) known += (known.empty() ? "" : ", ") + c.name;
      throw Error(scene.source, "no camera named '" + options.name +
                                    "' (cameras: " + (known.empty() ? "none" : known) + ")");
    }
    camera = *named;
  } else if (options.eye) {
    camera.name = "command line";
    camera.eye = *options.eye;
    camera.target = *options.target;
    // Up is +Y unless the view looks straight along it.
    const glm::vec3 forward = glm::normalize(camera.target - camera.eye);
    camera.up = std::fabs(forward.y) > 0.999f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
    camera.yfov = glm::radians(40.0f);
  } else {
    camera = default_camera(scene);
  }
  if (options.fov_degrees) camera.yfov = glm::radians(*options.fov_degrees);
  return camera;
}

}  // namespace radlab
