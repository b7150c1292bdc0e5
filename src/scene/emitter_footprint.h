#pragma once

#include <vector>

#include <glm/mat4x4.hpp>

#include "scene/scene.h"

namespace radlab {

// A rectangle of an image's pixels, rows counted from the top.
struct PixelRect {
  int x = 0, y = 0;
  int width = 0, height = 0;
  long long area() const { return static_cast<long long>(width) * height; }
  bool operator==(const PixelRect&) const = default;
};

// Where a scene's emitters lie on a width × height image seen through `view_projection`: one
// rectangle of pixels for each group of emitting triangles (those that overlap once grown by
// `pad` pixels and clipped to the image), merged until none overlap. These are the pixels
// worth drawing at many more samples than the rest (Renderer::refine): an emitter's edge is
// where a pixel's coverage decides alone whether it shows white (the display clamps radiance
// at 1; the Cornell box's light is 18 beside walls of 0.2), so a sample grid's rows decide
// the error there. Empty when an emitter reaches behind the camera (its footprint then has no
// bound) or when the rectangles would cover more than `max_share` of the image (nothing is
// then gained over more samples everywhere).
std::vector<PixelRect> emitter_pixel_rects(const Scene& scene, const glm::mat4& view_projection,
                                           int width, int height, int pad = 1,
                                           double max_share = 0.25);

// Whether any emitting triangle may show on the image seen through `view_projection`: one
// with a corner in front of the camera whose projected bounds meet the image, or one that
// reaches behind the camera (its projection is unbounded: counted as in view). Occlusion is
// not looked at. Where none is, the light's own edge is not in the picture, and the Gouraud
// view's edge refinement has nothing to gain on a ray-traced view (render --time-limit).
bool emitter_in_view(const Scene& scene, const glm::mat4& view_projection);

}  // namespace radlab
