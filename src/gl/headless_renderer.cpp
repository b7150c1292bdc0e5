#include "gl/headless_renderer.h"

#include <cassert>
#include <system_error>
#include <utility>

#include "core/error.h"
#include "gl/gl_api.h"
#include "gl/gl_context.h"
#include "gl/renderer.h"

namespace radlab {

HeadlessRenderer::HeadlessRenderer()
    : context_(create_headless_context()), renderer_(std::make_unique<Renderer>()) {}

// The renderer's GL objects go before the context that owns them, which is made current
// first: the renderer may have been made, and left, on another thread.
HeadlessRenderer::~HeadlessRenderer() {
  try {
    context_->make_current();
    renderer_.reset();
  } catch (const Error&) {
    // No context to delete them in: they go with it.
    renderer_.release();
  }
}

RenderedFrame HeadlessRenderer::render(
    const DisplayMesh& mesh, const Camera& camera, const Bounds& bounds, int width, int height,
    const ShadingSettings& shading, const DisplaySettings& display, int supersample,
    std::optional<std::chrono::steady_clock::time_point> deadline, const Refinement& refinement,
    const PixelShares* shares) {
  context_->make_current();
  renderer_->set_mesh(mesh);
  renderer_->set_pixel_shares(shares);
  renderer_->render(camera, bounds, width, height, shading, display, supersample, deadline);
  if (refinement.supersample > 0 && !refinement.rects.empty())
    renderer_->refine(camera, bounds, refinement.rects, refinement.supersample, shading, display);
  return RenderedFrame{renderer_->read_radiance(), renderer_->read_display(),
                       renderer_->samples_drawn()};
}

RenderedFrame HeadlessRenderer::render_view(const Camera& camera, const Bounds& bounds, int width,
                                            int height, const ShadingSettings& shading,
                                            const DisplaySettings& display, int supersample) {
  context_->make_current();
  renderer_->set_pixel_shares(nullptr);  // the last render()'s were of its own view
  renderer_->render(camera, bounds, width, height, shading, display, supersample);
  return RenderedFrame{renderer_->read_radiance(), renderer_->read_display(),
                       renderer_->samples_drawn()};
}

std::string HeadlessRenderer::context_description() const { return context_->description(); }

HeadlessRendererPreload::HeadlessRendererPreload() {
  try {
    thread_ = std::thread([this] {
      try {
        auto renderer = std::make_unique<HeadlessRenderer>();
        renderer->renderer_->warm_up();
        glFinish();
        renderer->context_->release();
        renderer_ = std::move(renderer);
      } catch (...) {
        failure_ = std::current_exception();
      }
    });
  } catch (const std::system_error&) {
    // No thread to be had: take() makes the renderer itself.
  }
}

HeadlessRendererPreload::~HeadlessRendererPreload() {
  if (thread_.joinable()) thread_.join();
}

std::unique_ptr<HeadlessRenderer> HeadlessRendererPreload::take() {
  if (thread_.joinable()) {
    thread_.join();
  } else if (!renderer_ && !failure_) {
    renderer_ = std::make_unique<HeadlessRenderer>();
  }
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
  assert(renderer_ && "HeadlessRendererPreload::take() is called once");
  renderer_->context_->make_current();
  return std::move(renderer_);
}

}  // namespace radlab
