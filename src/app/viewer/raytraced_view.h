#pragma once

#include <chrono>
#include <memory>

#include "app/viewer/progressive_session.h"
#include "core/image.h"
#include "raytrace/trace_params.h"
#include "raytrace/trace_scene.h"
#include "raytrace/tracers/integrator.h"
#include "raytrace/tracers/progressive_trace.h"
#include "scene/scene.h"

namespace radlab {

// The viewer's ray-traced view (the R key): Whitted on the same camera, with the live
// radiosity solution as its diffuse term (two-pass: shadow rays for the direct light, the
// solution's indirect part interpolated at the hit), refined a pass per frame and restarted
// when the camera moves. Mirrors and glass show the solution as it converges: the field is
// taken again from the session every so often while it changes.
class RaytracedView {
 public:
  // The scene must outlive the view.
  RaytracedView(const Scene& scene, const TraceParams& params);
  ~RaytracedView();

  // Rebuilds the diffuse field from the session's current solution, and restarts.
  void take_solution(ProgressiveSession& session);
  // Whether the session has moved on far enough (steps, and a second since the last take)
  // that the field is worth rebuilding.
  bool solution_stale(const ProgressiveSession& session) const;

  // Restarts when the camera or the size changed, then adds passes for about
  // `budget_seconds` (one at least). Returns the passes added.
  int refine(const Camera& camera, int width, int height, double budget_seconds);

  const Image& image() const { return trace_->image(); }
  int samples() const { return trace_->samples(); }
  double rays_per_second() const;

 private:
  void build(DiffuseField field);

  const Scene& scene_;
  TraceParams params_;
  // In dependency order: the progressive trace uses the integrator, which uses the scene.
  std::unique_ptr<TraceScene> trace_scene_;
  std::unique_ptr<Integrator> integrator_;
  std::unique_ptr<ProgressiveTrace> trace_;
  Camera camera_;
  int width_ = 0, height_ = 0;
  int solution_steps_ = -1;
  std::chrono::steady_clock::time_point taken_;
  double trace_seconds_ = 0.0;
};

}  // namespace radlab
