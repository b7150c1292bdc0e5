#pragma once

#include <vector>

#include <glm/vec3.hpp>

namespace radlab {

// The area lights' visible share at each pixel of one view (per channel, in [0, 1]; at its
// centre, and over the pixel where a shadow's edge passes), ray-traced
// (raytrace/pixel_light_shares.h), for the Gouraud view's per-pixel direct light
// (DisplayMesh::light_albedo): there the shadows' edges come out per pixel too, where the
// vertices' interpolated share blurs them over an element. `distance` says which surface a
// share is of: the eye's distance to the point the pixel's centre ray hit; the renderer takes
// a share only at a pixel whose own surface lies there, and the vertices' elsewhere (a
// silhouette the ray and the rasteriser see differently). < 0: none (no hit, or no area light
// faces the point).
struct PixelShares {
  int width = 0, height = 0;
  std::vector<glm::vec3> share;  // row 0 at the top, as Image
  std::vector<float> distance;

  bool empty() const { return share.empty(); }
};

}  // namespace radlab
