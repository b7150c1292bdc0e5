#include "app/generate_command.h"

#include <algorithm>
#include <cstdio>

#include "scene/gltf/gltf_writer.h"
#include "scene/procedural/procedural_scenes.h"

namespace radlab {

Scene generate_scene(const GenerateOptions& options) {
  const auto detail_or = [&](int fallback) {
    return options.detail > 0 ? options.detail : fallback;
  };
  if (options.kind == "sphere-box") return make_sphere_box(detail_or(kSphereBoxDefaultSegments));
  if (options.kind == "occluded-box")
    return make_occluded_box(detail_or(kOccludedBoxDefaultDetail));
  if (options.kind == "teapot-box") {
    return make_teapot_box(detail_or(kTeapotBoxDefaultTessellation));
  }
  if (options.kind == "furnished-room") {
    return make_furnished_room(detail_or(kFurnishedRoomDefaultDetail));
  }
  return make_object_grid(options.triangles);  // the parser admits nothing else
}

int run_generate(const GenerateOptions& options) {
  const Scene scene = generate_scene(options);
  write_scene_gltf(scene, options.output);
  std::printf("%s: %s, %zu triangles in %zu surfaces, %zu emitting\n", options.output.c_str(),
              scene.source.c_str(), triangle_count(scene), scene.surfaces.size(),
              static_cast<std::size_t>(std::count_if(
                  scene.surfaces.begin(), scene.surfaces.end(),
                  [&](const Surface& s) { return scene.materials[s.material].emits(); })));
  return 0;
}

}  // namespace radlab
