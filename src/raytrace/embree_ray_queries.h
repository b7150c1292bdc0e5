#pragma once

#include <memory>

#include "scene/ray_queries.h"
#include "scene/scene.h"

namespace radlab {

// Builds an Embree BVH over the scene's triangles (one geometry per surface, so a hit names
// its surface). The scene must outlive the result. Throws Error("Embree", ...) when Embree
// cannot start (e.g. the CPU lacks SSE2).
std::unique_ptr<RayQueries> build_embree_ray_queries(const Scene& scene);

}  // namespace radlab
