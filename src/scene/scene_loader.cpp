#include "scene/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "scene/gltf/gltf_loader.h"
#include "scene/obj/obj_loader.h"

namespace radlab {

bool is_obj_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext == ".obj";
}

Scene load_scene(const std::string& path, std::vector<std::string>* warnings,
                 const LoadLimits& limits) {
  return is_obj_path(path) ? load_obj(path, warnings, limits) : load_gltf(path, warnings, limits);
}

}  // namespace radlab
