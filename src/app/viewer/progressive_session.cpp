#include "app/viewer/progressive_session.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/common.hpp>

#include "app/pipeline/radiosity_field.h"
#include "app/pipeline/radiosity_pipeline.h"
#include "core/stopwatch.h"
#include "radiosity/display_textures.h"
#include "radiosity/indirect_radiosity.h"
#include "radiosity/solvers/solve_run.h"

namespace radlab {
namespace {

// The plot keeps at most this many samples: when full, every other one goes (the early,
// steep part keeps its detail relative to the whole run).
constexpr std::size_t kMaxHistory = 2048;

void apply_edit(RadiosityMesh* mesh, int surface, const SurfaceEdit& edit) {
  mesh->surface_reflectance[surface] = glm::clamp(edit.reflectance, 0.0f, kMaxReflectance);
  mesh->surface_emission[surface] = glm::max(edit.emission, glm::vec3(0.0f));
}

// A ramp from dark blue through green to yellow, for t in [0, 1].
glm::vec3 ramp(float t) {
  const glm::vec3 stops[] = {
      {0.05f, 0.03f, 0.25f}, {0.1f, 0.35f, 0.6f}, {0.2f, 0.7f, 0.4f}, {1.0f, 0.9f, 0.1f}};
  t = glm::clamp(t, 0.0f, 1.0f) * 3.0f;
  const int k = std::min(static_cast<int>(t), 2);
  return glm::mix(stops[k], stops[k + 1], t - static_cast<float>(k));
}

}  // namespace

ProgressiveSession::ProgressiveSession(const Scene& scene, const RadiosityOptions& options)
    : scene_(scene), options_(options) {
  rebuild(options);
}

ProgressiveSession::~ProgressiveSession() {
  // The solver and the form factors refer to the mesh; the form factors' GL objects need the
  // context: so they go in this order.
  solver_.reset();
  form_factors_.reset();
}

void ProgressiveSession::rebuild(const RadiosityOptions& options) {
  // Everything new is made before anything old goes, so a refusal leaves the session as it was.
  PreparedRadiosity prepared = prepare_radiosity(scene_, options);
  auto mesh = std::make_unique<RadiosityMesh>(std::move(prepared.mesh));
  for (const auto& [surface, edit] : edits_) apply_edit(mesh.get(), surface, edit);
  std::unique_ptr<GlContext> context =
      context_ ? nullptr : context_for_form_factors(options);  // a context stays once made
  solver_.reset();
  form_factors_.reset();
  if (context) context_ = std::move(context);
  if (context_) context_->make_current();
  mesh_ = std::move(mesh);
  rays_ = std::move(prepared.rays);
  scene_radius_ = prepared.scene_radius;
  options_ = options;
  form_factors_ = make_form_factors(*mesh_, *rays_, options_, scene_radius_);
  reset();
}

void ProgressiveSession::rebuild_form_factors(const RadiosityOptions& options) {
  std::unique_ptr<GlContext> context = context_ ? nullptr : context_for_form_factors(options);
  solver_.reset();
  form_factors_.reset();
  if (context) context_ = std::move(context);
  if (context_) context_->make_current();
  options_ = options;
  form_factors_ = make_form_factors(*mesh_, *rays_, options_, scene_radius_);
  reset();
}

void ProgressiveSession::reset() {
  ++version_;
  solver_ =
      make_configured_solver(*mesh_, *form_factors_, *rays_, options_, scene_radius_, scene_.sky);
  solve_seconds_ = 0.0;
  history_.clear();
  record_sample();
}

Invalidation ProgressiveSession::apply_options(const RadiosityOptions& options) {
  const Invalidation change = invalidation_between(options_, options);
  if (change != Invalidation::none || options.ambient != options_.ambient) ++version_;
  switch (change) {
    case Invalidation::remesh:
      rebuild(options);
      break;
    case Invalidation::form_factors:
      rebuild_form_factors(options);
      break;
    case Invalidation::restart:
      if (solver_matrix_bytes(options.solver.method, *mesh_) > options.matrix_memory_budget) {
        rebuild(options);  // prepare_radiosity refuses it with the budget's message
        break;
      }
      options_ = options;
      reset();
      break;
    case Invalidation::recolor:
    case Invalidation::none:
      options_ = options;
      break;
  }
  return change;
}

void ProgressiveSession::edit_surface(int surface, const SurfaceEdit& edit) {
  if (surface < 0 || surface >= static_cast<int>(mesh_->surface_reflectance.size())) return;
  ++version_;
  edits_.emplace_back(surface, edit);
  apply_edit(mesh_.get(), surface, edit);
  solver_->surface_changed(surface);
}

SurfaceEdit ProgressiveSession::surface_material(int surface) const {
  return {mesh_->surface_reflectance[surface], mesh_->surface_emission[surface]};
}

bool ProgressiveSession::converged() const {
  return solver_->finished() || unshot_fraction() <= options_.stop.tolerance ||
         (options_.stop.max_steps > 0 && steps() >= options_.stop.max_steps);
}

bool ProgressiveSession::diverged() const { return unshot_fraction() > kDivergedUnshotFraction; }

int ProgressiveSession::steps() const { return solver_->state().iterations; }

double ProgressiveSession::unshot_fraction() const {
  return radlab::unshot_fraction(*mesh_, solver_->state());
}

bool ProgressiveSession::shooting() const { return solver_->state().shooting; }

void ProgressiveSession::record_sample() {
  if (history_.size() >= kMaxHistory) {
    std::size_t kept = 0;
    for (std::size_t i = 0; i < history_.size(); i += 2) history_[kept++] = history_[i];
    history_.resize(kept);
  }
  history_.push_back({steps(), solve_seconds_, unshot_fraction()});
}

int ProgressiveSession::advance(double budget_seconds, int max_steps) {
  if (!running_) return 0;
  const auto start = std::chrono::steady_clock::now();
  int taken = 0;
  double spent = 0.0;
  while (!converged() && !diverged() && (max_steps == 0 || taken < max_steps)) {
    const double before = spent;
    solver_->step();
    ++taken;
    spent = seconds_since(start);
    step_seconds_ =
        taken == 1 && step_seconds_ == 0.0 ? spent : 0.8 * step_seconds_ + 0.2 * (spent - before);
    // Stop before a step that would overrun the budget, not after it.
    if (spent + step_seconds_ >= budget_seconds) break;
  }
  if (taken > 0) {
    ++version_;
    solve_seconds_ += seconds_since(start);
    record_sample();
  }
  return taken;
}

void ProgressiveSession::step_once() {
  if (solver_->finished()) return;
  ++version_;
  const auto start = std::chrono::steady_clock::now();
  solver_->step();
  solve_seconds_ += seconds_since(start);
  record_sample();
}

const GatheredVertices& ProgressiveSession::gathered(int rays) {
  if (gathered_.version == version_ && gathered_.rays == rays) return gathered_.vertices;
  const auto start = std::chrono::steady_clock::now();
  const std::vector<glm::dvec3> shown = shown_radiosity();
  VertexGatherParams params;
  params.gather_rays = rays;
  gathered_.vertices = gather_vertices(
      scene_, *mesh_, shown, indirect_radiosity(*mesh_, solver_->state(), shown, *form_factors_),
      params, options_.vertex_gather_passes);
  gathered_.version = version_;
  gathered_.rays = rays;
  gathered_.seconds = seconds_since(start);
  return gathered_.vertices;
}

SolverParams ProgressiveSession::lighting() const {
  SolverParams params;
  params.scene_radius = scene_radius_;
  params.sky = scene_.sky;
  params.sky_rays = options_.solver.sky_rays;
  params.sky_visibility = rays_.get();
  return params;
}

DisplayMesh ProgressiveSession::display_mesh() const {
  DisplayMesh mesh = radiosity_display_mesh(*mesh_, shown_radiosity());
  add_display_textures(scene_, *mesh_, &mesh);
  return mesh;
}

std::vector<glm::vec3> ProgressiveSession::vertex_radiance() const {
  return radlab::vertex_radiance(*mesh_, shown_radiosity());
}

std::vector<glm::vec3> ProgressiveSession::unshot_false_color() const {
  const SolverState& state = solver_->state();
  std::vector<glm::dvec3> power(mesh_->elements.size(), glm::dvec3(0.0));
  double largest = 0.0;
  for (std::size_t i = 0; i < power.size(); ++i) {
    const glm::dvec3 u = glm::abs(state.unshot[i]);
    const double p = (u.x + u.y + u.z) * mesh_->elements[i].area;
    power[i] = glm::dvec3(p);
    largest = std::max(largest, p);
  }
  std::vector<glm::vec3> v = vertex_radiosity(*mesh_, power);
  for (glm::vec3& c : v) {
    const double p = c.x;
    const float t =
        (largest > 0.0 && p > 0.0) ? static_cast<float>(1.0 + std::log10(p / largest) / 4.0) : 0.0f;
    c = ramp(t);
  }
  return v;
}

std::vector<glm::dvec3> ProgressiveSession::shown_radiosity() const {
  return radlab::shown_radiosity(*mesh_, solver_->state(), options_.ambient);
}

std::vector<SurfaceRadiosity> ProgressiveSession::surface_table() const {
  return surface_radiosity(scene_, *mesh_, shown_radiosity());
}

}  // namespace radlab
