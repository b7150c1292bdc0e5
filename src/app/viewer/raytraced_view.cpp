#include "app/viewer/raytraced_view.h"

#include "app/pipeline/radiosity_field.h"
#include "radiosity/indirect_radiosity.h"
#include "raytrace/tracers/whitted_tracer.h"
#include "scene/camera.h"

namespace radlab {
namespace {

// A changing solution is re-taken at most this often: each take restarts the refinement.
constexpr double kRetakeSeconds = 1.0;

}  // namespace

RaytracedView::RaytracedView(const Scene& scene, const TraceParams& params)
    : scene_(scene), params_(params) {
  build({});
}

RaytracedView::~RaytracedView() {
  trace_.reset();
  integrator_.reset();
  trace_scene_.reset();
}

void RaytracedView::build(DiffuseField field) {
  trace_.reset();
  integrator_.reset();
  trace_scene_ = std::make_unique<TraceScene>(scene_, std::move(field));
  TraceParams params = params_;
  if (params.diffuse == DiffuseMode::direct) params.ambient = trace_scene_->default_ambient();
  integrator_ = std::make_unique<WhittedTracer>(*trace_scene_, params);
  trace_ = std::make_unique<ProgressiveTrace>(*integrator_, params.seed);
  width_ = height_ = 0;  // the next refine restarts
  trace_seconds_ = 0.0;
}

void RaytracedView::take_solution(ProgressiveSession& session) {
  if (params_.diffuse != DiffuseMode::direct) {
    std::vector<glm::dvec3> radiosity = session.shown_radiosity();
    if (params_.diffuse == DiffuseMode::radiosity || params_.diffuse == DiffuseMode::gather) {
      radiosity =
          indirect_radiosity(session.mesh(), session.state(), radiosity, session.form_factors());
    }
    build(radiosity_field(session.mesh(), radiosity));
  } else if (!trace_scene_) {
    build({});
  }
  solution_steps_ = session.steps();
  taken_ = std::chrono::steady_clock::now();
}

bool RaytracedView::solution_stale(const ProgressiveSession& session) const {
  if (params_.diffuse == DiffuseMode::direct) return false;
  if (session.steps() == solution_steps_) return false;
  const double since =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - taken_).count();
  return since >= kRetakeSeconds || session.steps() < solution_steps_;
}

int RaytracedView::refine(const Camera& camera, int width, int height, double budget_seconds) {
  if (width != width_ || height != height_ || !same_view(camera, camera_)) {
    trace_->restart(camera, width, height);
    camera_ = camera;
    width_ = width;
    height_ = height;
    trace_seconds_ = 0.0;
  }
  const auto start = std::chrono::steady_clock::now();
  const int passes = trace_->refine(budget_seconds);
  trace_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return passes;
}

double RaytracedView::rays_per_second() const {
  return trace_seconds_ > 0.0 ? static_cast<double>(trace_->counts().total()) / trace_seconds_
                              : 0.0;
}

}  // namespace radlab
