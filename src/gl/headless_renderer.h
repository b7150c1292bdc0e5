#pragma once

#include <memory>
#include <string>

#include "core/display_transform.h"
#include "core/image.h"
#include "gl/renderer.h"
#include "scene/camera.h"
#include "scene/display_mesh.h"

namespace radlab {

class GlContext;

struct RenderedFrame {
  Image radiance;   // linear, for .exr / .pfm
  Image8 display;   // sRGB 8-bit, for .png
  int samples = 1;  // a pixel, as drawn
};

// The renderer on an OSMesa context: what `radlab render` and the screenshot tests use.
// Throws Error("OSMesa", ...) when no context can be made.
class HeadlessRenderer {
 public:
  HeadlessRenderer();
  ~HeadlessRenderer();

  // `deadline`: Renderer::render's (the shifted grids' passes cut to what fits before it).
  // `refinement`: pixels drawn again at more samples after the frame (Renderer::refine).
  RenderedFrame render(const DisplayMesh& mesh, const Camera& camera, const Bounds& bounds,
                       int width, int height, const ShadingSettings& shading,
                       const DisplaySettings& display, int supersample = 1,
                       std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt,
                       const Refinement& refinement = {});
  // Another view of the mesh the last render() drew, which stays on the GPU: what each view
  // after the first costs in a fly-through.
  RenderedFrame render_view(const Camera& camera, const Bounds& bounds, int width, int height,
                            const ShadingSettings& shading, const DisplaySettings& display,
                            int supersample = 1);
  std::string context_description() const;

 private:
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
};

}  // namespace radlab
