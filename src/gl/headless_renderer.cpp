#include "gl/headless_renderer.h"

#include "gl/gl_context.h"
#include "gl/renderer.h"

namespace radlab {

HeadlessRenderer::HeadlessRenderer()
    : context_(create_headless_context()), renderer_(std::make_unique<Renderer>()) {}

// The renderer's GL objects go before the context that owns them.
HeadlessRenderer::~HeadlessRenderer() { renderer_.reset(); }

RenderedFrame HeadlessRenderer::render(
    const DisplayMesh& mesh, const Camera& camera, const Bounds& bounds, int width, int height,
    const ShadingSettings& shading, const DisplaySettings& display, int supersample,
    std::optional<std::chrono::steady_clock::time_point> deadline, const Refinement& refinement) {
  context_->make_current();
  renderer_->set_mesh(mesh);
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
  renderer_->render(camera, bounds, width, height, shading, display, supersample);
  return RenderedFrame{renderer_->read_radiance(), renderer_->read_display(),
                       renderer_->samples_drawn()};
}

std::string HeadlessRenderer::context_description() const { return context_->description(); }

}  // namespace radlab
