#pragma once

// Shared by the numerical stress tests: scenes built in code (or the Cornell asset changed in
// code), and the checks every stress test makes on a solution.

#include <cmath>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

#include "radiosity/meshing/radiosity_mesh.h"
#include "radiosity/radiosity_test_scenes.h"
#include "radiosity/radiosity_test_support.h"
#include "scene/gltf/gltf_loader.h"
#include "scene/scene.h"

namespace radlab::stress {

inline bool finite(const glm::dvec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
inline bool finite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The index of the first value that is NaN or infinite, or −1.
template <class V>
long first_non_finite(const std::vector<V>& values) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!finite(values[i])) return static_cast<long>(i);
  }
  return -1;
}

inline Scene cornell_box() {
  std::vector<std::string> warnings;
  return load_gltf(RADLAB_ASSETS_DIR "/cornell_box.gltf", &warnings);
}

inline int surface_index(const Scene& scene, const std::string& name) {
  for (std::size_t i = 0; i < scene.surfaces.size(); ++i) {
    if (scene.surfaces[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// Every position (and the cameras and lights) times `factor` about the origin; emission stays
// radiance, so the radiosity must not change.
inline void scale_scene(Scene* scene, float factor) {
  for (Surface& s : scene->surfaces) {
    for (glm::vec3& p : s.positions) p *= factor;
  }
  for (Light& l : scene->lights) l.position *= factor;
}

// A closed unit cube whose six faces all emit radiance 1 and reflect ρ: B = πL/(1 − ρ).
inline Scene furnace(float rho) {
  Scene scene;
  const int m = testing::add_material(&scene, glm::vec3(rho), glm::vec3(1.0f));
  testing::add_closed_box(&scene, m, 1.0f);
  return scene;
}

inline double sum(const glm::dvec3& v) { return v.x + v.y + v.z; }

}  // namespace radlab::stress
