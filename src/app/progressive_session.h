#pragma once

#include <memory>
#include <vector>

#include "app/cli_options.h"
#include "gl/gl_context.h"
#include "radiosity/form_factors.h"
#include "radiosity/radiosity_mesh.h"
#include "radiosity/solver.h"
#include "scene/display_mesh.h"
#include "scene/ray_queries.h"
#include "scene/scene.h"

namespace radlab {

// Progressive refinement as the viewer runs it: the solver advances inside the frame loop for
// at most a time budget per frame, so the window stays responsive while the picture converges.
// The hemicube draws in whatever context is current (the viewer's window), or in a headless
// one of its own, so the frame logic is tested without a window.
class ProgressiveSession {
 public:
  ProgressiveSession(const Scene& scene, const RadiosityOptions& options);
  ~ProgressiveSession();

  // Steps until `budget_seconds` are spent, the solution converges, or `max_steps` were taken
  // (0: no limit). Returns the number of steps taken; none while paused.
  int advance(double budget_seconds, int max_steps = 0);
  // One step whatever the pause state (the N key).
  void step_once();
  void reset();

  bool running() const { return running_; }
  void set_running(bool running) { running_ = running; }
  bool converged() const;
  int steps() const;
  double unshot_fraction() const;

  // The mesh to upload once, and the per-vertex radiances to refresh after each advance.
  DisplayMesh display_mesh() const;
  std::vector<glm::vec3> vertex_radiance() const;

 private:
  const Scene& scene_;
  RadiosityOptions options_;
  // The hemicube's own context when none was current (tests, scripts); declared before the
  // form factors so that it outlives their GL objects.
  std::unique_ptr<GlContext> context_;
  RadiosityMesh mesh_;
  std::unique_ptr<RayQueries> rays_;
  std::unique_ptr<FormFactors> form_factors_;
  std::unique_ptr<Solver> solver_;
  bool running_ = true;
};

}  // namespace radlab
