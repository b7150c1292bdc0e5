#include "app/progressive_session.h"

#include <chrono>
#include <numbers>

#include "app/radiosity_pipeline.h"
#include "radiosity/radiosity_result.h"

namespace radlab {

ProgressiveSession::ProgressiveSession(const Scene& scene, const RadiosityOptions& options)
    : scene_(scene), options_(options) {
  PreparedRadiosity prepared = prepare_radiosity(scene, options);
  mesh_ = std::move(prepared.mesh);
  rays_ = std::move(prepared.rays);
  context_ = context_for_form_factors(options);
  form_factors_ = make_form_factors(mesh_, *rays_, options, prepared.scene_radius);
  reset();
}

ProgressiveSession::~ProgressiveSession() = default;

void ProgressiveSession::reset() { solver_ = make_solver(mesh_, *form_factors_, options_.solver); }

bool ProgressiveSession::converged() const {
  return solver_->finished() || unshot_fraction() <= options_.stop.tolerance ||
         (options_.stop.max_steps > 0 && steps() >= options_.stop.max_steps);
}

int ProgressiveSession::steps() const { return solver_->state().iterations; }

double ProgressiveSession::unshot_fraction() const {
  return radlab::unshot_fraction(mesh_, solver_->state());
}

int ProgressiveSession::advance(double budget_seconds, int max_steps) {
  if (!running_) return 0;
  const auto start = std::chrono::steady_clock::now();
  int taken = 0;
  while (!converged() && (max_steps == 0 || taken < max_steps)) {
    solver_->step();
    ++taken;
    const double spent =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (spent >= budget_seconds) break;
  }
  return taken;
}

void ProgressiveSession::step_once() {
  if (!solver_->finished()) solver_->step();
}

DisplayMesh ProgressiveSession::display_mesh() const {
  return radiosity_display_mesh(mesh_, shown_radiosity(mesh_, solver_->state(), options_.ambient));
}

std::vector<glm::vec3> ProgressiveSession::vertex_radiance() const {
  std::vector<glm::vec3> v =
      vertex_radiosity(mesh_, shown_radiosity(mesh_, solver_->state(), options_.ambient));
  for (glm::vec3& c : v) c /= std::numbers::pi_v<float>;
  return v;
}

}  // namespace radlab
