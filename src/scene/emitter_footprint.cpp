#include "scene/emitter_footprint.h"

#include <algorithm>
#include <cmath>

#include <glm/vec4.hpp>

namespace radlab {
namespace {

constexpr std::size_t kMostEmitterTriangles = 4096;

bool overlaps(const PixelRect& a, const PixelRect& b) {
  return a.x < b.x + b.width && b.x < a.x + a.width && a.y < b.y + b.height && b.y < a.y + a.height;
}

PixelRect bounding(const PixelRect& a, const PixelRect& b) {
  const int x0 = std::min(a.x, b.x), y0 = std::min(a.y, b.y);
  const int x1 = std::max(a.x + a.width, b.x + b.width);
  const int y1 = std::max(a.y + a.height, b.y + b.height);
  return {x0, y0, x1 - x0, y1 - y0};
}

// A triangle through view_projection: how many of its corners lie behind the camera (w ≤ 0),
// and the others' bounds in NDC (y up).
struct ProjectedTriangle {
  int behind = 0;
  float x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
};

ProjectedTriangle project(const Surface& surface, const glm::uvec3& t,
                          const glm::mat4& view_projection) {
  ProjectedTriangle p;
  for (int k = 0; k < 3; ++k) {
    const glm::vec4 clip = view_projection * glm::vec4(surface.positions[t[k]], 1.0f);
    if (!(clip.w > 0.0f)) {
      ++p.behind;
      continue;
    }
    const float x = clip.x / clip.w, y = clip.y / clip.w;
    p.x0 = std::min(p.x0, x), p.x1 = std::max(p.x1, x);
    p.y0 = std::min(p.y0, y), p.y1 = std::max(p.y1, y);
  }
  return p;
}

// Whether `t` meets the image (NDC x, y in [−1, 1]): not when wholly behind the camera or off
// the image; when partly behind (no bound), or on it.
bool triangle_on_image(const Surface& surface, const glm::uvec3& t,
                       const glm::mat4& view_projection) {
  const ProjectedTriangle p = project(surface, t, view_projection);
  if (p.behind == 3) return false;
  if (p.behind > 0) return true;
  return p.x1 >= -1.0f && p.y1 >= -1.0f && p.x0 <= 1.0f && p.y0 <= 1.0f;
}

}  // namespace

bool emitter_in_view(const Scene& scene, const glm::mat4& view_projection) {
  for (const Surface& surface : scene.surfaces) {
    if (!scene.materials[static_cast<std::size_t>(surface.material)].emits()) continue;
    for (const glm::uvec3& t : surface.triangles)
      if (triangle_on_image(surface, t, view_projection)) return true;
  }
  return false;
}

std::vector<PixelRect> emitter_pixel_rects(const Scene& scene, const glm::mat4& view_projection,
                                           int width, int height, int pad, double max_share) {
  std::vector<PixelRect> rects;
  if (width <= 0 || height <= 0) return rects;
  for (const Surface& surface : scene.surfaces) {
    if (!scene.materials[static_cast<std::size_t>(surface.material)].emits()) continue;
    for (const glm::uvec3& t : surface.triangles) {
      const ProjectedTriangle p = project(surface, t, view_projection);
      if (p.behind == 3) continue;  // wholly behind the camera: not in view
      // Partly behind, a triangle's projection wraps round through infinity: no rectangle
      // holds it, and the frame's own samples must do.
      if (p.behind > 0) return {};
      // Its bounds in pixels: x from the left, y from the top (NDC's y points up).
      const float w = static_cast<float>(width), h = static_cast<float>(height);
      const float x0 = (p.x0 * 0.5f + 0.5f) * w, x1 = (p.x1 * 0.5f + 0.5f) * w;
      const float y0 = (0.5f - p.y1 * 0.5f) * h, y1 = (0.5f - p.y0 * 0.5f) * h;
      if (x1 < 0.0f || y1 < 0.0f || x0 > w || y0 > h) continue;  // off the image
      PixelRect r;
      r.x = std::max(0, static_cast<int>(std::floor(x0)) - pad);
      r.y = std::max(0, static_cast<int>(std::floor(y0)) - pad);
      const int right = std::min(width, static_cast<int>(std::floor(x1)) + 1 + pad);
      const int bottom = std::min(height, static_cast<int>(std::floor(y1)) + 1 + pad);
      r.width = right - r.x, r.height = bottom - r.y;
      if (r.width > 0 && r.height > 0) rects.push_back(r);
      // Emitters of this many triangles in view (an emissive model, a sky of panels) have too
      // much edge for a second draw to pay; and the merge below is quadratic in them.
      if (rects.size() > kMostEmitterTriangles) return {};
    }
  }
  // Merge until no two overlap. Each rectangle takes in every later one it meets, again while
  // it grows; a grown one may meet an earlier one, hence the sweeps until one merges nothing
  // (a few, for lights of many triangles).
  for (bool merged = true; merged;) {
    merged = false;
    for (std::size_t i = 0; i < rects.size(); ++i) {
      for (bool grew = true; grew;) {
        grew = false;
        for (std::size_t j = i + 1; j < rects.size();) {
          if (!overlaps(rects[i], rects[j])) {
            ++j;
            continue;
          }
          rects[i] = bounding(rects[i], rects[j]);
          rects[j] = rects.back();
          rects.pop_back();
          grew = merged = true;
        }
      }
    }
  }
  long long covered = 0;
  for (const PixelRect& r : rects) covered += r.area();
  if (static_cast<double>(covered) > max_share * static_cast<double>(width) * height) return {};
  std::sort(rects.begin(), rects.end(), [](const PixelRect& a, const PixelRect& b) {
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  return rects;
}

}  // namespace radlab
