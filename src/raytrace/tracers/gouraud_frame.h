#pragma once

#include <vector>

#include "core/image.h"
#include "raytrace/tracers/tile_renderer.h"
#include "scene/display_mesh.h"
#include "scene/emitter_footprint.h"
#include "scene/pixel_shares.h"

namespace radlab {

// What the Gouraud view of a DisplayMesh is drawn with: OpenGL (gl/Renderer, the default, and
// the viewer's) or camera rays on the CPU (render_gouraud_frame, Embree). Both draw the same
// picture; the rays need no GL context, whose making (Mesa's and LLVM's libraries opened, the
// shaders compiled: 70-110 ms on a core of these 2) is most of a short render's cost.
enum class FrameRenderer { opengl, embree };

struct GouraudFrameParams {
  int supersample = 1;  // N × N samples a pixel, laid out as the GL renderer's (SamplePlan)
  // Pixels drawn again at refine_supersample² samples (the emitters' edges; 0: none), as
  // Renderer::refine does.
  std::vector<PixelRect> refine_rects;
  int refine_supersample = 0;
  // The area lights' visible share per pixel, where traced (null or empty: the vertices').
  const PixelShares* shares = nullptr;
};

// Whether render_gouraud_frame draws this mesh as the GL renderer would: everything but
// textures (a textured mesh's albedo at the pixel is GL's alone).
bool gouraud_frame_draws(const DisplayMesh& mesh);

// The radiosity view of `mesh` through `camera`, as gl/Renderer::render (and refine, for
// params.refine_rects) draws it: each sample the colour plus emission interpolated across the
// triangle it sees (black where it sees none), box-filtered over the pixel's N × N samples at
// the GL renderer's positions; the recessed triangles lose to anything coplanar, the one-sided
// ones show their front only; and where the mesh carries the lights' per-pixel direct light,
// the correction light_weight × Σ E(light) − light_direct at each pixel's centre (its share per
// pixel where `shares` holds one for that surface). Camera rays in packets, parallel over 8 × 8
// tiles; deterministic. Linear radiance, row 0 at the top.
Image render_gouraud_frame(const DisplayMesh& mesh, const PinholeCamera& camera,
                           const GouraudFrameParams& params);

}  // namespace radlab
