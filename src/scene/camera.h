#pragma once

#include <string>

#include <glm/mat4x4.hpp>

#include "scene/scene.h"

namespace radlab {

// Camera conventions follow glTF: right-handed, +Y up, looking along the camera's -Z, vertical
// field of view, aspect taken from the image.

glm::mat4 view_matrix(const Camera& camera);

// A perspective projection whose near and far planes hug the scene's bounds, so that depth
// precision is spent where the geometry is (glTF files often say znear 0.001, zfar ∞).
glm::mat4 projection_matrix(const Camera& camera, float aspect, const Bounds& bounds);

// A camera in front of the scene (on its +Z side, a little above) that shows all of it.
Camera framing_camera(const Bounds& bounds, float yfov);

// Whether two cameras show the same view (what a cached picture depends on).
bool same_view(const Camera& a, const Camera& b);

// The scene's first glTF camera, else a framing camera.
Camera default_camera(const Scene& scene);

// The camera of that name, or nullptr.
const Camera* find_camera(const Scene& scene, const std::string& name);

}  // namespace radlab
