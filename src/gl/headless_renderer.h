#pragma once

#include <exception>
#include <memory>
#include <string>
#include <thread>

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
  // `shares`: the area lights' visible share per pixel, for this frame (its size) only
  // (Renderer::set_pixel_shares).
  RenderedFrame render(const DisplayMesh& mesh, const Camera& camera, const Bounds& bounds,
                       int width, int height, const ShadingSettings& shading,
                       const DisplaySettings& display, int supersample = 1,
                       std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt,
                       const Refinement& refinement = {}, const PixelShares* shares = nullptr);
  // Another view of the mesh the last render() drew, which stays on the GPU: what each view
  // after the first costs in a fly-through.
  RenderedFrame render_view(const Camera& camera, const Bounds& bounds, int width, int height,
                            const ShadingSettings& shading, const DisplaySettings& display,
                            int supersample = 1);
  std::string context_description() const;

 private:
  friend class HeadlessRendererPreload;
  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Renderer> renderer_;
};

// A HeadlessRenderer made on another thread, beside a command's own work before its frame (the
// load, the solve, the gather): the context (opening Mesa's and LLVM's libraries, 15 ms here)
// and the shaders compiled for every pass (Renderer::warm_up, 20 ms). Where no thread can be
// had, take() makes it on the calling thread.
class HeadlessRendererPreload {
 public:
  HeadlessRendererPreload();
  ~HeadlessRendererPreload();  // joins; a renderer not taken is destroyed with it
  HeadlessRendererPreload(const HeadlessRendererPreload&) = delete;
  HeadlessRendererPreload& operator=(const HeadlessRendererPreload&) = delete;

  // Waits for the renderer and makes its context current on the calling thread; once only.
  // Throws what making it threw (Error("OSMesa", ...)).
  std::unique_ptr<HeadlessRenderer> take();

 private:
  std::thread thread_;
  std::unique_ptr<HeadlessRenderer> renderer_;
  std::exception_ptr failure_;
};

}  // namespace radlab
